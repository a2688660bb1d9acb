// The job's bookkeeping, free of MPI: cells (parameter boxes) and their analyses, the
// queue of work items, items running, cells out whole, results collected, refinement of
// sweep cells, and the snapshot written to the result file. The serial driver
// (serial_run.hpp) and the MPI master (mpi/master.hpp) share it; mpi/PROTOCOL.md says
// how the units it hands out travel.
//
// With [sweep] verify = N, every sweep cell finished Proved gets N verification cells:
// point designs drawn inside it (verification.hpp), queued and checkpointed like any
// cell, searched with cell_settings(config, Verification, depth). A finished verification cell
// becomes a VerifyRecord; it never counts as a sweep cell.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "io/job_config.hpp"
#include "io/run_record.hpp"
#include "collision/collision_report.hpp"
#include "mpi/driver/work_units.hpp"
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
  int cell_depth(int cell) const { return cells_.at(cell).state.depth; }
  bool cell_retried(int cell) const { return cells_.at(cell).state.retried; }
  /// Boxes a unit may process before it is cut ([search] item_budget; 0: no budget).
  std::uint64_t item_budget() const { return config_.item_budget; }

  /// Work to hand out: queued items first, then (in a sweep) cells not begun, each handed
  /// out whole (work_units.hpp). A single case is split into items here; its items, and
  /// those of a cell that came back cut, wait in the queue.
  bool has_work() { return available() > 0; }
  /// Units waiting: queued items plus cells waiting to go out whole.
  std::size_t available() {
    fill_queue();
    return queue_.size() + cells_waiting_ + (grid_end_ - grid_next_);
  }
  /// Items waiting in the queue (handed out before any whole cell).
  std::size_t queued_items() {
    fill_queue();
    return queue_.size();
  }
  /// The next unit; an item becomes running, a cell goes out (until complete_cell).
  /// Up to `max_items` queued items of the same cell and search that follow each other
  /// are merged into one item holding all their boxes (a coarser item: each box is
  /// searched alone, so merging changes no result, and the master pays for one item).
  Unit take(std::size_t max_items = 1);

  /// A running item has finished; `r` holds all its conclusions.
  void complete(std::uint64_t id, const ItemResult& r);
  /// A running item used its budget: `partial` holds its conclusions, `rest` the boxes it
  /// did not search, which are queued (first in line) as up to kPieces new items.
  void give_back(std::uint64_t id, const ItemResult& partial, std::vector<FlatBox> rest);
  /// A running item was split on request (a donation): `partial` holds its conclusions
  /// so far, `given` boxes go to the queue as a new item, `kept` boxes continue on the
  /// same worker as a new running item, whose id is returned.
  std::uint64_t split(std::uint64_t id, const ItemResult& partial, std::vector<FlatBox> given,
                      std::vector<FlatBox> kept);
  /// A cell handed out whole is back: resolved, or cut at its budget (its conclusions so
  /// far, and the items left, queued first in line).
  void complete_cell(CellOutcome outcome);

  bool finished() { return available() == 0 && running_.empty() && cells_out_ == 0; }

  /// Totals over all cells so far (for progress lines).
  struct Progress {
    std::uint64_t items_done = 0, items_queued = 0, items_running = 0;
    std::uint64_t cuts = 0;  // units cut at the budget (their rest queued as new items)
    std::uint64_t boxes = 0;
    std::uint64_t cusps = 0, nodes = 0;  // certified so far (raw, before merging)
    std::uint64_t cells_done = 0, cells = 0, cells_out = 0;
  };
  Progress progress() const;

  /// The record to write; cells in canonical order, outstanding = queued + running.
  /// A cell out whole is open with no outstanding item: a resumed run begins it again.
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
    bool queued = false;           // split into items here (its items were made)
    bool out = false;              // handed out whole, not back yet
  };
  /// Single case: queue cells in order until the queue holds kLowWater items or no cell
  /// is left. A sweep hands its cells out whole instead (whole_cells_), grid cells made
  /// from their index as take() needs them. Throws Cancelled (search/cancel.hpp) when a
  /// signal asks, between two cells.
  void fill_queue();
  static constexpr std::size_t kLowWater = 256;
  std::size_t next_unqueued_ = 0;
  std::uint64_t grid_next_ = 0, grid_end_ = 0;  // grid cells not yet made
  void add_cell(const Parameters& p, std::int32_t parent, std::int32_t depth);
  void queue_items(int cell);
  void queue_first(std::vector<WorkItem> items);
  void close_item(int cell);
  /// The cell's search gives up at its first undecided box and has found one: nothing
  /// more of it is queued (SearchSettings::give_up_unproved).
  bool gives_up(int cell) const;
  /// Its queued items are dropped (those running come back and are collected).
  void drop_queued(int cell);
  /// All items of a cell split here are in: resolve it.
  void finish_cell(int cell);
  /// A cell's answer is known (resolved here or by a worker): status, refinement,
  /// verification.
  /// The cell done: its report in; then proved, refined or a boundary. `collision`: the
  /// collision report of a single case with [solids] (never a sweep cell out whole).
  void conclude_cell(int cell, CellResolution resolution, std::optional<CollisionReport> collision = {});
  /// [sweep] witnesses: point designs inside a boundary leaf, solved as single robots.
  void add_witness_cells(int cell);
  /// The verification cells of a cell just proved (queued as the queue runs low).
  void add_verification_cells(int cell);
  void conclude_verification(int cell);
  /// [sweep] retry_precision: a leaf whose witnesses have all finished (its records in
  /// verified_, so a resumed run counts those finished before) and left it unexplained
  /// is opened again, to go out whole with its second search's settings.
  void search_again_if_unexplained(int leaf);
  /// A leaf proved by its second search: its witnesses, designs inside it, become its
  /// verification designs (compared with its counts).
  void witnesses_verify(int leaf);

  JobConfig config_;
  bool whole_cells_ = false;  // a sweep: cells go out whole
  std::vector<Cell> cells_;
  std::deque<WorkItem> queue_;
  std::map<std::uint64_t, WorkItem> running_;
  std::size_t next_whole_ = 0;     // cells before it are not waiting to go out whole
  std::size_t cells_waiting_ = 0;  // cells waiting to go out whole
  std::size_t cells_out_ = 0;
  std::vector<VerifyRecord> verified_;  // finished verification cells (`cell`: index in cells_)
  std::uint64_t next_id_ = 0;
  std::uint64_t items_done_ = 0, cuts_ = 0;
  double previous_wall_ = 0.0;
};

}  // namespace thom
