// Cusp counts of parameter boxes WITH internal motion (d2 = 1, r2 = 0.5, r3 = 0 and
// d4 ≥ d3 somewhere in the box: the tip reaches joint axis 2 on the lines
// θ3 = ±arccos(−d3/d4), which move with the parameters), against the oracle's census
// (tests/reference: it counts the cusps however close they come to a line).
//
// A soundness regression: thom once set aside the whole θ3 band swept by the lines over
// the box (e.g. θ3 ∈ [2.300, π]) and reported the count of the rest as proved; cusps
// inside the band were lost (the cell [0.4, 0.5] × [0.5, 0.6] was "proved" with 0 cusps
// while d3 = 0.45, d4 = 0.58 has 2). A cell may stay unproved; a proved one must have
// the oracle's count at its 4 corners, its centre and 6 random interior manipulators.
//
// Each cell is run twice through the same call (run_case on an interval-parameter box),
// built the two ways a user gets one: as a cell of the (d3, d4) chart sweep
// (jobs/cases/sweep_r2_0.5.cfg: thom::sweep_grid and thom::refine_cell, bounds computed
// in doubles) and as a single case with interval parameters (decimal hulls).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>

#include "census.hpp"
#include "search/sweep.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

reference::Design design(const std::string& d3, const std::string& d4) {
  reference::Design d;
  d.d2 = "1", d.r2 = "0.5", d.r3 = "0", d.d3 = d3, d.d4 = d4;
  return d;
}

struct Cell {
  std::string name, d3_lo, d3_hi, d4_lo, d4_hi;
};
void PrintTo(const Cell& c, std::ostream* os) { *os << c.name; }

const Cell kCells[] = {
    {"d3_0_4_0_5_d4_0_5_0_6", "0.4", "0.5", "0.5", "0.6"},
    {"d3_0_3_0_4_d4_0_3_0_4", "0.3", "0.4", "0.3", "0.4"},
    {"d3_0_3_0_4_d4_0_4_0_5", "0.3", "0.4", "0.4", "0.5"},
    {"d3_0_5_0_6_d4_0_8_0_9", "0.5", "0.6", "0.8", "0.9"},
    {"d3_0_6_0_7_d4_1_1_1_2", "0.6", "0.7", "1.1", "1.2"},
    {"d3_0_5_0_55_d4_0_75_0_8", "0.5", "0.55", "0.75", "0.8"},  // a refined cell
};

thom::Parameters base_parameters() {
  thom::Parameters p;
  p.d2 = decimal("1");
  p.r2 = decimal("0.5");
  p.r3 = decimal("0");
  return p;
}

// The cell as a user writes a single case: d3, d4 the hulls of their decimal bounds.
thom::Parameters single_case_box(const Cell& c) {
  thom::Parameters p = base_parameters();
  p.d3 = decimal_hull(c.d3_lo, c.d3_hi);
  p.d4 = decimal_hull(c.d4_lo, c.d4_hi);
  return p;
}

// The cell as the chart sweep makes it: d3 = [0.3, 3] / 27, d4 = [0.2, 2.5] / 23, each
// cell refined once into 4 children.
thom::Parameters sweep_cell_box(const Cell& c) {
  thom::SweepSpec spec;
  spec.axes = {{1, decimal_hull("0.3", "3"), 27}, {2, decimal_hull("0.2", "2.5"), 23}};
  spec.refine_depth = 1;
  const double want[4] = {std::stod(c.d3_lo), std::stod(c.d3_hi), std::stod(c.d4_lo), std::stod(c.d4_hi)};
  auto is_cell = [&](const thom::Parameters& p) {
    return std::abs(thom::lo(p.d3) - want[0]) < 1e-12 && std::abs(thom::hi(p.d3) - want[1]) < 1e-12 &&
           std::abs(thom::lo(p.d4) - want[2]) < 1e-12 && std::abs(thom::hi(p.d4) - want[3]) < 1e-12;
  };
  for (const thom::Parameters& cell : thom::sweep_grid(base_parameters(), spec)) {
    if (is_cell(cell)) return cell;
    for (const thom::Parameters& child : thom::refine_cell(cell, spec))
      if (is_cell(child)) return child;
  }
  ADD_FAILURE() << c.name << " is no cell of the chart";
  return single_case_box(c);
}

// The decimal midpoint of two decimals (on a grid of 1e-4).
std::string middle(const std::string& lo, const std::string& hi) {
  const long k = std::lround((std::stod(lo) + std::stod(hi)) * 0.5e4);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld.%04ld", k / 10000, k % 10000);
  return buf;
}

// A decimal strictly inside [lo, hi] on a grid of 1e-4 (inside the box however it was
// rounded).
std::string draw(std::mt19937_64& rng, double lo, double hi) {
  const long a = std::lround(std::ceil(lo * 1e4 + 1e-6)) + 1, b = std::lround(std::floor(hi * 1e4 - 1e-6)) - 1;
  const long k = std::uniform_int_distribution<long>(a, b)(rng);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld.%04ld", k / 10000, k % 10000);
  return buf;
}

enum class Source { SweepCell, SingleCase };

enum class Expect { AnyVerdict, Proved };

void check_cell(const Cell& c, Source source, Expect expect = Expect::AnyVerdict, double precision = 1e-2) {
  const thom::Parameters box = source == Source::SweepCell ? sweep_cell_box(c) : single_case_box(c);
  const std::string label =
      std::string(source == Source::SweepCell ? "sweep cell " : "single case ") + c.name;

  // The corners (the box's own bounds: decimals for the single case, the sweep's doubles
  // for the cell), the centre and 6 random interior manipulators.
  std::vector<std::pair<std::string, std::string>> points;
  if (source == Source::SingleCase) {
    points = {{c.d3_lo, c.d4_lo}, {c.d3_lo, c.d4_hi}, {c.d3_hi, c.d4_lo}, {c.d3_hi, c.d4_hi}};
  } else {
    const std::string a = exact(thom::lo(box.d3)), b = exact(thom::hi(box.d3));
    const std::string u = exact(thom::lo(box.d4)), v = exact(thom::hi(box.d4));
    points = {{a, u}, {a, v}, {b, u}, {b, v}};
  }
  points.push_back({middle(c.d3_lo, c.d3_hi), middle(c.d4_lo, c.d4_hi)});
  std::seed_seq seed(c.name.begin(), c.name.end());  // fixed per cell
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 6; ++i)
    points.push_back({draw(rng, thom::lo(box.d3), thom::hi(box.d3)), draw(rng, thom::lo(box.d4), thom::hi(box.d4))});
  std::vector<std::size_t> oracle;
  std::ostringstream counts;
  for (const auto& [d3, d4] : points) {
    const reference::Design d = design(d3, d4);
    const reference::Census census = reference::take_census(d, torus_census());
    EXPECT_EQ(census.unresolved_cusp_candidates, 0) << d.describe();
    oracle.push_back(census.cusps.size());
    counts << (oracle.size() == 5 || oracle.size() == 6 ? " | " : " ") << census.cusps.size();
  }

  double seconds = 0.0;
  const thom::CaseReport r = run_case(box, torus_settings(precision, false), &seconds);
  std::cout << label << ": " << (r.cusps_proved() ? "proved" : "not proved") << ", " << r.cusps.size()
            << " cusps, " << r.cusp_undecided.size() << " undecided"
            << (r.cusps_at_centre ? " (by continuation)" : "") << "; oracle (corners | centre | interior):"
            << counts.str() << "; " << seconds << " s" << std::endl;
  if (expect == Expect::Proved) {
    // A proof with internal motion must not be vacuous: the lines are in the box.
    EXPECT_TRUE(r.cusps_proved()) << label << ": " << r.cusp_undecided.size() << " boxes undecided";
    const reference::Census centre = reference::take_census(design(middle(c.d3_lo, c.d3_hi), middle(c.d4_lo, c.d4_hi)),
                                                            torus_census());
    EXPECT_EQ(centre.internal_motion.size(), 2u) << label;
  }
  if (!r.cusps_proved()) return;  // not proved: acceptable
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_EQ(oracle[i], r.cusps.size())
        << label << " proved with " << r.cusps.size() << " cusps; the oracle finds " << oracle[i]
        << " at " << design(points[i].first, points[i].second).describe();
}

class InternalMotionCell : public ::testing::TestWithParam<Cell> {};

TEST_P(InternalMotionCell, SweepCellIsNotProvedOrHasTheOraclesCountEverywhere) {
  check_cell(GetParam(), Source::SweepCell);
}

TEST_P(InternalMotionCell, SingleCaseWithIntervalParametersIsNotProvedOrHasTheOraclesCountEverywhere) {
  check_cell(GetParam(), Source::SingleCase);
}

INSTANTIATE_TEST_SUITE_P(ChartR2Half, InternalMotionCell, ::testing::ValuesIn(kCells),
                         [](const auto& info) { return info.param.name; });

// Cells where every robot has internal motion and no count changes: they must be proved
// (2 cusps, and 0 cusps), with the oracle's count everywhere.
const Cell kProvedCells[] = {
    {"d3_1_0_1_1_d4_2_0_2_1", "1.0", "1.1", "2.0", "2.1"},
    {"d3_0_3_0_4_d4_1_5_1_6", "0.3", "0.4", "1.5", "1.6"},
};

class ProvedInternalMotionCell : public ::testing::TestWithParam<Cell> {};

TEST_P(ProvedInternalMotionCell, SweepCellIsProvedWithTheOraclesCountEverywhere) {
  check_cell(GetParam(), Source::SweepCell, Expect::Proved);
}

TEST_P(ProvedInternalMotionCell, SingleCaseIsProvedWithTheOraclesCountEverywhere) {
  check_cell(GetParam(), Source::SingleCase, Expect::Proved);
}

INSTANTIATE_TEST_SUITE_P(ChartR2Half, ProvedInternalMotionCell, ::testing::ValuesIn(kProvedCells),
                         [](const auto& info) { return info.param.name; });

// A chart leaf 0.02375 wide where two of the 4 cusps come within 0.008-0.042 in θ3 of a
// line that moves 0.06 across the leaf. Along the line the cusp system has a root of its
// own (∂σ/∂θ2 = 0) next to each such cusp, and between the two every box was left
// undecided at 1e-3 (55,303 boxes); the cusps as roots of (σ, ℓ·F) have no root on the
// line, and the count is proved (src/DESIGN.md §Continuation, (c')).
TEST(CuspNearAMovingLine, LeafOfTheChartIsProvedWithTheOraclesCountEverywhere) {
  check_cell({"d3_2_74125_2_765_d4_2_88375_2_9075", "2.74125", "2.765", "2.88375", "2.9075"}, Source::SingleCase,
             Expect::Proved, 1e-3);
}

TEST(InternalMotionPoint, TwoCuspsNearALineAreProvedInBoxesHoldingTheOraclesCuspsOffTheLines) {
  // d3 = 0.45, d4 = 0.58: the oracle's 2 cusps lie 0.037 from the lines θ3 = ±2.4589.
  const reference::Design d = design("0.45", "0.58");
  const reference::Census census = reference::take_census(d, torus_census());
  ASSERT_EQ(census.cusps.size(), 2u) << d.describe();
  ASSERT_EQ(census.internal_motion.size(), 2u);

  double seconds = 0.0;
  const thom::CaseReport r = run_case(parameters_of(d), torus_settings(1e-2, false), &seconds);
  std::cout << d.describe() << ": " << (r.cusps_proved() ? "proved" : "not proved") << ", " << r.cusps.size()
            << " cusps, " << r.cusp_undecided.size() << " undecided; oracle " << census.cusps.size() << "; "
            << seconds << " s" << std::endl;
  ASSERT_TRUE(r.cusps_proved()) << r.cusp_undecided.size() << " boxes undecided";
  ASSERT_EQ(r.cusps.size(), census.cusps.size());
  for (const reference::CuspRoot& root : census.cusps) {
    int holders = 0;
    for (const thom::CuspRecord& k : r.cusps) holders += contains_angles(k.tight, root.theta) ? 1 : 0;
    EXPECT_EQ(holders, 1) << reference::to_string(root.theta[0]) << ", " << reference::to_string(root.theta[1]);
  }
  // No certified box touches a line (in any lift of θ3).
  for (const thom::CuspRecord& k : r.cusps)
    for (const reference::Real& l : census.internal_motion)
      for (int lift = -1; lift <= 1; ++lift)
        EXPECT_FALSE(contains(k.tight(1), l + lift * reference::two_pi()))
            << describe(k.tight) << " holds the line θ3 = " << reference::to_string(l);
}

}  // namespace
}  // namespace thom_test
