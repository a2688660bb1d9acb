#include "mpi/driver/serial_run.hpp"

#include <string>

#include "mpi/driver/progress.hpp"
#include "mpi/driver/signals.hpp"
#include "mpi/driver/verification.hpp"
#include "search/cancel.hpp"

namespace thom {

RunOutcome run_serial(JobState& job, RunFile& file, bool quiet) {
  ProgressReporter progress(quiet);
  RankBalance& me = file.balance().ranks[0];
  // Between two slices: a stop signal ends the run (the unit stays outstanding in the
  // checkpoint), the file is rewritten when due, progress printed.
  auto between_slices = [&](std::uint64_t live_boxes) {
    if (const int sig = stop_requested()) return sig;
    file.maybe_write();
    progress.update(job.progress(), live_boxes, file.elapsed());
    return 0;
  };
  // A long set-up phase (making a cell's analysis, the singular-set cover) that sees the
  // signal throws Cancelled: the run ends as at a slice.
  try {
  while (job.has_work()) {
    const Unit u = job.take();
    if (u.kind == Unit::Kind::Item) {
      ItemRun run(job.analysis(u.cell), u.item, job.item_budget());
      while (!run.step())
        if (const int sig = between_slices(run.boxes())) {
          progress.finish();
          return file.interrupted(sig, "interrupted by signal " + std::to_string(sig));
        }
      ItemOutcome o = run.outcome();
      me.boxes += o.result.stats.boxes;
      me.busy_seconds += o.result.seconds;
      ++me.items;
      if (o.rest.empty()) job.complete(u.item.id, o.result);
      else job.give_back(u.item.id, o.result, std::move(o.rest));
    } else {
      CellRun run(job.analysis(u.cell), u.cell, job.item_budget());
      while (!run.step())
        if (const int sig = between_slices(run.boxes())) {
          progress.finish();
          return file.interrupted(sig, "interrupted by signal " + std::to_string(sig));
        }
      CellOutcome o = run.outcome(singular_set_precision(job.config(), job.cell_role(u.cell)));
      me.boxes += o.boxes;
      me.busy_seconds += o.seconds;
      me.items += o.items;
      job.complete_cell(std::move(o));
    }
    file.maybe_write();
  }
  } catch (const Cancelled& c) {
    progress.finish();
    return file.interrupted(c.signal, "interrupted by signal " + std::to_string(c.signal));
  }
  progress.finish();
  return file.complete();
}

}  // namespace thom
