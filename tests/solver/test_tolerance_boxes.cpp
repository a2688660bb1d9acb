// Tolerance boxes (issue 11, item 6): cases a, b and e with d2, d3, d4 and r2 each known
// only to ±0.005, J the whole torus. Both counts must be proved for every robot of the
// box (by continuation: four wide parameters, the three widest as coordinates, the other
// an interval coefficient; src/DESIGN.md §Continuation), and the oracle's census must find
// those counts at the 16 corners, the centre and seeded interior designs; the centre's
// certified boxes must hold the centre's roots. With the paper's J (a border) the same
// boxes are searched plainly, must end, and what they certify must hold. And a box across
// a count change must not be proved.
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

std::string exact(double v) {  // every digit of a double (the oracle parses it exactly)
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.60g", v);
  return buf;
}

// v ± 0.005 as decimals (so corners are exactly the decimals thom encloses).
std::string shifted(const std::string& v, int sign) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", std::stod(v) + sign * 0.005);
  return buf;
}

std::string* field(reference::Design& d, int i) {
  std::string* f[4] = {&d.d2, &d.d3, &d.d4, &d.r2};
  return f[i];
}

thom::Parameters box_of(const reference::Design& nominal) {
  thom::Parameters p = parameters_of(nominal);
  reference::Design d = nominal;
  thom::Interval* q[4] = {&p.d2, &p.d3, &p.d4, &p.r2};
  for (int i = 0; i < 4; ++i) *q[i] = decimal_hull(shifted(*field(d, i), -1), shifted(*field(d, i), +1));
  return p;
}

// The robots the oracle checks in a box: its 16 corners, its centre (designs[16], the
// manipulator the point searches of a continuation run on), 3 seeded interior points.
std::vector<reference::Design> designs_in(const ToleranceBox& t, const thom::Parameters& box) {
  std::vector<reference::Design> designs;
  for (int corner = 0; corner < 16; ++corner) {
    reference::Design d = t.nominal;
    for (int i = 0; i < 4; ++i) *field(d, i) = shifted(*field(d, i), (corner >> i & 1) ? +1 : -1);
    designs.push_back(d);
  }
  const thom::Interval* q[4] = {&box.d2, &box.d3, &box.d4, &box.r2};
  reference::Design centre = t.nominal;
  for (int i = 0; i < 4; ++i) *field(centre, i) = exact(thom::mid(*q[i]));
  designs.push_back(centre);
  std::mt19937_64 rng(20261216 + t.name[0]);
  for (int k = 0; k < 3; ++k) {
    reference::Design d = t.nominal;
    for (int i = 0; i < 4; ++i)
      *field(d, i) = exact(std::uniform_real_distribution<double>(thom::lo(*q[i]), thom::hi(*q[i]))(rng));
    designs.push_back(d);
  }
  return designs;
}

class ToleranceBoxes : public ::testing::TestWithParam<ToleranceBox> {};

TEST_P(ToleranceBoxes, BothCountsProvedForEveryRobotAndTheOracleAgrees) {
  const ToleranceBox& t = GetParam();
  const thom::Parameters box = box_of(t.nominal);
  const thom::SearchSettings s = torus_settings(1e-4, true);
  double seconds = 0.0;
  const thom::CaseReport r = run_case(box, s, &seconds);
  std::cout << "box " << t.name << ": " << r.cusps.size() << " cusps, " << r.nodes.size() << " nodes, "
            << r.cusp_stats.boxes << " + " << r.node_stats.boxes << " boxes, " << seconds << " s" << std::endl;
  ASSERT_TRUE(r.cusps_proved()) << r.cusp_undecided.size() << " cusp boxes undecided";
  ASSERT_TRUE(r.nodes_proved()) << r.node_undecided.size() << " + " << r.pair_undecided.size() << " undecided";
  EXPECT_TRUE(r.cusps_at_centre && r.nodes_at_centre) << "the counts hold for the box by continuation";

  const std::vector<reference::Design> designs = designs_in(t, box);
  for (const reference::Design& d : designs) {
    const reference::Census census = reference::take_census(d, torus_census());
    ASSERT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0) << d.describe();
    EXPECT_EQ(census.cusps.size(), r.cusps.size()) << d.describe();
    EXPECT_EQ(census.nodes.size(), r.nodes.size()) << d.describe();
    if (&d == &designs[16]) {  // the centre: thom's boxes are the centre's (continuation)
      check_cusps(r, d, cusp_points(census), std::string("centre of box ") + t.name);
      check_nodes(r, d, node_pairs(census), std::string("centre of box ") + t.name);
    }
  }
}

// With the paper's J, which has a border, there is no continuation: a box is searched as
// such. There a box narrower than the motion of a root as the parameters vary can never
// hold that root for every robot; cut down to the node precision (2.5e-10) such boxes
// never ended (minutes, millions of boxes, for case e with d3 alone ±0.005). Left
// undecided (Undecided::RootMotion) they end the search at once. What it claims must
// hold for every robot checked: each certified box holds exactly one root of the robot,
// each of the robot's cusps lies in a certified or an undecided box, and a count claimed
// proved is the oracle's.
void check_claims_on_the_papers_j(const thom::CaseReport& r, const std::vector<reference::Design>& designs) {
  for (const reference::Design& d : designs) {
    const reference::Census census = reference::take_census(d, reference::CensusOptions());
    ASSERT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0) << d.describe();
    for (const thom::CuspRecord& c : r.cusps)
      EXPECT_EQ(std::count_if(census.cusps.begin(), census.cusps.end(),
                              [&](const reference::CuspRoot& k) { return contains_angles(c.unique, k.theta); }),
                1)
          << "cusp box " << describe(c.unique) << ", " << d.describe();
    for (const reference::CuspRoot& k : census.cusps) {
      const auto in = [&](const thom::Box<2>& b) { return contains_angles(b, k.theta); };
      const bool covered = std::any_of(r.cusps.begin(), r.cusps.end(), [&](const auto& c) { return in(c.unique); }) ||
                           std::any_of(r.cusp_undecided.begin(), r.cusp_undecided.end(),
                                       [&](const auto& u) { return in(u.box); });
      EXPECT_TRUE(covered) << "a cusp of " << d.describe() << " in no certified and no undecided box";
    }
    for (const thom::NodeRecord& n : r.nodes)
      EXPECT_EQ(std::count_if(census.nodes.begin(), census.nodes.end(),
                              [&](const reference::NodeRoot& k) {
                                return (contains_angles(n.first, k.first) && contains_angles(n.second, k.second)) ||
                                       (contains_angles(n.first, k.second) && contains_angles(n.second, k.first));
                              }),
                1)
          << "node boxes " << describe(n.first) << " & " << describe(n.second) << ", " << d.describe();
    if (r.cusps_proved()) {
      EXPECT_EQ(census.cusps.size(), r.cusps.size()) << d.describe();
    }
    if (r.nodes_proved()) {
      EXPECT_EQ(census.nodes.size(), r.nodes.size()) << d.describe();
    }
  }
}

void print_summary(const std::string& what, const thom::CaseReport& r, double seconds) {
  std::cout << what << ": " << r.cusps.size() << " cusps and " << r.nodes.size() << " nodes certified, "
            << r.cusp_undecided.size() << " + " << r.node_undecided.size() << " + " << r.pair_undecided.size()
            << " undecided (" << r.root_motion_boxes() << " for root motion), " << r.cusp_stats.boxes << " + "
            << r.node_stats.boxes << " boxes, " << seconds << " s" << std::endl;
}

TEST_P(ToleranceBoxes, WithThePapersJTheSearchEndsAndWhatItCertifiesHolds) {
  const ToleranceBox& t = GetParam();
  const thom::Parameters box = box_of(t.nominal);
  double seconds = 0.0;
  const thom::CaseReport r = run_case(box, paper_settings(1e-4, true), &seconds);
  print_summary(std::string("box ") + t.name + ", paper's J", r, seconds);
  EXPECT_LT(r.cusp_stats.boxes + r.node_stats.boxes, 200000u);
  EXPECT_GT(r.root_motion_boxes(), 0u);
  check_claims_on_the_papers_j(r, designs_in(t, box));
}

// Case e with d3 alone ±0.005 (the box that never ended): some roots move little enough
// to be certified for the whole box, and they must hold at its ends and inside.
TEST(ToleranceBoxOnThePapersJ, CaseEWithD3AloneEndsAndItsCertifiedRootsHold) {
  reference::Design nominal = paper_design("1.5", "0.7", "0.5", "0");
  thom::Parameters box = parameters_of(nominal);
  box.d3 = decimal_hull("1.495", "1.505");
  double seconds = 0.0;
  const thom::CaseReport r = run_case(box, paper_settings(1e-4, true), &seconds);
  print_summary("case e, d3 in [1.495, 1.505], paper's J", r, seconds);
  EXPECT_LT(r.cusp_stats.boxes + r.node_stats.boxes, 200000u);
  EXPECT_GT(r.root_motion_boxes(), 0u);
  EXPECT_GT(r.cusps.size() + r.nodes.size(), 0u) << "nothing certified: the checks below would be empty";
  std::vector<reference::Design> designs;
  for (const char* d3 : {"1.495", "1.4975", "1.5", "1.5031", "1.505"}) {
    reference::Design d = nominal;
    d.d3 = d3;
    designs.push_back(d);
  }
  check_claims_on_the_papers_j(r, designs);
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
