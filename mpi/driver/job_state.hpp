// The master's bookkeeping, free of MPI: cells (parameter boxes) and their analyses, the
// queue of work items, items running, results collected, refinement of sweep cells, and
// the snapshot written to the result file. The serial driver and the MPI master share it.
//
// With [sweep] verify = N, every sweep cell finished Proved gets N verification cells:
// point designs drawn inside it (verification.hpp), queued and checkpointed like any
// cell, searched with cell_settings(config, Verification). A finished verification cell
// becomes a VerifyRecord; it never counts as a sweep cell.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "io/job_config.hpp"
#include "io/run_record.hpp"
#include "search/case_analysis.hpp"

namespace thom {

class JobState {
 public:
  /// A new job; with `slice` = {k, n} only the k-th of n contiguous slices of the sweep
  /// grid is run.
  JobState(const JobConfig& config, std::pair<int, int> slice = {0, 1});
  /// A job resumed from a checkpoint.
  JobState(const JobConfig& config, RunRecord resumed);

  const JobConfig& config() const { return config_; }
  const Parameters& cell_params(int cell) const { return cells_.at(cell).state.params; }
  CellRole cell_role(int cell) const { return cells_.at(cell).state.role; }

  /// Items wait in the queue; cells are queued (their analysis built) only as the queue
  /// runs low, so a sweep of thousands of cells holds few analyses at a time.
  bool has_queued() {
    fill_queue();
    return !queue_.empty();
  }
  /// Items waiting in the queue (after queuing cells as needed).
  std::size_t queued_count() {
    fill_queue();
    return queue_.size();
  }
  /// Next item (it becomes running).
  WorkItem pop();
  /// Puts a running item back at the front of the queue (its worker is gone).
  void requeue(std::uint64_t id);
  /// A running item has finished; `r` holds all its conclusions.
  void complete(std::uint64_t id, const ItemResult& r);
  /// A running item was split: `partial` holds its conclusions so far, `given` boxes go
  /// to the queue as a new item, `kept` boxes continue on the same worker as a new running
  /// item, whose id is returned.
  std::uint64_t split(std::uint64_t id, const ItemResult& partial, std::vector<FlatBox> given,
                      std::vector<FlatBox> kept);

  bool finished() {
    fill_queue();
    return queue_.empty() && running_.empty();
  }

  /// Totals over all cells so far (for progress lines).
  struct Progress {
    std::uint64_t items_done = 0, items_queued = 0, items_running = 0;
    std::uint64_t boxes = 0;
    std::uint64_t cusps = 0, nodes = 0;  // certified so far (raw, before merging)
    std::uint64_t cells_done = 0, cells = 0;
  };
  Progress progress() const;

  /// The record to write; cells in canonical order, outstanding = queued + running.
  RunRecord snapshot(const std::string& status, double wall_seconds, int ranks,
                     const Balance& balance) const;

  /// Wall seconds of earlier runs (resume).
  double previous_wall_seconds() const { return previous_wall_; }

  /// The analysis of a cell that is not finished (built on first use).
  CaseAnalysis& analysis(int cell);

 private:
  struct Cell {
    CellState state;
    std::unique_ptr<CaseAnalysis> analysis;
    std::uint64_t open_items = 0;  // queued + running
    bool queued = false;           // its initial items were made
  };
  /// Queue cells in order until the queue holds kLowWater items or no cell is left.
  void fill_queue();
  static constexpr std::size_t kLowWater = 256;
  std::size_t next_unqueued_ = 0;
  void add_cell(const Parameters& p, std::int32_t parent, std::int32_t depth);
  void queue_items(int cell);
  void close_item(int cell);
  void finish_cell(int cell);
  /// The verification cells of a cell just proved (queued as the queue runs low).
  void add_verification_cells(int cell);
  void finish_verification(int cell);

  JobConfig config_;
  std::vector<Cell> cells_;
  std::deque<WorkItem> queue_;
  std::map<std::uint64_t, WorkItem> running_;
  std::vector<VerifyRecord> verified_;  // finished verification cells (`cell`: index in cells_)
  std::uint64_t next_id_ = 0;
  std::uint64_t items_done_ = 0;
  double previous_wall_ = 0.0;
};

}  // namespace thom
