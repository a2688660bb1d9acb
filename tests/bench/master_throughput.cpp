// The master under load, with synthetic units (benchmark only): rank 0 runs the real
// Master on a real JobState (a single case or a sweep), the workers run the real worker
// loop but sleep a given time per unit instead of searching (mpi/worker.hpp,
// SyntheticUnits) and return empty outcomes. Prints one line of figures: units handed
// out, the master's CPU time per unit, units per second, the workers' busy fraction.
//
//   mpirun -np R bench_master_throughput items|cut|sweep UNIT_MS N OUT.h5
//
// items: a single case (case e, cusps only) split into N×N items of one box each (the
//   paper's cases have 16 cusp items; items of a single case that are never cut).
// cut:   case e, cusps only (16 items of one box); every box comes back cut into 4 for N
//   generations, as the items of a hard case cut at their budget do: in all
//   16·(4^(N+1) − 1)/3 box-units of UNIT_MS each.
// sweep: an N-cell sweep (cusps only), each cell a whole unit of UNIT_MS.
// Items merged by the master sleep UNIT_MS per box.
// Units counted: boxes (items) and cells run by the workers (/balance/boxes).
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <boost/mpi.hpp>

#include "io/job_config.hpp"
#include "mpi/driver/job_state.hpp"
#include "mpi/driver/run_file.hpp"
#include "mpi/master.hpp"
#include "mpi/worker.hpp"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string config_text(const std::string& kind, int n) {
  std::string t = "[manipulator]\nd2 = 1\nd3 = 1.5\nd4 = 0.7\nr2 = 0.5\n[search]\nnodes = no\n";
  if (kind == "sweep") {
    const int side = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(n)))));
    t += "cusp_precision = 6\n[sweep]\nd3 = [1.45, 1.55] / " + std::to_string(side) +
         "\nd4 = [0.65, 0.75] / " + std::to_string((n + side - 1) / side) + "\n";
  }
  return t + "[output]\nflush_seconds = 1000\ncheckpoint_seconds = 1000\n";
}

}  // namespace

int main(int argc, char** argv) {
  boost::mpi::environment env(argc, argv, boost::mpi::threading::single);
  boost::mpi::communicator world;
  if (argc != 5 || world.size() < 2) {
    if (world.rank() == 0)
      std::fprintf(stderr, "usage: mpirun -np R %s items|cut|sweep UNIT_MS N OUT.h5 (R >= 2)\n", argv[0]);
    return 2;
  }
  const std::string kind = argv[1];
  const double unit_seconds = std::stod(argv[2]) * 1e-3;
  const int n = std::stoi(argv[3]);
  thom::JobConfig config = thom::parse_config("bench.cfg", config_text(kind, n));
  if (kind == "items") config.search.cusp_split = n;
  thom::SyntheticUnits synthetic;
  synthetic.enabled = true;
  synthetic.item_seconds = synthetic.cell_seconds = unit_seconds;
  synthetic.item_generations = kind == "cut" ? n : 0;
  if (world.rank() != 0) {
    try {
      return thom::run_worker(world, config, synthetic);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rank %d: %s\n", world.rank(), e.what());
      return 1;
    }
  }

  thom::JobState job(config);
  thom::RunFile file(job, argv[4], world.size());
  thom::MasterOptions options;
  options.quiet = true;
  const double cpu0 = cpu_seconds(), wall0 = thom::steady_seconds();
  thom::Master master(world, job, file, options);
  master.run();
  const double cpu = cpu_seconds() - cpu0, wall = thom::steady_seconds() - wall0;
  const thom::Master::Load& load = master.load();
  const thom::Balance& b = file.record().balance;
  double busy = 0.0;
  std::uint64_t units = 0;
  for (std::size_t r = 1; r < b.ranks.size(); ++r) {
    busy += b.ranks[r].busy_seconds;
    units += b.ranks[r].boxes;
  }
  const int workers = world.size() - 1;
  // One line, key=value, for tests/bench/run_master_throughput.
  // master_us_per_unit: CPU of the rounds that had messages to handle, per unit (the
  // master's cost of a unit); idle rounds (empty mailbox, then a 1 ms nap) apart.
  std::printf("kind=%s ranks=%d unit_ms=%g units=%llu wall_s=%.3f master_cpu_s=%.3f busy_cpu_s=%.3f "
              "idle_cpu_s=%.3f busy_rounds=%llu idle_rounds=%llu master_us_per_unit=%.3f units_per_s=%.0f "
              "busy=%.4f\n",
              kind.c_str(), world.size(), unit_seconds * 1e3, static_cast<unsigned long long>(units), wall, cpu,
              load.busy_cpu, load.idle_cpu, static_cast<unsigned long long>(load.busy_rounds),
              static_cast<unsigned long long>(load.idle_rounds), load.busy_cpu / static_cast<double>(units) * 1e6,
              static_cast<double>(units) / wall, busy / (workers * wall));
  return 0;
}
