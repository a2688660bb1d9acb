// JobState and the units of work (mpi/driver/): donations (split), budget cuts queued
// as pieces, sweep cells handed out whole and cut, the canonical order of the results,
// checkpoints taken while cells are out whole. Every way of cutting and ordering the work
// must give the same results, bit for bit.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "drive.hpp"
#include "mpi/driver/job_state.hpp"
#include "mpi/driver/work_units.hpp"

using namespace thom;

namespace {

// Case e of the paper (4 cusps, 2 nodes): about 0.1 s.
const std::string kCaseE = "[manipulator]\nd2 = 1\nd3 = 1.5\nd4 = 0.7\nr2 = 0.5\n[search]\n";
// Cusps only, coarse, no attack below the precision (floor = precision): many boxes left
// undecided at the precision.
const std::string kCoarse = kCaseE + "nodes = no\ncusp_precision = 0.1\nfloor = 0.1\n";
// A sweep across a cusp-count change, refined once (the rank test's, smaller).
const std::string kSweep =
    "[manipulator]\nd2 = 1\nd4 = 0.35\nr2 = 0.5\n"
    "[search]\n"
    "theta2 = [-3.14159265358979324, 3.14159265358979324]\n"
    "theta3 = [-3.14159265358979324, 3.14159265358979324]\n"
    "cusp_precision = 1e-2\nnodes = no\n{extra}"
    "[sweep]\nd3 = [0.7, 1.7] / 5\nrefine_depth = 1\n";

JobConfig config(const std::string& text, const std::string& extra = "") {
  std::string t = text;
  const auto at = t.find("{extra}");
  if (at != std::string::npos) t.replace(at, 7, extra);
  else t += extra;
  return parse_config("test.cfg", t);
}

std::string budget(int boxes) { return "item_budget = " + std::to_string(boxes) + "\n"; }

TEST(WorkUnits, PendingBoxesDealtRoundRobinIntoPieces) {
  std::vector<FlatBox> rest(10);
  for (int i = 0; i < 10; ++i) rest[i][0] = i;
  const auto pieces = cut_into_pieces(rest);
  ASSERT_EQ(pieces.size(), kPieces);
  const std::vector<std::vector<double>> expected = {{0, 4, 8}, {1, 5, 9}, {2, 6}, {3, 7}};
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    std::vector<double> got;
    for (const FlatBox& b : pieces[p]) got.push_back(b[0]);
    EXPECT_EQ(got, expected[p]) << "piece " << p;
  }
  EXPECT_EQ(cut_into_pieces(std::vector<FlatBox>(2)).size(), 2u);  // never an empty piece
  EXPECT_TRUE(cut_into_pieces({}).empty());
}

TEST(JobStateBudget, ACutItemComesBackFirstInLineAsPieces) {
  JobState job(config(kCaseE));
  const std::size_t queued = job.queued_items();
  const Unit u = job.take();
  ASSERT_EQ(u.kind, Unit::Kind::Item);
  std::vector<FlatBox> rest(10, u.item.boxes.front());
  for (int i = 0; i < 10; ++i) rest[i][7] = i;  // tell them apart
  ItemResult partial;
  partial.id = u.item.id;
  partial.cell = u.cell;
  partial.kind = u.item.kind;
  job.give_back(u.item.id, partial, rest);
  EXPECT_EQ(job.progress().cuts, 1u);
  EXPECT_EQ(job.queued_items(), queued - 1 + kPieces);
  std::set<std::uint64_t> ids;
  const std::vector<std::vector<double>> expected = {{0, 4, 8}, {1, 5, 9}, {2, 6}, {3, 7}};
  for (std::size_t p = 0; p < kPieces; ++p) {
    const Unit piece = job.take();
    ASSERT_EQ(piece.kind, Unit::Kind::Item);
    EXPECT_EQ(piece.item.kind, u.item.kind);
    EXPECT_EQ(piece.cell, u.cell);
    EXPECT_GE(piece.item.id, queued);  // a new id, after every initial item's
    ids.insert(piece.item.id);
    std::vector<double> got;
    for (const FlatBox& b : piece.item.boxes) got.push_back(b[7]);
    EXPECT_EQ(got, expected[p]);
  }
  EXPECT_EQ(ids.size(), kPieces);
  EXPECT_FALSE(job.finished());
}

TEST(JobStateBudget, WhereTheBudgetCutsChangesNoResult) {
  const RunRecord unbounded = drive::finished(config(kCaseE, budget(0)));
  ASSERT_TRUE(unbounded.cells[0].complete);
  EXPECT_EQ(unbounded.cells[0].report.cusps.size(), 4u);
  EXPECT_EQ(unbounded.cells[0].report.nodes.size(), 2u);
  for (const int b : {20000, 500, 37}) {
    SCOPED_TRACE("item_budget = " + std::to_string(b));
    JobState job(config(kCaseE, budget(b)));
    const std::size_t initial = job.available();
    const std::size_t units = drive::run(job);
    if (b < 100) {  // the longest items of case e are cut
      EXPECT_GT(job.progress().cuts, 0u);
      EXPECT_GT(units, initial);
    }
    drive::expect_same_results(unbounded, job.snapshot("complete", 1.0, 1, Balance()));
  }
  // Cut pieces run last first, and donations on top.
  drive::expect_same_results(unbounded, drive::finished(config(kCaseE, budget(37)), {.reverse = true, .donate = true}));
}

TEST(JobStateSplit, ADonationQueuesTheGivenBoxesFirstAndKeepsTheRestRunning) {
  JobState job(config(kCaseE, budget(0)));
  // A node item: enough boxes to share after one slice.
  Unit u = job.take();
  while (u.item.kind == SearchKind::Cusp) {
    drive::run_unit(job, u, false);
    u = job.take();
  }
  ItemRun run(job.analysis(u.cell), u.item, 0);
  ASSERT_FALSE(run.step(5));
  ASSERT_GE(run.pending(), 2u);
  const std::size_t pending = run.pending(), queued = job.queued_items();
  const std::uint64_t done = job.progress().items_done;
  std::vector<FlatBox> given = run.runner().donate(pending / 2);
  const std::vector<FlatBox> given_copy = given;
  const ItemResult partial = run.runner().take_result();
  const std::uint64_t kept = job.split(u.item.id, partial, std::move(given), run.runner().pending_boxes());
  EXPECT_NE(kept, u.item.id);
  EXPECT_EQ(job.progress().items_done, done + 1);  // the part before the split
  EXPECT_EQ(job.progress().items_running, 1u);     // the kept part
  EXPECT_EQ(job.queued_items(), queued + 1);
  const Unit g = job.take();  // first in line
  EXPECT_EQ(g.item.kind, u.item.kind);
  EXPECT_EQ(g.item.boxes, given_copy);
  EXPECT_THROW(job.complete(u.item.id, partial), std::logic_error);  // the old id is gone
  while (!run.step()) {
  }
  job.complete(kept, run.outcome().result);
  drive::run_unit(job, g, false);
  drive::run(job);
  EXPECT_TRUE(job.finished());
  drive::expect_same_results(drive::finished(config(kCaseE, budget(0))), job.snapshot("complete", 1.0, 1, Balance()));
}

TEST(JobStateMerge, QueuedItemsOfOneSearchTravelAsOne) {
  JobState job(config(kCaseE));
  const std::size_t queued = job.queued_items();
  const Unit u = job.take(5);
  ASSERT_EQ(u.kind, Unit::Kind::Item);
  EXPECT_EQ(u.items, 5u);
  EXPECT_EQ(u.item.boxes.size(), 5u);  // initial items hold one box each
  EXPECT_EQ(job.queued_items(), queued - 5);
  EXPECT_EQ(job.progress().items_running, 1u);
  // Never across searches: the 16 cusp items, then node items.
  const Unit rest = job.take(100);
  EXPECT_EQ(rest.items, 11u);
  EXPECT_EQ(rest.item.kind, SearchKind::Cusp);
  EXPECT_EQ(job.take(1).item.kind, SearchKind::Node);
  const RunRecord plain = drive::finished(config(kCaseE));
  drive::expect_same_results(plain, drive::finished(config(kCaseE), {.merge = 7}));
  drive::expect_same_results(plain, drive::finished(config(kCaseE, budget(37)), {.donate = true, .merge = 300}));
}

TEST(JobStateSplit, DonationsEverywhereChangeNoResult) {
  drive::expect_same_results(drive::finished(config(kCaseE)), drive::finished(config(kCaseE), {.donate = true}));
}

// Hard robot 1 of issue 11 (a cusp with smallest singular value 4.5e-5), cusps only: its
// cusps are decided only by the attack below the precision (deep_attack.hpp), which runs
// inside a box however the work is cut.
const std::string kHard =
    "[manipulator]\nd2 = 1\nd3 = 0.5755\nd4 = 0.7599\nr2 = 0.0001\nr3 = -0.5518\n[search]\nnodes = no\n"
    "theta2 = [-3.14159265358979324, 3.14159265358979324]\n"
    "theta3 = [-3.14159265358979324, 3.14159265358979324]\n";

TEST(JobStateSplit, TheAttackBelowThePrecisionGivesTheSameResultsWhereverTheWorkIsCut) {
  const RunRecord whole = drive::finished(config(kHard, budget(0)));
  const CaseReport& r = whole.cells[0].report;
  EXPECT_TRUE(r.cusps_proved());
  EXPECT_EQ(r.cusps.size(), 2u);
  // Without the attack (floor = precision) the same search leaves boxes undecided.
  const RunRecord shallow = drive::finished(config(kHard, "floor = 1e-4\n"));
  EXPECT_FALSE(shallow.cells[0].report.cusp_undecided.empty());
  drive::expect_same_results(whole, drive::finished(config(kHard, budget(20)), {.reverse = true, .donate = true}));
  drive::expect_same_results(whole, drive::finished(config(kHard, budget(300)), {.donate = true}));
}

TEST(JobStateOrder, UndecidedBoxesInCanonicalOrderWhateverTheOrderOfCompletion) {
  const RunRecord forward = drive::finished(config(kCoarse));
  const CaseReport& r = forward.cells[0].report;
  ASSERT_GT(r.cusp_undecided.size(), 5u);
  for (std::size_t i = 1; i < r.cusp_undecided.size(); ++i) {
    const Box<2>&a = r.cusp_undecided[i - 1].box, &b = r.cusp_undecided[i].box;
    EXPECT_LE(std::make_tuple(lo(a(0)), hi(a(0)), lo(a(1)), hi(a(1))),
              std::make_tuple(lo(b(0)), hi(b(0)), lo(b(1)), hi(b(1))))
        << i;
  }
  drive::expect_same_results(forward, drive::finished(config(kCoarse), {.reverse = true}));
  drive::expect_same_results(forward, drive::finished(config(kCoarse, budget(20)), {.reverse = true, .donate = true}));
}

TEST(JobStateWholeCells, SweepCellsGoOutWholeAndCutCellsGiveTheSameResults) {
  JobState job(config(kSweep));
  ASSERT_EQ(job.queued_items(), 0u);  // nothing split here
  ASSERT_EQ(job.available(), 5u);
  const Unit u = job.take();
  EXPECT_EQ(u.kind, Unit::Kind::Cell);
  EXPECT_EQ(job.progress().cells_out, 1u);
  drive::run_unit(job, u, false);
  drive::run(job);
  const RunRecord whole = job.snapshot("complete", 1.0, 1, Balance());
  ASSERT_GT(whole.cells.size(), 5u);  // some of the 5 grid cells refined
  EXPECT_EQ(job.progress().cuts, 0u);

  JobState cut(config(kSweep, budget(40)));
  drive::run(cut, {.reverse = true, .donate = true});
  EXPECT_GT(cut.progress().cuts, 5u);  // cells cut, their items cut again
  drive::expect_same_results(whole, cut.snapshot("complete", 1.0, 1, Balance()));
  drive::expect_same_results(whole, drive::finished(config(kSweep, budget(0)), {.reverse = true}));
}

TEST(JobStateWholeCells, ACellCutEarlyHandsBackEverything) {
  JobState job(config(kSweep, budget(0)));
  const Unit u = job.take();
  CellRun run(job.analysis(u.cell), u.cell, 0);
  for (int i = 0; i < 3; ++i) ASSERT_FALSE(run.step(5));
  run.stop_early();  // as a worker asked to share does
  EXPECT_TRUE(run.step());
  CellOutcome o = run.outcome(0.0);
  EXPECT_FALSE(o.done);
  EXPECT_TRUE(o.cut.has_value());  // the first item, 15 boxes in
  EXPECT_TRUE(o.finished.empty());
  EXPECT_FALSE(o.unstarted.empty());
  job.complete_cell(std::move(o));
  EXPECT_GT(job.queued_items(), 0u);  // the cell is split here now
  EXPECT_EQ(job.progress().cells_out, 0u);
  drive::run(job);
  drive::expect_same_results(drive::finished(config(kSweep)), job.snapshot("complete", 1.0, 1, Balance()));
}

TEST(JobStateWholeCells, CellsOutWholeAtACheckpointAreBegunAgainOnResume) {
  const JobConfig c = config(kSweep, budget(300));
  JobState job(c);
  drive::run(job, {.stop_after = 4});
  // Some cells out whole (their work lost with the run), some cut into items, some done.
  std::vector<Unit> out;
  while (job.has_work() && out.size() < 3) out.push_back(job.take());
  const RunRecord cut = job.snapshot("interrupted", 1.0, 2, Balance());
  std::size_t open = 0;
  for (const CellState& s : cut.cells) open += s.complete ? 0 : 1;
  ASSERT_GT(open, 0u);

  drive::expect_same_results(drive::finished(c), drive::finished_after_resume(c, cut));
}


// [sweep] give_up (src/DESIGN.md §Work items): a cell that cannot be proved stops at its
// first undecided box, and its report is the same however the work was cut.
const std::string kOneCell =
    "[manipulator]\nd2 = 1\nd4 = 0.35\nr2 = 0.5\n"
    "[search]\n"
    "theta2 = [-3.14159265358979324, 3.14159265358979324]\n"
    "theta3 = [-3.14159265358979324, 3.14159265358979324]\n"
    "cusp_precision = 1e-2\nnodes = no\n{extra}"
    "[sweep]\n";

TEST(JobStateGiveUp, ACellAcrossACountChangeGivesUpTheSameWayWhereverTheWorkIsCut) {
  // 0 cusps at d3 = 1.2, 4 at 1.4 (the oracle's census, tests/solver/test_continuation.cpp).
  const std::string across = kOneCell + "d3 = [1.2, 1.4] / 1\n";
  const RunRecord whole = drive::finished(config(across, budget(0)));
  ASSERT_EQ(whole.cells.size(), 1u);
  const CellState& c = whole.cells[0];
  EXPECT_EQ(c.status, CellStatus::Boundary);
  EXPECT_TRUE(c.report.given_up);
  EXPECT_FALSE(fully_proved(c.report));
  EXPECT_EQ(counts_of(c.report).cusps, -1);
  EXPECT_TRUE(c.report.cusps.empty() && c.report.cusp_undecided.empty());
  EXPECT_EQ(c.report.cusp_stats.boxes, 0u);  // what was searched before it gave up depends on the cut
  for (const int b : {40, 300}) {
    SCOPED_TRACE("item_budget = " + std::to_string(b));
    JobState job(config(across, budget(b)));
    drive::run(job, {.reverse = true, .donate = true});
    EXPECT_GT(job.progress().cuts, 0u);
    drive::expect_same_results(whole, job.snapshot("complete", 1.0, 1, Balance()));
  }
  // Searched to the end, the same cell lists why it is not proved: the count may change.
  const RunRecord full = drive::finished(config(across + "give_up = no\n", budget(0)));
  const CellState& f = full.cells[0];
  EXPECT_EQ(f.status, CellStatus::Boundary);
  EXPECT_FALSE(f.report.given_up);
  ASSERT_FALSE(f.report.cusp_undecided.empty());
  EXPECT_TRUE(std::any_of(f.report.cusp_undecided.begin(), f.report.cusp_undecided.end(),
                          [](const UndecidedBox<2>& u) { return u.why == Undecided::Bifurcation; }));
  EXPECT_GT(f.report.cusp_stats.boxes, 0u);
}

TEST(JobStateGiveUp, AProvedCellIsTheSameWithOrWithoutGivingUp) {
  const std::string proved = kOneCell + "d3 = [1.5, 1.7] / 1\n";  // 4 cusps throughout
  const RunRecord a = drive::finished(config(proved));
  ASSERT_EQ(a.cells[0].status, CellStatus::Proved);
  EXPECT_FALSE(a.cells[0].report.given_up);
  EXPECT_EQ(a.cells[0].report.cusps.size(), 4u);
  drive::expect_same_results(a, drive::finished(config(proved + "give_up = no\n")));
}

}  // namespace
