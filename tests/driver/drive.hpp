// Driving a JobState in-process as a test chooses: units taken one by one or all at
// once and run in reverse order, items split by donations, a stop after some units; and
// comparing the results of two records (everything but timings and the bookkeeping of
// how the work was cut).
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/result_file.hpp"
#include "mpi/driver/job_state.hpp"
#include "mpi/driver/verification.hpp"
#include "mpi/driver/work_units.hpp"
#include "record_compare.hpp"

namespace thom::drive {

struct How {
  bool reverse = false;          // take every unit available, run them last first
  bool donate = false;           // split every item with pending boxes once, after a slice
  std::size_t stop_after = SIZE_MAX;  // units run before stopping
  std::size_t merge = 1;         // queued items merged into one unit (JobState::take)
};

// Runs one item unit under the job's budget (with a donation when asked); the outcome
// goes back to the job.
inline void run_item(JobState& job, const Unit& u, bool donate) {
  ItemRun run(job.analysis(u.cell), u.item, job.item_budget());
  std::uint64_t id = u.item.id;
  bool done = run.step(donate ? 5 : kSlice);  // a short first slice: something left to share
  if (!done && donate && run.pending() >= 2) {
    std::vector<FlatBox> given = run.runner().donate(run.pending() / 2);
    const ItemResult partial = run.runner().take_result();
    id = job.split(id, partial, std::move(given), run.runner().pending_boxes());
  }
  while (!done) done = run.step();
  ItemOutcome o = run.outcome();
  if (o.rest.empty()) job.complete(id, o.result);
  else job.give_back(id, o.result, std::move(o.rest));
}

inline void run_unit(JobState& job, const Unit& u, bool donate) {
  if (u.kind == Unit::Kind::Item) return run_item(job, u, donate);
  CellRun run(job.analysis(u.cell), u.cell, job.item_budget());
  while (!run.step()) {
  }
  job.complete_cell(run.outcome(singular_set_precision(job.config(), job.cell_role(u.cell))));
}

/// Runs units until the job is finished or `how.stop_after` units are done; returns
/// how many were run.
inline std::size_t run(JobState& job, How how = {}) {
  std::size_t done = 0;
  while (!job.finished() && done < how.stop_after) {
    std::vector<Unit> batch;
    while (job.has_work() && (batch.empty() || how.reverse)) batch.push_back(job.take(how.merge));
    if (how.reverse) std::reverse(batch.begin(), batch.end());
    for (const Unit& u : batch) {
      run_unit(job, u, how.donate);
      ++done;
    }
  }
  return done;
}

inline RunRecord finished(const JobConfig& c, How how = {}) {
  JobState job(c);
  run(job, how);
  return job.snapshot("complete", 1.0, 1, Balance());
}

/// The record without what may differ between runs of one job: timings, the balance,
/// item ids, and the config text (the budget is in it).
inline RunRecord results_of(RunRecord r) {
  r.config_text.clear();
  r.wall_seconds = 0.0;
  r.balance = Balance();
  r.next_item_id = 0;
  for (CellState& c : r.cells) {
    c.seconds = 0.0;
    c.report.cusp_seconds = c.report.node_seconds = 0.0;
    c.collected.cusp_seconds = c.collected.node_seconds = 0.0;
  }
  for (VerifyRecord& v : r.verified) v.seconds = 0.0;
  return r;
}

/// Same results, bit for bit.
inline void expect_same_results(const RunRecord& expected, const RunRecord& actual) {
  samples::expect_same_record(results_of(expected), results_of(actual));
}

/// A run stopped at `cut`, resumed as thom_mpi --resume does (the record written to a
/// result file and read back), and run to the end: its final record.
inline RunRecord finished_after_resume(const JobConfig& c, const RunRecord& cut) {
  static int resumes = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("thom_resume_" + std::to_string(::getpid()) + "_" + std::to_string(resumes++));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "cut.h5").string();
  write_run_file(file, cut);
  JobState resumed(c, read_run_file(file));
  std::filesystem::remove_all(dir);
  run(resumed);
  return resumed.snapshot("complete", 1.0, 1, Balance());
}

}  // namespace thom::drive
