// Cusp counts over parameter boxes by continuation (src/search/cusp_continuation.hpp),
// against the oracle's census (tests/reference: singular curves traced in MPFR, no
// interval analysis). A cell proved by continuation must have its count at every
// manipulator the test draws inside it, corners included, and its cusp boxes must hold
// the cusps of its centre; a cell across which the oracle's count changes must not be
// proved.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <random>

#include "census.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

// A cell: fixed decimals, and d3 (and d4) as decimal ranges ("" for a point).
struct Cell {
  std::string name, d2, r2, d3_lo, d3_hi, d4_lo, d4_hi;
  std::string r3 = "0";
  double precision = 1e-2;  // of the continuation search
};
// Printed by GoogleTest (test logs, test lists): the name, not the struct's bytes.
void PrintTo(const Cell& c, std::ostream* os) { *os << c.name; }

thom::Parameters parameters_of(const Cell& c) {
  thom::Parameters p;
  p.d2 = decimal(c.d2);
  p.r2 = decimal(c.r2);
  p.r3 = decimal(c.r3);
  p.d3 = decimal_hull(c.d3_lo, c.d3_hi);
  p.d4 = decimal_hull(c.d4_lo, c.d4_hi);
  return p;
}

reference::Design design(const Cell& c, const std::string& d3, const std::string& d4) {
  reference::Design d;
  d.d2 = c.d2, d.r2 = c.r2, d.r3 = c.r3, d.d3 = d3, d.d4 = d4;
  return d;
}

// A decimal in [lo, hi] (of the form x.yyy), drawn on a grid of 1e-4.
std::string draw(std::mt19937_64& rng, const std::string& lo, const std::string& hi) {
  const long a = std::lround(std::stod(lo) * 1e4), b = std::lround(std::stod(hi) * 1e4);
  const long k = std::uniform_int_distribution<long>(a, b)(rng);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld.%04ld", k / 10000, k % 10000);
  return buf;
}

class ProvedCell : public ::testing::TestWithParam<Cell> {};

TEST_P(ProvedCell, TheCountHoldsAtEveryDrawnManipulatorAndTheBoxesHoldTheCentresCusps) {
  const Cell& c = GetParam();
  const thom::Parameters box = parameters_of(c);
  double seconds = 0.0;
  const thom::CaseReport r = run_case(box, torus_settings(c.precision, false), &seconds);
  std::cout << c.name << ": " << r.cusps.size() << " cusps, " << r.cusp_undecided.size() << " undecided, "
            << seconds << " s\n";
  ASSERT_TRUE(r.cusps_at_centre);
  ASSERT_TRUE(r.cusps_proved()) << r.cusp_undecided.size() << " boxes undecided";

  // The corners and random interior manipulators: the oracle's count is thom's.
  std::vector<std::pair<std::string, std::string>> points = {
      {c.d3_lo, c.d4_lo}, {c.d3_lo, c.d4_hi}, {c.d3_hi, c.d4_lo}, {c.d3_hi, c.d4_hi}};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 4; ++i) points.push_back({draw(rng, c.d3_lo, c.d3_hi), draw(rng, c.d4_lo, c.d4_hi)});
  for (const auto& [d3, d4] : points) {
    const reference::Design d = design(c, d3, d4);
    const reference::Census census = reference::take_census(d, torus_census());
    EXPECT_EQ(census.unresolved_cusp_candidates, 0) << d.describe();
    EXPECT_EQ(census.cusps.size(), r.cusps.size()) << d.describe();
  }

  // The boxes are those of the centre manipulator (the doubles thom took as centre).
  const reference::Design centre = design(c, exact(thom::mid(box.d3)), exact(thom::mid(box.d4)));
  const reference::Census census = reference::take_census(centre, torus_census());
  ASSERT_EQ(census.cusps.size(), r.cusps.size()) << centre.describe();
  for (const reference::CuspRoot& root : census.cusps) {
    int holders = 0;
    for (const thom::CuspRecord& k : r.cusps) holders += contains_angles(k.tight, root.theta) ? 1 : 0;
    EXPECT_EQ(holders, 1) << centre.describe();
  }
}

// Cells of 0.1 × 0.1 of the (d3, d4) chart at d2 = 1, r2 = 0.5 (4 cusps around the
// paper's case e; 0 cusps at small d3, d4), a 1-parameter cell of case a's family, and
// the box 1e-2 wide in d3 and d4 around the paper's case b (r3 = 0.5: no symmetry).
INSTANTIATE_TEST_SUITE_P(
    Continuation, ProvedCell,
    ::testing::Values(Cell{"four_cusps_near_e", "1", "0.5", "1.5", "1.6", "0.7", "0.8"},
                      Cell{"no_cusps", "1", "0.5", "0.6", "0.7", "0.3", "0.4"},
                      Cell{"case_a_family", "1", "1", "2", "2", "1.3", "1.5"},
                      Cell{"around_case_b", "1", "1", "1.995", "2.005", "1.495", "1.505", "0.5", 3e-3}),
    [](const auto& info) { return info.param.name; });

TEST(Continuation, ACellAcrossACountChangeIsNotProved) {
  // d2 = 1, r2 = 0.5, d4 = 0.35: the oracle's count changes between d3 = 1.2 and 1.4.
  const Cell c{"across", "1", "0.5", "1.2", "1.4", "0.35", "0.35"};
  const reference::Census low = reference::take_census(design(c, c.d3_lo, "0.35"), torus_census());
  const reference::Census high = reference::take_census(design(c, c.d3_hi, "0.35"), torus_census());
  ASSERT_NE(low.cusps.size(), high.cusps.size()) << "the cell must hold a count change";
  const thom::CaseReport r = run_case(parameters_of(c), torus_settings(1e-2, false));
  EXPECT_TRUE(r.cusps_at_centre);
  EXPECT_FALSE(r.cusps_proved()) << "a count proved for a cell whose corners differ (" << low.cusps.size()
                                 << " vs " << high.cusps.size() << ")";
  bool bifurcation = false;
  for (const auto& u : r.cusp_undecided) bifurcation = bifurcation || u.why == thom::Undecided::Bifurcation;
  EXPECT_TRUE(bifurcation);
}

}  // namespace
}  // namespace thom_test
