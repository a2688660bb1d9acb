// Tolerance boxes (issue 11, item 6): cases a, b and e with d2, d3, d4 and r2 each known
// only to ±0.005, J the whole torus. Both counts must be proved for every robot of the
// box (by continuation: four wide parameters, the three widest as coordinates, the other
// an interval coefficient; src/DESIGN.md §Continuation), and the oracle's census must find
// those counts at the 16 corners, the centre and seeded interior designs; the centre's
// certified boxes must hold the centre's roots. The same with the paper's J, which has a
// border (continuation then also proves that no root meets the border for any robot of
// the box: src/DESIGN.md §Continuation, "J with a border"), the oracle counting in that J.
// And a box across a count change must not be proved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <random>
#include <set>

#include "census.hpp"
#include "soundness_checks.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

struct ToleranceBox {
  const char* name;
  reference::Design nominal;  // d2, d3, d4, r2 widened by ±0.005
};

reference::Design paper_design(const char* d3, const char* d4, const char* r2, const char* r3) {
  reference::Design d;
  d.d2 = "1", d.d3 = d3, d.d4 = d4, d.r2 = r2, d.r3 = r3;
  return d;
}

const ToleranceBox kBoxes[] = {
    {"a", paper_design("2", "1.5", "1", "0")},
    {"b", paper_design("2", "1.5", "1", "0.5")},
    {"e", paper_design("1.5", "0.7", "0.5", "0")},
};
void PrintTo(const ToleranceBox& b, std::ostream* os) { *os << b.name; }

// The robots the oracle checks in a box: its 16 corners, its centre (designs[16], the
// manipulator the point searches of a continuation run on), 3 seeded interior points.
std::vector<reference::Design> designs_in(const ToleranceBox& t, const thom::Parameters& box) {
  std::vector<reference::Design> designs;
  for (int corner = 0; corner < 16; ++corner) {
    reference::Design d = t.nominal;
    for (int i = 0; i < 4; ++i) *tolerance_field(d, i) = shifted(*tolerance_field(d, i), (corner >> i & 1) ? +1 : -1);
    designs.push_back(d);
  }
  const thom::Interval* q[4] = {&box.d2, &box.d3, &box.d4, &box.r2};
  reference::Design centre = t.nominal;
  for (int i = 0; i < 4; ++i) *tolerance_field(centre, i) = exact(thom::mid(*q[i]));
  designs.push_back(centre);
  std::mt19937_64 rng(20261216 + t.name[0]);
  for (int k = 0; k < 3; ++k) {
    reference::Design d = t.nominal;
    for (int i = 0; i < 4; ++i)
      *tolerance_field(d, i) = exact(std::uniform_real_distribution<double>(thom::lo(*q[i]), thom::hi(*q[i]))(rng));
    designs.push_back(d);
  }
  return designs;
}

class ToleranceBoxes : public ::testing::TestWithParam<ToleranceBox> {};

// Both counts proved for every robot of the box, on J; the oracle's census over the same
// J finds them at the corners, the centre and inside, and the centre's roots in the boxes.
void expect_proved_and_the_oracles(const ToleranceBox& t, const thom::SearchSettings& s,
                                   const reference::CensusOptions& census_j, const std::string& j_name) {
  const thom::Parameters box = tolerance_box(t.nominal);
  double seconds = 0.0;
  const thom::CaseReport r = run_case(box, s, &seconds);
  std::cout << "box " << t.name << " on " << j_name << ": " << r.cusps.size() << " cusps, " << r.nodes.size()
            << " nodes, " << r.cusp_stats.boxes << " + " << r.node_stats.boxes << " boxes, " << seconds << " s"
            << std::endl;
  ASSERT_TRUE(r.cusps_proved()) << r.cusp_undecided.size() << " cusp boxes undecided";
  ASSERT_TRUE(r.nodes_proved()) << r.node_undecided.size() << " + " << r.pair_undecided.size() << " undecided";
  EXPECT_TRUE(r.cusps_at_centre && r.nodes_at_centre) << "the counts hold for the box by continuation";

  const std::vector<reference::Design> designs = designs_in(t, box);
  for (const reference::Design& d : designs) {
    const reference::Census census = reference::take_census(d, census_j);
    ASSERT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0) << d.describe();
    EXPECT_EQ(census.cusps.size(), r.cusps.size()) << d.describe();
    EXPECT_EQ(census.nodes.size(), r.nodes.size()) << d.describe();
    if (&d == &designs[16]) {  // the centre: thom's boxes are the centre's (continuation)
      check_cusps(r, d, cusp_points(census), "centre of box " + std::string(t.name) + " on " + j_name);
      check_nodes(r, d, node_pairs(census), "centre of box " + std::string(t.name) + " on " + j_name);
    }
  }
}

TEST_P(ToleranceBoxes, BothCountsProvedForEveryRobotAndTheOracleAgrees) {
  expect_proved_and_the_oracles(GetParam(), torus_settings(1e-4, true), torus_census(), "the torus");
}

// The paper's J, [−3.1415, 3.1415]²: the roots of these robots stay off its border.
TEST_P(ToleranceBoxes, OnThePapersJBothCountsAreProvedAndTheOracleAgrees) {
  expect_proved_and_the_oracles(GetParam(), paper_settings(1e-4, true), reference::CensusOptions(), "the paper's J");
}

// Four wide parameters across a change of the cusp count (the oracle's counts differ
// between corners, with internal motion moving through): never proved.
TEST(ToleranceBoxAcrossACountChange, IsNotProved) {
  reference::Design nominal = paper_design("0.45", "0.55", "0.5", "0");
  thom::Parameters box = parameters_of(nominal);
  box.d2 = decimal_hull("0.999", "1.001");
  box.d3 = decimal_hull("0.4", "0.5");
  box.d4 = decimal_hull("0.5", "0.6");
  box.r2 = decimal_hull("0.499", "0.501");
  std::set<std::size_t> counts;
  for (const char* d3 : {"0.4", "0.5"})
    for (const char* d4 : {"0.5", "0.6"}) {
      reference::Design d = nominal;
      d.d3 = d3, d.d4 = d4;
      const reference::Census census = reference::take_census(d, torus_census());
      ASSERT_EQ(census.unresolved_cusp_candidates, 0) << d.describe();
      counts.insert(census.cusps.size());
    }
  ASSERT_GT(counts.size(), 1u) << "the oracle finds one cusp count at the corners: no count change to test";
  const thom::CaseReport r = run_case(box, torus_settings(1e-2, false));
  EXPECT_FALSE(r.cusps_proved()) << r.cusps.size() << " cusps proved for a box across a count change";
}

INSTANTIATE_TEST_SUITE_P(Issue11, ToleranceBoxes, ::testing::ValuesIn(kBoxes),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace thom_test
