// Running work under a budget, the same code in the serial driver and in a worker rank.
//
// A unit of work is one item (its boxes, of one search) or, in a sweep, a whole cell (all
// its items, then its resolution: the master never builds the cell's analysis). A unit
// runs in slices of at most kSlice boxes; after `budget` boxes ([search] item_budget) it
// stops and hands back what it has not searched: an item its pending boxes, a cell its
// conclusions so far, the boxes left by the item it was in and the items it had not
// begun. The driver (JobState) queues that as new items. Each box's fate depends on the
// box alone (branch_and_bound.hpp) and a cell is resolved from the set of its raw
// results put in a canonical order first, so where work is cut — by the budget or by a
// donation — changes no result. See mpi/PROTOCOL.md.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "search/case_analysis.hpp"
#include "search/internal_motion.hpp"
#include "search/resolve.hpp"

namespace thom {

/// Boxes between two looks at signals, the mailbox, the clock.
inline constexpr std::size_t kSlice = 256;
/// An item cut at its budget becomes at most this many items (its pending boxes dealt
/// round-robin from the bottom of its stack), so a hard region fans out: after g cuts it
/// runs on up to kPieces^g workers.
inline constexpr std::size_t kPieces = 4;

/// A unit as the driver hands it out.
struct Unit {
  enum class Kind : std::int8_t { Item = 0, Cell = 1 };
  Kind kind = Kind::Item;
  std::int32_t cell = 0;
  WorkItem item;            // Kind::Item only
  std::uint32_t items = 1;  // Kind::Item: queued items merged into this one (their boxes)
};

/// An item run under a budget: its conclusions and, when the budget passed before the
/// end, the boxes not searched (bottom of the stack first; empty: the item is done).
struct ItemOutcome {
  ItemResult result;
  std::vector<FlatBox> rest;
};

/// A cell's answer, resolved from its raw results.
struct CellResolution {
  CaseReport report;
  InternalMotion internal_motion;
  std::vector<Box<2>> singular_set;  // when singular_set_precision > 0
};

/// Resolves the raw results of a cell: they are put in a canonical order first (so the
/// answer cannot depend on the order in which items finished or where they were cut),
/// then `CaseCollector::resolve`, then the undecided boxes of the report are sorted.
CellResolution resolve_cell(CaseCollector collected, const CaseAnalysis& analysis, double singular_set_precision);

/// A whole cell run under a budget.
struct CellOutcome {
  std::int32_t cell = 0;
  bool done = false;
  CellResolution resolution;          // done
  std::vector<ItemResult> finished;   // not done: the items it finished
  std::optional<ItemOutcome> cut;     // not done: the item it was in, with its rest
  std::vector<WorkItem> unstarted;    // not done: the items not begun (ids 0: the driver numbers them)
  std::uint64_t items = 0, boxes = 0;  // for the balance: items begun, boxes processed
  double seconds = 0.0;
};

/// An item in slices, stopped after `budget` boxes (0: no budget).
class ItemRun {
 public:
  ItemRun(const CaseAnalysis& analysis, const WorkItem& item, std::uint64_t budget);
  /// One slice of at most `slice` boxes; true when the item is done or has used its budget.
  bool step(std::size_t slice = kSlice);
  bool over_budget() const {
    return !gave_up_ && !cut_ && (stop_ || (budget_ > 0 && boxes_ >= budget_)) && runner_.pending() > 0;
  }
  /// It stopped at an undecided box of a cell that gives up at its first (the boxes it
  /// had not searched are dropped: the cell is not proved whatever they hold).
  bool gave_up() const { return gave_up_; }
  /// Cut it now, as if its budget had passed (the next step() returns true).
  void stop_early() { stop_ = true; }
  /// Boxes processed since the start (donations do not reset it).
  std::uint64_t boxes() const { return boxes_; }
  /// For donations (the runner's own donate / take_result / pending_boxes).
  ItemRunner& runner() { return runner_; }
  std::size_t pending() const { return runner_.pending(); }
  /// Its conclusions (what was not yet taken) and, if over budget, the pending boxes.
  ItemOutcome outcome();

 private:
  ItemRunner runner_;
  std::uint64_t budget_, boxes_ = 0;
  bool stop_ = false;
  const bool give_up_;
  bool gave_up_ = false;
  // A continuation item of a single box stops at its first undecided box, alone
  // (SearchSettings::give_up_continuation): its other boxes are dropped, the cell goes on.
  const bool cut_at_undecided_;
  bool cut_ = false;
};

/// Every item of a cell, one after the other, stopped after `budget` boxes over all of
/// them (0: no budget); resolved on the spot when all are done.
class CellRun {
 public:
  CellRun(const CaseAnalysis& analysis, std::int32_t cell, std::uint64_t budget);
  /// One slice (of the item it is in) of at most `slice` boxes; true when the cell is
  /// done or has used its budget.
  bool step(std::size_t slice = kSlice);
  std::uint64_t boxes() const { return boxes_; }
  /// Cut it now, as if its budget had passed (a worker asked to share a cell it runs
  /// whole hands it back so).
  void stop_early();
  /// Boxes pending in the item it is in.
  std::size_t pending() const { return current_ ? current_->pending() : 0; }
  CellOutcome outcome(double singular_set_precision);

 private:
  void begin_next();
  const CaseAnalysis& analysis_;
  std::int32_t cell_;
  std::uint64_t budget_, boxes_ = 0;
  bool stop_ = false;
  std::vector<WorkItem> items_;
  std::size_t next_ = 0;  // items_[next_] is the next to begin
  std::optional<ItemRun> current_;
  CaseCollector collected_;
  std::vector<ItemResult> finished_;
  double seconds_ = 0.0;
};

/// Pending boxes of an item cut at its budget dealt into at most kPieces groups (box i to
/// group i mod k), each keeping bottom-first order: large and small boxes in every group.
std::vector<std::vector<FlatBox>> cut_into_pieces(std::vector<FlatBox> rest);

}  // namespace thom
