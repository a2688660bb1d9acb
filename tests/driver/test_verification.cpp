// [sweep] verify = N: the verdict of a design against its cell, the designs drawn in a
// cell, their settings, and JobState giving every proved cell N verification cells that
// are no sweep cells, the same whatever the order items complete in, and across a resume;
// and what the summary says of undecided boxes and of a sweep on a J with a border.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cfenv>
#include <sstream>

#include "drive.hpp"
#include "mpi/driver/job_state.hpp"
#include "mpi/driver/summary.hpp"
#include "mpi/driver/verification.hpp"

using namespace thom;

namespace {

// ---- the verdict: a small pure function

TEST(VerificationVerdict, AgreesWhenProvedWithTheSameCounts) {
  EXPECT_EQ(verification_verdict({4, 2}, {4, 2}, true), Verdict::Agrees);
  EXPECT_EQ(verification_verdict({0, -1}, {0, -1}, true), Verdict::Agrees);
}

TEST(VerificationVerdict, DisagreesWhenProvedWithOtherCounts) {
  // The cell's claimed count deliberately wrong: a proved design must disagree.
  EXPECT_EQ(verification_verdict({3, 2}, {4, 2}, true), Verdict::Disagrees);
  EXPECT_EQ(verification_verdict({4, 0}, {4, 2}, true), Verdict::Disagrees);
  EXPECT_EQ(verification_verdict({0, -1}, {4, -1}, true), Verdict::Disagrees);
}

TEST(VerificationVerdict, InconclusiveWhenTheDesignIsNotFullyProved) {
  EXPECT_EQ(verification_verdict({4, 2}, {4, 2}, false), Verdict::Inconclusive);
  EXPECT_EQ(verification_verdict({3, 2}, {4, 2}, false), Verdict::Inconclusive);  // not a disagreement
}

TEST(VerificationVerdict, ComparesOnlySearchesThatRan) {
  EXPECT_EQ(verification_verdict({4, -1}, {4, -1}, true), Verdict::Agrees);
  EXPECT_EQ(verification_verdict({-1, 2}, {-1, 2}, true), Verdict::Agrees);
  EXPECT_EQ(verification_verdict({-1, 2}, {-1, 1}, true), Verdict::Disagrees);
}

TEST(VerificationVerdict, CountsAndProofOfAReport) {
  CaseReport r;
  r.cusps_searched = true;
  r.cusps.resize(4);
  EXPECT_EQ(counts_of(r).cusps, 4);
  EXPECT_EQ(counts_of(r).nodes, -1);
  EXPECT_TRUE(fully_proved(r));
  r.nodes_searched = true;
  r.nodes.resize(2);
  EXPECT_EQ(counts_of(r).nodes, 2);
  EXPECT_TRUE(fully_proved(r));
  r.pair_undecided.resize(1);
  EXPECT_FALSE(fully_proved(r));
  r.pair_undecided.clear();
  r.cusp_undecided.resize(1);
  EXPECT_FALSE(fully_proved(r));
}

// ---- designs and settings

const std::string kSweep =
    "[manipulator]\nd2 = 1\nd4 = 0.35\nr2 = 0.5\n"
    "[search]\n"
    "theta2 = [-3.14159265358979324, 3.14159265358979324]\n"
    "theta3 = [-3.14159265358979324, 3.14159265358979324]\n"
    "cusp_precision = 1e-2\nnodes = no\n"
    "[sweep]\nd3 = [0.7, 1.7] / 5\n";

JobConfig sweep_config(int verify, const std::string& extra = "") {
  return parse_config("verify.cfg", kSweep + extra + "verify = " + std::to_string(verify) + "\n");
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// A sweep of d3 and r3, and one cell of it.
JobConfig two_axis_config() { return parse_config("v.cfg", kSweep + "r3 = [0, 0.5] / 2\n"); }
Parameters two_axis_cell(const JobConfig& c) {
  Parameters cell = c.manipulator;
  cell.d3 = Interval(1.1, 1.3, true);
  cell.r3 = Interval(0.0, 0.25, true);
  return cell;
}

TEST(VerificationDesigns, InsideTheCellExactAndDeterministic) {
  const JobConfig c = two_axis_config();
  const Parameters cell = two_axis_cell(c);
  const std::vector<Parameters> a = verification_designs(cell, c.sweep, 50);
  ASSERT_EQ(a.size(), 50u);
  for (const Parameters& d : a) {
    for (const int p : {1, 4}) {  // swept: single doubles inside the cell
      EXPECT_EQ(lo(d[p]), hi(d[p]));
      EXPECT_GE(lo(d[p]), lo(cell[p]));
      EXPECT_LE(hi(d[p]), hi(cell[p]));
    }
    for (const int p : {0, 2, 3, 5, 6}) {  // the others as in the cell, bit for bit
      EXPECT_EQ(bits(lo(d[p])), bits(lo(cell[p])));
      EXPECT_EQ(bits(hi(d[p])), bits(hi(cell[p])));
    }
  }
  // Spread over the cell, not stuck at a corner.
  double sum = 0.0;
  for (const Parameters& d : a) sum += (lo(d.d3) - 1.1) / 0.2;
  EXPECT_NEAR(sum / 50, 0.5, 0.15);
  // The same designs again, also when the caller rounds upward; a prefix for fewer.
  std::fesetround(FE_UPWARD);
  const std::vector<Parameters> b = verification_designs(cell, c.sweep, 50);
  std::fesetround(FE_TONEAREST);
  const std::vector<Parameters> first = verification_designs(cell, c.sweep, 3);
  for (std::size_t k = 0; k < a.size(); ++k)
    for (int p = 0; p < 7; ++p) {
      EXPECT_EQ(bits(lo(a[k][p])), bits(lo(b[k][p])));
      if (k < 3) {
        EXPECT_EQ(bits(lo(a[k][p])), bits(lo(first[k][p])));
      }
    }
  // Another cell, other designs.
  Parameters next = cell;
  next.d3 = Interval(1.3, 1.5, true);
  EXPECT_NE(lo(verification_designs(next, c.sweep, 1)[0].r3), lo(a[0].r3));
  EXPECT_TRUE(verification_designs(cell, c.sweep, 0).empty());
}

TEST(WitnessDesigns, NearTheCornersFirstInOppositePairsThenDrawnInsideTheMargin) {
  const JobConfig c = two_axis_config();
  const Parameters cell = two_axis_cell(c);
  const std::vector<Parameters> w = witness_designs(cell, c.sweep, 9);
  ASSERT_EQ(w.size(), 9u);
  // Where a coordinate lies, in margins from the low face (0 … 1/kWitnessMargin).
  auto margins = [&](const Parameters& d, int p) { return (lo(d[p]) - lo(cell[p])) / width(cell[p]) / kWitnessMargin; };
  const int n = static_cast<int>(1.0 / kWitnessMargin + 0.5);
  // Corners k and 3 − k side by side: (low, low), (high, high), (high, low), (low, high);
  // each coordinate 1 to 2 margins from its face.
  const bool high[4][2] = {{false, false}, {true, true}, {true, false}, {false, true}};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 2; ++j) {
      const double m = margins(w[k], j == 0 ? 1 : 4);
      EXPECT_GE(high[k][j] ? n - m : m, 1.0 - 1e-9) << k << ", " << j;
      EXPECT_LE(high[k][j] ? n - m : m, 2.0 + 1e-9) << k << ", " << j;
    }
  for (const Parameters& d : w) {
    for (const int p : {1, 4}) {  // swept: single doubles in the middle 90% of the leaf
      EXPECT_EQ(lo(d[p]), hi(d[p]));
      EXPECT_GE(margins(d, p), 1.0 - 1e-9);
      EXPECT_LE(margins(d, p), n - 1.0 + 1e-9);
    }
    for (const int p : {0, 2, 3, 5, 6}) EXPECT_EQ(bits(lo(d[p])), bits(lo(cell[p])));
  }
  // Every witness its own design.
  for (int k = 1; k < 9; ++k)
    for (int j = 0; j < k; ++j) EXPECT_FALSE(lo(w[k].d3) == lo(w[j].d3) && lo(w[k].r3) == lo(w[j].r3)) << k;
  // Fewer witnesses: a prefix (2: one pair of opposite corners), the same in any rounding mode.
  std::fesetround(FE_DOWNWARD);
  const std::vector<Parameters> two = witness_designs(cell, c.sweep, 2);
  std::fesetround(FE_TONEAREST);
  ASSERT_EQ(two.size(), 2u);
  for (int k = 0; k < 2; ++k)
    for (int p = 0; p < 7; ++p) EXPECT_EQ(bits(lo(two[k][p])), bits(lo(w[k][p])));
  // One swept axis: near its two ends, then drawn.
  const JobConfig one = parse_config("w1.cfg", kSweep);
  const std::vector<Parameters> line = witness_designs(cell, one.sweep, 3);
  EXPECT_LE(margins(line[0], 1), 2.0 + 1e-9);
  EXPECT_GE(margins(line[1], 1), n - 2.0 - 1e-9);
  EXPECT_TRUE(witness_designs(cell, c.sweep, 0).empty());
}

// A square leaf of a symmetric grid has two corners on the onset d4 = d3, where the two
// internal-motion lines are one double line (a singular design): no witness is drawn there.
TEST(WitnessDesigns, NoneOnTheDiagonalOfASquareLeaf) {
  const JobConfig c = parse_config("w.cfg", kSweep + "d4 = [0.2, 4] / 10\n");
  for (const double a : {0.2, 0.84125, 1.2925, 3.31125}) {
    Parameters leaf = c.manipulator;
    leaf.d3 = leaf.d4 = Interval(a, a + 0.02375, true);
    for (const Parameters& d : witness_designs(leaf, c.sweep, 8)) {
      EXPECT_NE(lo(d.d3), lo(d.d4)) << "a witness of the leaf at " << a << " has d3 = d4";
      EXPECT_GT(std::abs(lo(d.d3) - lo(d.d4)), 1e-6 * 0.02375);
    }
  }
}

TEST(VerificationDesigns, SettingsOfAVerificationCell) {
  const JobConfig c = sweep_config(2);
  const SearchSettings sweep = cell_settings(c, CellRole::Sweep, 0);
  const SearchSettings verify = cell_settings(c, CellRole::Verification, 0);
  EXPECT_EQ(sweep.cusp_precision, 1e-2);
  EXPECT_EQ(verify.cusp_precision, 1e-4);
  EXPECT_EQ(verify.band(), sweep.band());  // the job's band width kept
  EXPECT_EQ(verify.node_precision, sweep.node_precision);
  std::string text = kSweep;
  text.replace(text.find("cusp_precision = 1e-2"), 21, "cusp_precision = 1e-5");
  const JobConfig fine = parse_config("v.cfg", text + "verify = 1\n");
  EXPECT_EQ(cell_settings(fine, CellRole::Verification, 0).cusp_precision, 1e-5);
}

// [sweep] leaf_precision: only the sweep cells at refine_depth are searched finer.
TEST(VerificationDesigns, SettingsOfALeafCell) {
  const JobConfig c = parse_config("v.cfg", std::string(kSweep) + "refine_depth = 2\nleaf_precision = 1e-3\n");
  EXPECT_EQ(cell_settings(c, CellRole::Sweep, 0).cusp_precision, 1e-2);
  EXPECT_EQ(cell_settings(c, CellRole::Sweep, 1).cusp_precision, 1e-2);
  EXPECT_EQ(cell_settings(c, CellRole::Sweep, 2).cusp_precision, 1e-3);
  EXPECT_EQ(cell_settings(c, CellRole::Sweep, 2).band(), cell_settings(c, CellRole::Sweep, 0).band());
  EXPECT_EQ(cell_settings(c, CellRole::Witness, 2).cusp_precision, 1e-4);
  const JobConfig plain = sweep_config(2);
  EXPECT_EQ(cell_settings(plain, CellRole::Sweep, plain.sweep.refine_depth).cusp_precision, 1e-2);
}

// ---- JobState

std::size_t run_job(JobState& job, bool reverse = false, std::size_t stop_after = SIZE_MAX) {
  return drive::run(job, {.reverse = reverse, .stop_after = stop_after});
}

RunRecord finished(const JobConfig& c, bool reverse = false) { return drive::finished(c, {.reverse = reverse}); }

void expect_same_verification(const RunRecord& a, const RunRecord& b) {
  ASSERT_EQ(a.verified.size(), b.verified.size());
  for (std::size_t i = 0; i < a.verified.size(); ++i) {
    const VerifyRecord &x = a.verified[i], &y = b.verified[i];
    EXPECT_EQ(x.cell, y.cell);
    EXPECT_EQ(x.sample, y.sample);
    EXPECT_EQ(x.cusps, y.cusps);
    EXPECT_EQ(x.verdict, y.verdict);
    for (int p = 0; p < 7; ++p) EXPECT_EQ(bits(lo(x.design[p])), bits(lo(y.design[p])));
  }
}

TEST(JobStateVerification, ProvedCellsGetTheirDesignsAndStaySweepCells) {
  const int n = 3;
  const JobConfig c = sweep_config(n);
  const RunRecord plain = finished(sweep_config(0));
  const RunRecord run = finished(c);
  EXPECT_TRUE(plain.verified.empty());

  // The sweep itself is untouched: same cells, statuses and counts as without verify.
  ASSERT_EQ(run.cells.size(), plain.cells.size());
  int proved = 0;
  for (std::size_t i = 0; i < run.cells.size(); ++i) {
    EXPECT_EQ(run.cells[i].role, CellRole::Sweep);  // no verification cell left
    EXPECT_EQ(run.cells[i].status, plain.cells[i].status);
    EXPECT_EQ(run.cells[i].report.cusps.size(), plain.cells[i].report.cusps.size());
    proved += run.cells[i].status == CellStatus::Proved ? 1 : 0;
  }
  ASSERT_GT(proved, 0);
  ASSERT_LT(proved, static_cast<int>(run.cells.size()));  // cells not proved get no designs

  // N designs per proved cell, in cell then sample order, inside their cell, agreeing.
  ASSERT_EQ(run.verified.size(), static_cast<std::size_t>(n * proved));
  for (std::size_t i = 0; i < run.verified.size(); ++i) {
    const VerifyRecord& v = run.verified[i];
    const CellState& cell = run.cells.at(v.cell);
    EXPECT_EQ(cell.status, CellStatus::Proved);
    EXPECT_EQ(v.sample, static_cast<std::int32_t>(i % n));
    const Parameters expected = verification_designs(cell.params, c.sweep, n)[v.sample];
    EXPECT_EQ(bits(lo(v.design.d3)), bits(lo(expected.d3)));
    EXPECT_EQ(lo(v.design.d3), hi(v.design.d3));
    EXPECT_GE(lo(v.design.d3), lo(cell.params.d3));
    EXPECT_LE(hi(v.design.d3), hi(cell.params.d3));
    EXPECT_EQ(v.cusps, static_cast<std::int32_t>(cell.report.cusps.size()));
    EXPECT_EQ(v.nodes, -1);
    EXPECT_EQ(v.verdict, Verdict::Agrees);
  }
  // The summary counts sweep cells only, and reports the designs.
  std::ostringstream with, without;
  print_summary(with, run, "out.h5");
  print_summary(without, plain, "out.h5");
  const std::string a = with.str(), b = without.str();
  EXPECT_EQ(a.substr(a.find("sweep:"), a.find("verify:") - a.find("sweep:")),
            b.substr(b.find("sweep:"), b.find("written") - b.find("sweep:")));
  EXPECT_NE(a.find("verify: " + std::to_string(n * proved) + " designs in " + std::to_string(proved) +
                   " proved cells: 0 disagreements, 0 inconclusive\n"),
            std::string::npos)
      << a;
  EXPECT_EQ(exit_status(run), 0);
}

TEST(JobStateVerification, SameDesignsWhateverTheOrderOfCompletion) {
  const JobConfig c = sweep_config(2);
  expect_same_verification(finished(c), finished(c, true));
}

TEST(JobStateVerification, OpenVerificationCellsSurviveAResume) {
  const JobConfig c = sweep_config(2);
  // Stop while verification cells are open: halfway through the items they add.
  JobState plain(sweep_config(0)), full(c), job(c);
  const std::size_t sweep_items = run_job(plain), all_items = run_job(full);
  ASSERT_GT(all_items, sweep_items);
  const RunRecord whole = full.snapshot("complete", 1.0, 1, Balance());
  run_job(job, false, (sweep_items + all_items) / 2);
  RunRecord cut = job.snapshot("interrupted", 1.0, 1, Balance());
  std::size_t open = 0;
  for (const CellState& s : cut.cells) open += s.role == CellRole::Verification ? 1 : 0;
  ASSERT_GT(open, 0u);
  ASSERT_FALSE(cut.verified.empty());
  EXPECT_EQ(cut.cells.back().role, CellRole::Verification);  // after every sweep cell

  const RunRecord end = drive::finished_after_resume(c, cut);
  EXPECT_EQ(end.cells.size(), whole.cells.size());
  expect_same_verification(whole, end);
}

TEST(JobStateVerification, ADisagreementIsLoudAndExitsWithThree) {
  RunRecord run = finished(sweep_config(2));
  ASSERT_FALSE(run.verified.empty());
  // A record in which one design was proved with another count than its cell claims.
  VerifyRecord& v = run.verified[1];
  const std::int32_t claimed = static_cast<std::int32_t>(run.cells[v.cell].report.cusps.size());
  v.cusps = claimed + 2;
  v.verdict = verification_verdict(counts_of(run.cells[v.cell].report), {v.cusps, v.nodes}, true);
  ASSERT_EQ(v.verdict, Verdict::Disagrees);
  run.verified[0].verdict = Verdict::Inconclusive;
  std::ostringstream out;
  print_summary(out, run, "out.h5");
  const std::string s = out.str();
  EXPECT_NE(s.find("1 disagreements, 1 inconclusive"), std::string::npos) << s;
  char d3[64];
  std::snprintf(d3, sizeof d3, "d3 = %.17g", lo(v.design.d3));
  const std::string loud = "VERIFY DISAGREEMENT: design " + std::string(d3) + " (sample 1 of cell " +
                           std::to_string(v.cell) + ", d3 in [";
  EXPECT_NE(s.find(loud), std::string::npos) << s;
  EXPECT_NE(s.find("the cell is proved with " + std::to_string(claimed) + " cusps, the design with " +
                   std::to_string(claimed + 2) + " cusps\n"),
            std::string::npos)
      << s;
  EXPECT_EQ(exit_status(run), 3);
}

// A tolerance box searched for nodes alone (no cusps: no continuation, which starts from
// the cusps) leaves boxes narrower than their roots' motion undecided
// (Undecided::RootMotion); the summary says how many and what would prove the counts. The
// same box with the cusps searched goes by continuation and is proved: no such line.
TEST(Summary, NamesTheBoxesNarrowerThanTheirRootsMotion) {
  const std::string robot = "[manipulator]\nd2 = 1\nd3 = [1.495, 1.505]\nd4 = 0.7\nr2 = 0.5\n[search]\n";
  const RunRecord plain = finished(parse_config("tol.cfg", robot + "cusps = no\n"));
  ASSERT_EQ(plain.cells.size(), 1u);
  const CaseReport& r = plain.cells[0].report;
  std::size_t moving = 0;  // counted here, not by CaseReport::root_motion_boxes, which the summary uses
  for (const auto* boxes : {&r.node_undecided, &r.pair_undecided})
    for (const auto& u : *boxes) moving += u.why == Undecided::RootMotion;
  ASSERT_GT(moving, 0u);
  std::ostringstream out;
  print_summary(out, plain, "out.h5");
  EXPECT_NE(out.str().find("undecided: " + std::to_string(moving) + " box(es) narrower than their root's motion"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("cusps = yes"), std::string::npos) << out.str();
  const RunRecord both = finished(parse_config("both.cfg", robot));
  ASSERT_TRUE(both.cells[0].report.cusps_proved() && both.cells[0].report.nodes_proved());
  std::ostringstream quiet;
  print_summary(quiet, both, "out.h5");
  EXPECT_EQ(quiet.str().find("narrower than their root's motion"), std::string::npos) << quiet.str();
}

}  // namespace
