// thom_mpi: certified cusps and nodes of 3R manipulators, from a laptop to a cluster.
//
//   thom_mpi CONFIG [-o OUTPUT.h5] [--slice K/N] [--quiet]
//   thom_mpi --resume OUTPUT.h5 [--quiet]
//   thom_mpi --merge OUTPUT.h5 SLICE.h5...
//
// Rank 0 is the master; with one rank (or without mpirun) it searches itself.
// Exit status: 0 done; 2 bad input; 3 done, but a verification design ([sweep] verify)
// disagrees with its proved cell; 128 + signal (or 1) interrupted.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <boost/mpi.hpp>

#include "io/job_config.hpp"
#include "io/minibex.hpp"
#include "io/result_file.hpp"
#include "mpi/driver/merge.hpp"
#include "mpi/driver/signals.hpp"
#include "mpi/driver/summary.hpp"
#include "mpi/master.hpp"
#include "mpi/protocol.hpp"
#include "mpi/worker.hpp"

namespace {

namespace mpi = boost::mpi;

const char* kUsage =
    "usage: thom_mpi CONFIG [-o OUTPUT.h5] [--slice K/N] [--quiet]\n"
    "       thom_mpi --resume OUTPUT.h5 [--quiet]\n"
    "       thom_mpi --merge OUTPUT.h5 SLICE.h5...\n"
    "       thom_mpi --export-minibex DIR CONFIG\n"
    "Finds and proves the cusps and nodes of the 3R manipulator (or sweep) of CONFIG.\n"
    "  -o FILE       result file (default: [output] file, else CONFIG's name with .h5)\n"
    "  --slice K/N   run only slice K (0..N-1) of N of a sweep's grid\n"
    "  --resume FILE continue an interrupted run from its result file\n"
    "  --merge OUT IN...  combine the slice files of one sweep\n"
    "  --quiet       no progress lines on stderr\n"
    "  --export-minibex DIR  write CONFIG's cusp and ball systems as Minibex (Ibex) files\n";

struct Args {
  enum Mode { Run, Resume, Merge, Help, Version, ExportMinibex } mode = Run;
  std::string config, output, resume, export_dir;
  std::vector<std::string> merge_inputs;
  std::pair<int, int> slice{0, 1};
  bool sliced = false, quiet = false;
};

struct UsageError {
  std::string message;
};

std::pair<int, int> parse_slice(const std::string& s) {
  const auto slash = s.find('/');
  try {
    std::size_t a = 0, b = 0;
    const int k = std::stoi(s.substr(0, slash), &a);
    const int n = std::stoi(s.substr(slash + 1), &b);
    if (slash == std::string::npos || a != slash || b != s.size() - slash - 1 || n < 1 || k < 0 || k >= n)
      throw std::invalid_argument("");
    return {k, n};
  } catch (const std::exception&) {
    throw UsageError{"--slice: expected K/N with 0 <= K < N, got '" + s + "'"};
  }
}

Args parse_args(int argc, char** argv) {
  Args a;
  std::vector<std::string> pos;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&](const char* opt) {
      if (i + 1 >= argc) throw UsageError{std::string(opt) + ": missing value"};
      return std::string(argv[++i]);
    };
    if (s == "-h" || s == "--help") a.mode = Args::Help;
    else if (s == "--version") a.mode = Args::Version;
    else if (s == "-o" || s == "--output") a.output = value("-o");
    else if (s == "--slice") a.slice = parse_slice(value("--slice")), a.sliced = true;
    else if (s == "--resume") a.mode = Args::Resume, a.resume = value("--resume");
    else if (s == "--merge") a.mode = Args::Merge;
    else if (s == "--export-minibex") a.mode = Args::ExportMinibex, a.export_dir = value("--export-minibex");
    else if (s == "--quiet" || s == "-q") a.quiet = true;
    else if (!s.empty() && s[0] == '-') throw UsageError{"unknown option '" + s + "'"};
    else pos.push_back(s);
  }
  if (a.mode == Args::Help || a.mode == Args::Version) return a;
  if (a.mode == Args::Merge) {
    if (pos.size() < 2) throw UsageError{"--merge: expected OUTPUT.h5 and at least one slice file"};
    a.output = pos[0];
    a.merge_inputs.assign(pos.begin() + 1, pos.end());
    return a;
  }
  if (a.mode == Args::Resume) {
    if (!pos.empty()) throw UsageError{"--resume takes no CONFIG (the file holds it)"};
    if (a.sliced || !a.output.empty()) throw UsageError{"--resume continues in its own file; no -o or --slice"};
    return a;
  }
  if (pos.size() != 1) throw UsageError{pos.empty() ? "missing CONFIG" : "one CONFIG expected, got " + std::to_string(pos.size())};
  a.config = pos[0];
  return a;
}

std::string default_output(const thom::JobConfig& c) {
  if (!c.output.empty()) return c.output;
  return std::filesystem::path(c.path).stem().string() + ".h5";
}

// Started by an MPI launcher (mpirun, srun)? Without one, thom_mpi runs serially and
// never initialises MPI: a singleton MPI_Init costs most of a second.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<mpi::environment> env;
  std::optional<mpi::communicator> mpi_world;
  if (launched_by_mpi()) {
    env.emplace(argc, argv, mpi::threading::single);
    mpi_world.emplace();
  }
  const mpi::communicator* world = mpi_world ? &*mpi_world : nullptr;
  const bool master = !world || world->rank() == 0;
  const int ranks = world ? world->size() : 1;
  auto broadcast = [&](auto& value) {
    if (world) mpi::broadcast(*world, value, 0);
  };

  // Rank 0 validates everything before any file is touched; all ranks then agree.
  int status = 0;
  Args args;
  thom::JobConfig config;
  std::optional<thom::RunRecord> resumed;
  std::string output;
  if (master) {
    try {
      args = parse_args(argc, argv);
      if (args.mode == Args::Help) {
        std::cout << kUsage;
        status = -1;
      } else if (args.mode == Args::Version) {
        std::cout << "thom_mpi " << THOM_VERSION << "\n";
        status = -1;
      } else if (args.mode == Args::ExportMinibex) {  // no search: write the systems and stop
        for (const auto& path : thom::export_minibex(thom::load_config(args.config), args.export_dir))
          std::cout << path << "\n";
        status = -1;
      } else if (args.mode == Args::Merge) {
        status = -2;
      } else if (args.mode == Args::Resume) {
        resumed = thom::read_run_file(args.resume);
        config = thom::parse_config(resumed->config_path, resumed->config_text);
        output = args.resume;
        thom::check_writable(output);
      } else {
        config = thom::load_config(args.config);
        if (args.sliced && !config.sweep.active())
          throw UsageError{"--slice: " + args.config + " has no [sweep] section"};
        output = args.output.empty() ? default_output(config) : args.output;
        thom::check_writable(output);
      }
    } catch (const UsageError& e) {
      std::fprintf(stderr, "thom_mpi: %s\n%s", e.message.c_str(), kUsage);
      status = 2;
    } catch (const thom::ConfigError& e) {
      std::fprintf(stderr, "thom_mpi: %s\n", e.what());
      status = 2;
    } catch (const thom::FileError& e) {
      std::fprintf(stderr, "thom_mpi: %s\n", e.what());
      status = 2;
    }
  }
  broadcast(status);
  if (status == -2) return master ? thom::merge_slices(args.output, args.merge_inputs) : 0;
  if (status == -1) return 0;
  if (status != 0) return status;

  std::string cfg_path = config.path, cfg_text = config.text;
  broadcast(cfg_path);
  broadcast(cfg_text);
  if (!master) {
    thom::install_stop_handlers();  // the master decides when the job ends
    return thom::run_worker(*world, thom::parse_config(cfg_path, cfg_text));
  }

  thom::install_stop_handlers();
  if (resumed && resumed->status == "complete") {
    std::cerr << "thom_mpi: " << output << " is complete; nothing to resume\n";
    thom::print_summary(std::cout, *resumed, output);
    for (int i = 1; i < ranks; ++i) {
      thom::protocol::Hello h;
      world->recv(i, thom::protocol::kHello, h);
      world->send(i, thom::protocol::kStop);
    }
    return thom::exit_status(*resumed);
  }
  thom::JobState job = resumed ? thom::JobState(config, std::move(*resumed)) : thom::JobState(config, args.slice);
  thom::MasterOptions opt;
  opt.output = output;
  opt.quiet = args.quiet;
  thom::Master m(world, job, opt);
  const int code = m.run();
  if (code != 0) return code;
  thom::print_summary(std::cout, m.record(), output);
  return thom::exit_status(m.record());  // 3 when a verification design disagrees
}
