// Chart cells (issue 12) against the oracle's census (tests/reference), run as a user's
// sweep runs them: the job's bookkeeping (JobState) over its cells, serially.
//
// 1. Node counts over cells: sweep cells of the (d3, d4) chart at d2 = 1, r2 = 0.5,
//    r3 = 0 — with and without internal motion — must be proved with cusp AND node
//    counts (continuation over the cell), and the oracle must find those counts at the
//    cell's corners and at random designs inside it.
// 2. Certified boundaries ([sweep] witnesses): a leaf left unproved is certified when two
//    designs inside it are proved with different classes; the oracle must agree with
//    each witness (counts and internal motion), so the two designs really differ.
// 3. A single tolerance box across the onset of internal motion holds two classes: it
//    is not searched, and says so; one where every robot has the lines is searched.
// 4. A leaf next to a class change, proved at [sweep] leaf_precision, or by a second
//    search once its witnesses leave it unexplained ([sweep] retry_precision).
// 5. Cells of the whole classification, r2 wide too: (d3, d4, r2) are all coordinates of
//    the continuation boxes (src/search/swept.hpp); the oracle must find the counts at
//    the cell's 8 corners and at random designs inside it.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>

#include "census.hpp"
#include "drive.hpp"
#include "io/boundary_witness.hpp"
#include "search/internal_motion.hpp"
#include "search/sub_cell.hpp"
#include "search/swept.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

reference::Design design(double d3, double d4, double r2 = 0.5) {
  reference::Design d;
  d.d2 = "1", d.r2 = exact(r2), d.r3 = "0", d.d3 = exact(d3), d.d4 = exact(d4);
  return d;
}

std::string sweep_text(const std::string& d3, const std::string& d4, bool nodes, int refine, int witnesses,
                       const std::string& precision = "5e-3") {
  return "[manipulator]\nd2 = 1\nr2 = 0.5\nr3 = 0\n[search]\n"
         "theta2 = [-3.14159265358979324, 3.14159265358979324]\n"
         "theta3 = [-3.14159265358979324, 3.14159265358979324]\ncusp_precision = " + precision + "\n" +
         std::string(nodes ? "" : "nodes = no\n") + "[sweep]\nd3 = " + d3 + "\nd4 = " + d4 +
         "\nrefine_depth = " + std::to_string(refine) + "\nwitnesses = " + std::to_string(witnesses) + "\n";
}

struct Cell {
  std::string name, d3, d4;  // one sweep cell: "[lo, hi] / 1"
  std::string precision = "5e-3";
};
void PrintTo(const Cell& c, std::ostream* os) { *os << c.name; }

// Cells without a count change inside (the oracle's census at many designs says so):
// 4 cusps and no node; no cusp, no node; and two internal-motion cells (every robot has
// the lines θ3 = ±arccos(−d3/d4)): 2 cusps and 2 nodes, no cusp and 2 nodes. Then wide
// cells, proved since the continuation reads systems of its parameter sub-boxes
// (src/search/sub_cell.hpp; before, none of them was): 0.2 wide with 4 cusps and 2 nodes,
// 0.2 wide with internal motion, 0.4 wide with 4 cusps and no node.
const Cell kCells[] = {
    {"d3_2_0_2_1_d4_1_0_1_1", "[2.0, 2.1] / 1", "[1.0, 1.1] / 1"},
    {"d3_0_6_0_7_d4_0_3_0_4", "[0.6, 0.7] / 1", "[0.3, 0.4] / 1"},
    {"d3_1_0_1_1_d4_2_0_2_1", "[1.0, 1.1] / 1", "[2.0, 2.1] / 1"},
    {"d3_0_3_0_4_d4_1_5_1_6", "[0.3, 0.4] / 1", "[1.5, 1.6] / 1"},
    {"d3_2_4_2_6_d4_0_4_0_6", "[2.4, 2.6] / 1", "[0.4, 0.6] / 1", "1e-3"},
    {"d3_0_8_1_0_d4_1_6_1_8", "[0.8, 1.0] / 1", "[1.6, 1.8] / 1", "1e-3"},
    {"d3_2_8_3_2_d4_1_2_1_6", "[2.8, 3.2] / 1", "[1.2, 1.6] / 1", "1e-3"},
};

// The oracle's counts and internal motion at the corners of a proved cell (of d3, d4 and
// r2 when it is wide) and at `inside` random designs in it: those of the cell.
void expect_the_oracles_counts(const thom::CellState& s, const std::string& name, int inside) {
  const thom::Interval axes[3] = {s.params.d3, s.params.d4, s.params.r2};
  const int corners = thom::wide_parameter(s.params.r2) ? 8 : 4;
  std::vector<std::array<double, 3>> points;
  for (int k = 0; k < corners; ++k)
    points.push_back({k & 1 ? thom::hi(axes[0]) : thom::lo(axes[0]), k & 2 ? thom::hi(axes[1]) : thom::lo(axes[1]),
                      k & 4 ? thom::hi(axes[2]) : thom::lo(axes[2])});
  std::seed_seq seed(name.begin(), name.end());
  std::mt19937_64 rng(seed);
  auto in = [&](const thom::Interval& x) { return std::uniform_real_distribution<double>(thom::lo(x), thom::hi(x))(rng); };
  for (int i = 0; i < inside; ++i) points.push_back({in(axes[0]), in(axes[1]), in(axes[2])});
  for (const auto& [d3, d4, r2] : points) {
    const reference::Census census = reference::take_census(design(d3, d4, r2), torus_census());
    const std::string at = name + " at d3 = " + exact(d3) + ", d4 = " + exact(d4) + ", r2 = " + exact(r2);
    ASSERT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0) << at;
    EXPECT_EQ(census.cusps.size(), s.report.cusps.size()) << at;
    EXPECT_EQ(census.nodes.size(), s.report.nodes.size()) << at;
    EXPECT_EQ(!census.internal_motion.empty(), s.internal_motion.everywhere()) << at;
  }
  std::cout << name << ": " << s.report.cusps.size() << " cusps, " << s.report.nodes.size() << " nodes, "
            << (s.internal_motion.everywhere() ? "internal motion" : "no internal motion") << "; oracle agrees at "
            << points.size() << " designs" << std::endl;
}

class ChartCell : public ::testing::TestWithParam<Cell> {};

TEST_P(ChartCell, CuspAndNodeCountsAreProvedAndTheOracleFindsThemInside) {
  const Cell& cell = GetParam();
  const thom::JobConfig c = thom::parse_config(cell.name + ".cfg", sweep_text(cell.d3, cell.d4, true, 0, 0, cell.precision));
  const thom::RunRecord run = thom::drive::finished(c);
  ASSERT_EQ(run.cells.size(), 1u);
  const thom::CellState& s = run.cells[0];
  ASSERT_EQ(s.status, thom::CellStatus::Proved) << cell.name << ": " << s.report.cusp_undecided.size() << " + "
                                                << s.report.node_undecided.size() << " + "
                                                << s.report.pair_undecided.size() << " boxes undecided";
  EXPECT_TRUE(s.report.cusps_at_centre && s.report.nodes_at_centre) << "counts proved for the cell, not a point";
  expect_the_oracles_counts(s, cell.name, 4);
}

INSTANTIATE_TEST_SUITE_P(ChartR2Half, ChartCell, ::testing::ValuesIn(kCells),
                         [](const auto& info) { return info.param.name; });

// Around the onset of internal motion (d3 = d4) and the cusp-count changes near it, cusps
// only: every leaf is a boundary; those certified must be so for the oracle too, and every
// leaf the onset crosses is certified (witnesses at its corners). A leaf that only
// touches the onset, at a corner, is certified by it (BoundaryVerdict::Onset): the oracle
// finds one (double) line at that corner and 0 or 2 at a witness.
TEST(BoundaryLeaves, CertifiedBoundariesHaveTwoDesignsThatTheOracleSeparates) {
  const thom::JobConfig c = thom::parse_config("onset.cfg", sweep_text("[0.4, 0.6] / 2", "[0.4, 0.6] / 2", false, 1, 4));
  const thom::RunRecord run = thom::drive::finished(c);
  const std::vector<thom::BoundaryRecord> leaves = thom::certify_boundaries(run);
  ASSERT_FALSE(leaves.empty());
  std::size_t certified = 0, straddling = 0, onset = 0;
  for (const thom::BoundaryRecord& b : leaves) {
    EXPECT_EQ(run.cells[b.cell].status, thom::CellStatus::Boundary);
    EXPECT_EQ(b.drawn, 4);
    // A leaf the onset crosses has witnesses on both of its sides (two corners of four).
    const thom::Parameters& p = run.cells[b.cell].params;
    const bool meets = !(thom::hi(p.d3) < thom::lo(p.d4)) && !(thom::hi(p.d4) < thom::lo(p.d3));
    EXPECT_EQ(thom::reaches_the_onset(p), meets) << "cell " << b.cell;
    if (meets) {
      EXPECT_NE(b.verdict, thom::BoundaryVerdict::SameClass) << "cell " << b.cell << " meets d4 = d3";
    }
    if (b.verdict == thom::BoundaryVerdict::Onset) {
      ++onset;
      const double at = std::max(thom::lo(p.d3), thom::lo(p.d4));  // d3 = d4 = at: a robot of the leaf
      ASSERT_TRUE(thom::contains(p.d3, at) && thom::contains(p.d4, at));
      EXPECT_EQ(reference::take_census(design(at, at), torus_census()).internal_motion.size(), 1u);
      bool other = false;
      for (const thom::VerifyRecord& w : run.verified)
        if (w.role == thom::CellRole::Witness && w.cell == b.cell)
          other = other || reference::take_census(design(thom::lo(w.design.d3), thom::lo(w.design.d4)), torus_census())
                                   .internal_motion.size() != 1u;
      EXPECT_TRUE(other) << "cell " << b.cell << ": no witness with 0 or 2 lines";
    }
    if (thom::lo(p.d4) < thom::hi(p.d3) && thom::lo(p.d3) < thom::hi(p.d4)) {
      EXPECT_TRUE(run.cells[b.cell].internal_motion.may_straddle());
      ++straddling;
      EXPECT_EQ(b.verdict, thom::BoundaryVerdict::Certified) << "cell " << b.cell << " straddles d4 = d3";
    }
    if (b.verdict != thom::BoundaryVerdict::Certified) continue;
    ++certified;
    int checked = 0;
    std::tuple<std::size_t, bool> classes[2];
    for (const thom::VerifyRecord& w : run.verified) {
      if (w.role != thom::CellRole::Witness || w.cell != b.cell || (w.sample != b.first && w.sample != b.second))
        continue;
      const thom::CellState& leaf = run.cells[b.cell];
      EXPECT_TRUE(thom::subset(w.design.d3, leaf.params.d3) && thom::subset(w.design.d4, leaf.params.d4));
      const reference::Census census = reference::take_census(design(thom::lo(w.design.d3), thom::lo(w.design.d4)),
                                                              torus_census());
      ASSERT_EQ(census.unresolved_cusp_candidates, 0);
      EXPECT_EQ(static_cast<std::int32_t>(census.cusps.size()), w.cusps) << "witness " << w.sample << " of cell " << w.cell;
      EXPECT_EQ(!census.internal_motion.empty(), w.internal_motion != 0);
      classes[checked++] = {census.cusps.size(), !census.internal_motion.empty()};
    }
    ASSERT_EQ(checked, 2);
    EXPECT_NE(classes[0], classes[1]) << "cell " << b.cell << ": the oracle finds one class at both witnesses";
  }
  EXPECT_GT(certified, 0u);
  EXPECT_GT(straddling, 0u);
  EXPECT_GT(onset, 0u);
  std::cout << leaves.size() << " boundary leaves, " << certified << " certified by witnesses, " << straddling
            << " straddling the onset, " << onset << " certified by it" << std::endl;
}

// d3 = d4 = [1.29, 1.31]: robots with d4 > d3 have the lines θ3 = ±arccos(−d3/d4), those
// with d4 < d3 none (the oracle at two corners says so). The continuation ran through
// lines only some robots have, for minutes; now the box is answered at once, as a sweep
// cell across the onset is: not searched, no count.
TEST(OnsetBox, ASingleBoxAcrossTheOnsetIsNotSearchedAndOneInsideIs) {
  const auto single = [](const std::string& d3, const std::string& d4) {
    return "[manipulator]\nd2 = 1\nr2 = 0.5\nr3 = 0\nd3 = " + d3 + "\nd4 = " + d4 +
           "\n[search]\ntheta2 = [-3.14159265358979324, 3.14159265358979324]\n"
           "theta3 = [-3.14159265358979324, 3.14159265358979324]\ncusp_precision = 5e-3\n";
  };
  ASSERT_FALSE(reference::take_census(design(1.29, 1.31), torus_census()).internal_motion.empty());
  ASSERT_TRUE(reference::take_census(design(1.31, 1.29), torus_census()).internal_motion.empty());
  const thom::RunRecord across = thom::drive::finished(thom::parse_config("onset.cfg", single("[1.29, 1.31]", "[1.29, 1.31]")));
  ASSERT_EQ(across.cells.size(), 1u);
  const thom::CaseReport& r = across.cells[0].report;
  EXPECT_TRUE(r.straddling);
  EXPECT_TRUE(across.cells[0].internal_motion.may_straddle());
  EXPECT_FALSE(r.cusps_searched || r.nodes_searched || r.cusps_proved() || r.nodes_proved());
  EXPECT_EQ(r.cusp_stats.boxes + r.node_stats.boxes, 0u);

  const thom::RunRecord inside = thom::drive::finished(thom::parse_config("inside.cfg", single("[1.0, 1.1]", "[2.0, 2.1]")));
  const thom::CellState& s = inside.cells[0];
  EXPECT_FALSE(s.report.straddling);
  ASSERT_TRUE(s.internal_motion.everywhere());
  ASSERT_TRUE(s.report.cusps_proved() && s.report.nodes_proved());
  expect_the_oracles_counts(s, "inside", 2);
}

// [sweep] cell_budget: a cell whose searches need more boxes than the budget is given up
// (not proved, no count); with a budget above what its proof takes, the cell is proved as
// without one, with the oracle's counts.
TEST(CellBudget, ACellNeedingMoreBoxesIsGivenUpAndOneWithinItIsProved) {
  const std::string text = sweep_text("[2.0, 2.1] / 1", "[1.0, 1.1] / 1", true, 0, 0);
  const thom::RunRecord free_run = thom::drive::finished(thom::parse_config("free.cfg", text));
  const thom::CellState& free = free_run.cells[0];
  ASSERT_EQ(free.status, thom::CellStatus::Proved);
  const std::uint64_t boxes = free.report.cusp_stats.boxes + free.report.node_stats.boxes;
  ASSERT_GT(boxes, 1000u);

  const thom::RunRecord over = thom::drive::finished(
      thom::parse_config("over.cfg", text + "cell_budget = " + std::to_string(boxes / 2) + "\n"));
  EXPECT_EQ(over.cells[0].status, thom::CellStatus::Boundary);
  EXPECT_TRUE(over.cells[0].report.given_up);
  EXPECT_FALSE(over.cells[0].report.cusps_proved() || over.cells[0].report.nodes_proved());

  const thom::RunRecord within = thom::drive::finished(
      thom::parse_config("within.cfg", text + "cell_budget = " + std::to_string(boxes) + "\n"));
  const thom::CellState& s = within.cells[0];
  ASSERT_EQ(s.status, thom::CellStatus::Proved);
  EXPECT_EQ(s.report.cusp_stats.boxes + s.report.node_stats.boxes, boxes);
  expect_the_oracles_counts(s, "within", 2);
}

// A leaf of the chart's last depth right of the change of cusps at d3 ≈ 1.19 (4 → 2,
// where {σ = 0} touches an internal-motion line at θ2 = π): it holds no change, but at
// the cusp precision 1e-3 its continuation gives up; [sweep] leaf_precision 2.5e-4
// proves it (src/DESIGN.md §Continuation). The oracle finds the cell's counts inside
// and the other cusp count just across the change.
TEST(LeafPrecision, ALeafNextToAClassChangeIsProvedAtTheLeafPrecision) {
  const std::string text =
      sweep_text("[1.1975, 1.22125] / 1", "[3.335, 3.35875] / 1", true, 0, 0, "1e-3");
  const thom::RunRecord coarse = thom::drive::finished(thom::parse_config("coarse.cfg", text));
  EXPECT_EQ(coarse.cells[0].status, thom::CellStatus::Boundary);
  EXPECT_TRUE(coarse.cells[0].report.given_up);

  const thom::RunRecord fine = thom::drive::finished(thom::parse_config("fine.cfg", text + "leaf_precision = 2.5e-4\n"));
  const thom::CellState& s = fine.cells[0];
  ASSERT_EQ(s.status, thom::CellStatus::Proved);
  EXPECT_TRUE(s.internal_motion.everywhere());
  expect_the_oracles_counts(s, "leaf_precision", 4);
  const reference::Census across = reference::take_census(design(1.18, 3.347), torus_census());
  ASSERT_EQ(across.unresolved_cusp_candidates, 0);
  EXPECT_NE(across.cusps.size(), s.report.cusps.size()) << "no class change next to the leaf";
}

// The same leaf with 4 witnesses: at 1e-3 it is unexplained (its witnesses agree);
// [sweep] retry_precision 2.5e-4 searches it again, proves it, and its witnesses become
// its verification designs. The oracle finds its counts at its corners and inside, and
// at each witness design.
TEST(SecondSearch, ALeafItsWitnessesLeaveUnexplainedIsProvedByItsSecondSearch) {
  const std::string text =
      sweep_text("[1.1975, 1.22125] / 1", "[3.335, 3.35875] / 1", true, 0, 4, "1e-3");
  const thom::RunRecord first = thom::drive::finished(thom::parse_config("first.cfg", text));
  const std::vector<thom::BoundaryRecord> b = thom::certify_boundaries(first);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].verdict, thom::BoundaryVerdict::SameClass);

  const thom::RunRecord again = thom::drive::finished(thom::parse_config("again.cfg", text + "retry_precision = 2.5e-4\n"));
  const thom::CellState& s = again.cells[0];
  ASSERT_EQ(s.status, thom::CellStatus::Proved);
  EXPECT_TRUE(s.retried);
  EXPECT_TRUE(thom::certify_boundaries(again).empty());
  expect_the_oracles_counts(s, "retry_precision", 2);
  ASSERT_EQ(again.verified.size(), 4u);
  for (const thom::VerifyRecord& v : again.verified) {
    EXPECT_EQ(v.role, thom::CellRole::Verification);
    EXPECT_EQ(v.verdict, thom::Verdict::Agrees);
    const reference::Census census = reference::take_census(design(thom::lo(v.design.d3), thom::lo(v.design.d4)), torus_census());
    ASSERT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0);
    EXPECT_EQ(static_cast<std::int32_t>(census.cusps.size()), v.cusps);
    EXPECT_EQ(static_cast<std::int32_t>(census.nodes.size()), v.nodes);
  }
}

// Both one-cell runs proved, with the same cusp and node boxes and counts.
void expect_proved_with_the_same_boxes(const thom::RunRecord& a, const thom::RunRecord& b) {
  ASSERT_EQ(a.cells[0].status, thom::CellStatus::Proved);
  ASSERT_EQ(b.cells[0].status, thom::CellStatus::Proved);
  EXPECT_EQ(a.cells[0].report.cusp_stats.boxes, b.cells[0].report.cusp_stats.boxes);
  EXPECT_EQ(a.cells[0].report.node_stats.boxes, b.cells[0].report.node_stats.boxes);
  EXPECT_EQ(a.cells[0].report.cusps.size(), b.cells[0].report.cusps.size());
  EXPECT_EQ(a.cells[0].report.nodes.size(), b.cells[0].report.nodes.size());
}

// A cell proved at the cusp precision takes the same boxes at a finer leaf precision: the
// precision only decides when an unsettled box is reported (the README's cost claim).
TEST(LeafPrecision, ACellProvedAtTheCuspPrecisionTakesTheSameBoxesAtAFinerOne) {
  const std::string text = sweep_text("[2.0, 2.1] / 1", "[1.0, 1.1] / 1", true, 0, 0);
  const thom::RunRecord plain = thom::drive::finished(thom::parse_config("plain.cfg", text));
  const thom::RunRecord fine = thom::drive::finished(thom::parse_config("fine.cfg", text + "leaf_precision = 1e-3\n"));
  expect_proved_with_the_same_boxes(fine, plain);
}

// The cache of sub-box systems (src/search/sub_cell.hpp) changes no result: with room
// for 4 sub-boxes (each rebuilt many times over) a cell takes the same boxes and counts.
TEST(SubCellSystems, ACellTakesTheSameBoxesWithATinyCache) {
  const std::string text = sweep_text("[2.0, 2.1] / 1", "[1.0, 1.1] / 1", true, 0, 0);
  const thom::RunRecord plain = thom::drive::finished(thom::parse_config("plain.cfg", text));
  const std::size_t kept = thom::SubCellSystems::kept_at_most, built = thom::SubCellSystems::built();
  thom::SubCellSystems::kept_at_most = 4;
  const thom::RunRecord tiny = thom::drive::finished(thom::parse_config("tiny.cfg", text));
  thom::SubCellSystems::kept_at_most = kept;
  EXPECT_GT(thom::SubCellSystems::built() - built, 100u) << "the sub-boxes were rebuilt";
  expect_proved_with_the_same_boxes(tiny, plain);
}

// The θ2 mirror (src/DESIGN.md §Continuation, "Half the domains"; on by default, so every
// chart test here runs with it): cells with 4 cusps and no node, 4 cusps and 2 nodes at
// small d4, and internal motion with 2 cusps and 2 nodes are proved with the same counts
// as with `mirror = no`, in fewer boxes, and the oracle finds the counts inside; a cell
// holding a change of cusps right on the mirror's line θ2 = π (where {σ = 0} touches an
// internal-motion line, d3 ≈ 1.19 at d4 = 3.35) is not proved, and the oracle finds
// two cusp counts at its sides.
TEST(MirrorCells, ProvedWithTheSameCountsInFewerBoxesAndAChangeOnTheMirrorLineIsNotProved) {
  const std::pair<std::string, std::string> cells[] = {
      {"[2.0, 2.1] / 1", "[1.0, 1.1] / 1"}, {"[2.5, 2.6] / 1", "[0.5, 0.6] / 1"}, {"[1.0, 1.1] / 1", "[2.0, 2.1] / 1"}};
  auto without_mirror = [](std::string text) { return text.replace(text.find("[search]\n"), 9, "[search]\nmirror = no\n"); };
  for (const auto& [d3, d4] : cells) {
    const std::string name = "mirror_" + d3 + "_" + d4, text = sweep_text(d3, d4, true, 0, 0);
    const thom::RunRecord half = thom::drive::finished(thom::parse_config("half.cfg", text));
    const thom::RunRecord whole = thom::drive::finished(thom::parse_config("whole.cfg", without_mirror(text)));
    const thom::CellState &h = half.cells.at(0), &w = whole.cells.at(0);
    ASSERT_EQ(h.status, thom::CellStatus::Proved) << name;
    ASSERT_EQ(w.status, thom::CellStatus::Proved) << name;
    EXPECT_EQ(h.report.cusps.size(), w.report.cusps.size()) << name;
    EXPECT_EQ(h.report.nodes.size(), w.report.nodes.size()) << name;
    const std::uint64_t half_boxes = h.report.cusp_stats.boxes + h.report.node_stats.boxes,
                        whole_boxes = w.report.cusp_stats.boxes + w.report.node_stats.boxes;
    EXPECT_LT(half_boxes, 0.8 * whole_boxes) << name << ": the point searches of the centre are not halved, the rest is";
    std::cout << name << ": " << half_boxes << " boxes with the mirror, " << whole_boxes << " without" << std::endl;
    expect_the_oracles_counts(h, name, 2);
  }
  const std::string across = sweep_text("[1.15, 1.25] / 1", "[3.3, 3.4] / 1", false, 0, 0, "1e-3");
  const thom::RunRecord run = thom::drive::finished(thom::parse_config("across.cfg", across));
  EXPECT_EQ(run.cells.at(0).status, thom::CellStatus::Boundary);
  const reference::Census left = reference::take_census(design(1.15, 3.35), torus_census()),
                          right = reference::take_census(design(1.25, 3.35), torus_census());
  ASSERT_EQ(left.unresolved_cusp_candidates + right.unresolved_cusp_candidates, 0);
  EXPECT_NE(left.cusps.size(), right.cusps.size()) << "no change of cusps in the cell";
}

// A cell 0.2 × 0.2 × 0.1 of the classification (4 cusps and 2 nodes for every robot of
// it): r2 was an interval coefficient of the continuation boxes, never narrowed by
// sub-box systems, and the cell gave up; with r2 a coordinate too it is proved.
TEST(ClassificationCell, CountsAreProvedOverD3D4AndR2AndTheOracleFindsThemInside) {
  const std::string text = sweep_text("[2.4, 2.6] / 1", "[0.4, 0.6] / 1", true, 0, 0) + "r2 = [0.45, 0.55] / 1\n";
  const thom::JobConfig c = thom::parse_config("classification_cell.cfg", text);
  const thom::RunRecord run = thom::drive::finished(c);
  ASSERT_EQ(run.cells.size(), 1u);
  const thom::CellState& s = run.cells[0];
  ASSERT_TRUE(thom::wide_parameter(s.params.r2));
  ASSERT_EQ(s.status, thom::CellStatus::Proved) << s.report.cusp_undecided.size() << " + "
                                                << s.report.node_undecided.size() << " + "
                                                << s.report.pair_undecided.size() << " boxes undecided";
  EXPECT_TRUE(s.report.cusps_at_centre && s.report.nodes_at_centre);
  expect_the_oracles_counts(s, "classification_cell", 4);
}

// The swept coordinates: the (at most three) widest parameters, relative, in index order.
TEST(SweptParameters, TheThreeWidestRelativeBecomeCoordinates) {
  thom::Parameters p;
  p.d2 = thom::Interval(1.0), p.d3 = thom::Interval(2.0, 2.2, true), p.d4 = thom::Interval(0.4, 0.6, true);
  p.r2 = thom::Interval(0.45, 0.55, true), p.r3 = thom::Interval(0.0, 0.01, true);
  EXPECT_EQ(thom::interval_parameters(p), (thom::Swept{1, 2, 3}));  // r3's 0.01 is the narrowest
  p.r3 = thom::Interval(0.0, 0.3, true);  // now d3's 0.2 / 2.2 is
  EXPECT_EQ(thom::interval_parameters(p), (thom::Swept{2, 3, 4}));
  p.d4 = p.r2 = p.r3 = thom::Interval(0.5);
  EXPECT_EQ(thom::interval_parameters(p), (thom::Swept{1, -1, -1}));
  p.d3 = thom::Interval(2.0, 2.0 + 1e-12, true);  // a decimal's enclosure is no coordinate
  EXPECT_FALSE(thom::interval_parameters(p).has_value());
}

}  // namespace
}  // namespace thom_test
