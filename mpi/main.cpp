// thom_mpi: certified cusps and nodes of 3R manipulators, from a laptop to a cluster.
//
//   thom_mpi CONFIG [-o OUTPUT.h5] [--slice K/N] [--quiet]
//   thom_mpi --resume OUTPUT.h5 [--quiet]
//   thom_mpi --merge OUTPUT.h5 SLICE.h5...
//   thom_mpi --check-config CONFIG [-o OUTPUT.h5]
//
// Rank 0 is the master (mpi/master.hpp, protocol: mpi/PROTOCOL.md); with one rank (or
// without mpirun) it runs the serial driver (mpi/driver/serial_run.hpp).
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
#include "io/message_text.hpp"
#include "io/result_file.hpp"
#include "io/stored_config.hpp"
#include "mpi/driver/merge.hpp"
#include "mpi/driver/run_file.hpp"
#include "mpi/driver/serial_run.hpp"
#include "mpi/driver/signals.hpp"
#include "mpi/driver/summary.hpp"
#include "mpi/master.hpp"
#include "mpi/worker.hpp"

namespace {

namespace mpi = boost::mpi;

const char* kUsage =
    "usage: thom_mpi CONFIG [-o OUTPUT.h5] [--slice K/N] [--quiet]\n"
    "       thom_mpi --resume OUTPUT.h5 [--quiet]\n"
    "       thom_mpi --merge OUTPUT.h5 SLICE.h5...\n"
    "       thom_mpi --export-minibex DIR CONFIG\n"
    "       thom_mpi --check-config CONFIG [-o OUTPUT.h5]\n"
    "Finds and proves the cusps and nodes of the 3R manipulator (or sweep) of CONFIG.\n"
    "  -o FILE       result file (default: [output] file, else CONFIG's name with .h5)\n"
    "  --slice K/N   run only slice K (0..N-1) of N of a sweep's grid\n"
    "  --resume FILE continue an interrupted run from its result file\n"
    "  --merge OUT IN...  combine the slice files of one sweep\n"
    "  --quiet       no progress lines on stderr\n"
    "  --export-minibex DIR  write CONFIG's cusp and ball systems as Minibex (Ibex) files\n"
    "  --check-config  check CONFIG and the result file name as a run would, write nothing\n";

struct Args {
  enum Mode { Run, Resume, Merge, Help, Version, ExportMinibex, CheckConfig } mode = Run;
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
    else if (s == "--check-config") a.mode = Args::CheckConfig;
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

// What rank 0 decided after reading the command line and the input, before any file is
// touched; every rank learns it. Only Run involves the workers.
enum class Action : int {
  Exit = 0,            // done already (help, version, Minibex export) or bad input: exit with `status`
  Merge = 1,           // --merge, on rank 0 alone
  ShowComplete = 2,    // --resume of a complete file: its summary, nothing to run
  Run = 3,             // a new or resumed run
};

struct Plan {
  Action action = Action::Exit;
  int status = 0;  // Action::Exit
  Args args;
  thom::JobConfig config;
  std::optional<thom::RunRecord> resumed;
  std::string output;
};

// Rank 0 validates everything before any file is touched.
Plan plan(int argc, char** argv) {
  Plan p;
  try {
    p.args = parse_args(argc, argv);
    const Args& a = p.args;
    switch (a.mode) {
      case Args::Help:
        std::cout << kUsage;
        return p;
      case Args::Version:
        std::cout << "thom_mpi " << THOM_VERSION << "\n";
        return p;
      case Args::ExportMinibex:  // no search: write the systems and stop
        for (const auto& path : thom::export_minibex(thom::load_config(a.config), a.export_dir))
          std::cout << path << "\n";
        return p;
      case Args::Merge:
        p.action = Action::Merge;
        return p;
      case Args::Resume:
        p.resumed = thom::read_run_file(a.resume);
        p.config = thom::stored_config(*p.resumed, a.resume);
        p.output = a.resume;
        thom::check_output(p.output, {});
        p.action = p.resumed->status == "complete" ? Action::ShowComplete : Action::Run;
        return p;
      case Args::Run:
        p.config = thom::load_config(a.config);
        if (a.sliced && !p.config.sweep.active())
          throw UsageError{"--slice: " + a.config + " has no [sweep] section"};
        p.output = a.output.empty() ? default_output(p.config) : a.output;
        thom::check_output(p.output, {a.config});  // never over the config itself
        p.action = Action::Run;
        return p;
      case Args::CheckConfig:
        p.config = thom::load_config(a.config);
        p.output = a.output.empty() ? default_output(p.config) : a.output;
        thom::check_output(p.output, {a.config});
        std::cout << a.config << ": ok (result file " << p.output << ")\n";
        return p;
    }
  } catch (const UsageError& e) {
    std::fprintf(stderr, "thom_mpi: %s (thom_mpi --help: usage)\n", thom::one_line(e.message, 300).c_str());
    p.status = 2;
  } catch (const thom::ConfigError& e) {
    std::fprintf(stderr, "thom_mpi: %s\n", e.what());
    p.status = 2;
  } catch (const thom::FileError& e) {
    std::fprintf(stderr, "thom_mpi: %s\n", e.what());
    p.status = 2;
  }
  p.action = Action::Exit;
  return p;
}

// Rank 0 of a run: the serial driver on one rank, else the master (mpi/PROTOCOL.md).
int run_job(const mpi::communicator* world, Plan& p) {
  thom::install_stop_handlers(true);  // long set-up phases notice the signal too
  const int ranks = world ? world->size() : 1;
  try {
  thom::JobState job = p.resumed ? thom::JobState(p.config, std::move(*p.resumed))
                                 : thom::JobState(p.config, p.args.slice);
  thom::RunFile file(job, p.output, ranks);
  thom::RunOutcome outcome;
  if (ranks == 1) {
    outcome = thom::run_serial(job, file, p.args.quiet);
  } else {
    thom::MasterOptions opt;
    opt.quiet = p.args.quiet;
    opt.works = ranks - 1 <= thom::kMasterWorksUpTo;
    outcome = thom::Master(*world, job, file, opt).run();
  }
  if (outcome.end == thom::RunOutcome::End::Complete) thom::print_summary(std::cout, file.record(), p.output);
  return thom::exit_status(outcome, file.record());  // 3 when a verification design disagrees
  } catch (const thom::FileError& e) {  // the result file cannot be written (any more)
    std::fprintf(stderr, "thom_mpi: %s\n", thom::one_line(e.what(), 300).c_str());
    if (world && ranks > 1) world->abort(2);
    return 2;
  }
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

  Plan p;
  if (master) p = plan(argc, argv);
  int decided[2] = {static_cast<int>(p.action), p.status};
  if (world) mpi::broadcast(*world, decided, 2, 0);
  const Action action = static_cast<Action>(decided[0]);
  switch (action) {
    case Action::Exit:
      return decided[1];
    case Action::Merge:
      return master ? thom::merge_slices(p.args.output, p.args.merge_inputs) : 0;
    case Action::ShowComplete:
      if (!master) return 0;
      std::cerr << "thom_mpi: " << p.output << " is complete; nothing to resume\n";
      thom::print_summary(std::cout, *p.resumed, p.output);
      return thom::exit_status(*p.resumed);
    case Action::Run:
      break;
  }
  // Workers get the job's configuration (its text, parsed again) and serve the master.
  std::string cfg_path = p.config.path, cfg_text = p.config.text;
  if (world) {
    mpi::broadcast(*world, cfg_path, 0);
    mpi::broadcast(*world, cfg_text, 0);
  }
  if (!master) {
    thom::install_stop_handlers();  // the master decides when the job ends
    return thom::run_worker(*world, thom::parse_config(cfg_path, cfg_text));
  }
  return run_job(world, p);
}
