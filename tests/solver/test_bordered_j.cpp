// Continuation on a J with a border (src/DESIGN.md §Continuation, "J with a border"):
// the counts in J hold for every robot of a parameter box when, besides what the torus
// needs inside J, no root of any robot of the box meets the border. Against the oracle's
// census over the same J (tests/reference), which shares no code with thom.
// 1. Case e with d2, d3, d4, r2 ±0.005 on a J far from the torus and not symmetric under
//    the θ2 mirror: both counts proved, the oracle's at the 16 corners and inside; the
//    boxes hold the centre's roots.
// 2. A chart cell as a sweep runs it, on that J: proved, the oracle's counts inside.
// 3. A border between where a cusp, or a point of a node (far from the diagonal, and near
//    it), lies at the box's centre and at a corner: across the box that root crosses the
//    border, the oracle's counts in J differ between corners, and the count must not be
//    proved.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <random>
#include <set>
#include <sstream>

#include "census.hpp"
#include "drive.hpp"
#include "mpi/driver/summary.hpp"
#include "soundness_checks.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

// A joint box as decimals, for thom and for the oracle alike.
struct JointBorders {
  std::string lo2, hi2, lo3, hi3;
  thom::SearchSettings settings(double cusp_precision, bool nodes) const {
    thom::SearchSettings s = paper_settings(cusp_precision, nodes);
    s.theta2 = decimal_hull(lo2, hi2);
    s.theta3 = decimal_hull(lo3, hi3);
    return s;
  }
  reference::CensusOptions census() const {
    reference::CensusOptions o;
    o.joints.lo2 = lo2, o.joints.hi2 = hi2, o.joints.lo3 = lo3, o.joints.hi3 = hi3;
    return o;
  }
  std::string config() const {
    return "theta2 = [" + lo2 + ", " + hi2 + "]\ntheta3 = [" + lo3 + ", " + hi3 + "]\n";
  }
};

const char* const kPi = "3.14159265358979323846264338327950288";

// Case e (d2 = 1, d3 = 1.5, d4 = 0.7, r2 = 0.5, r3 = 0) with d2, d3, d4, r2 ± 0.005.
reference::Design case_e() {
  reference::Design d;
  d.d2 = "1", d.d3 = "1.5", d.d4 = "0.7", d.r2 = "0.5", d.r3 = "0";
  return d;
}
// The box's 16 corners in (d2, d3, d4, r2) (repeated where a parameter is a point), then
// its centre (designs[16], the robot the point searches run on), then `inside` seeded
// interior designs.
std::vector<reference::Design> designs_in(const reference::Design& nominal, const thom::Parameters& box, int inside) {
  const thom::Interval* q[4] = {&box.d2, &box.d3, &box.d4, &box.r2};
  std::vector<reference::Design> designs;
  for (int corner = 0; corner < 16; ++corner) {
    reference::Design d = nominal;
    for (int i = 0; i < 4; ++i) *tolerance_field(d, i) = exact((corner >> i & 1) ? thom::hi(*q[i]) : thom::lo(*q[i]));
    designs.push_back(d);
  }
  reference::Design centre = nominal;
  for (int i = 0; i < 4; ++i) *tolerance_field(centre, i) = exact(thom::mid(*q[i]));
  designs.push_back(centre);
  std::mt19937_64 rng(20261225);
  for (int k = 0; k < inside; ++k) {
    reference::Design d = nominal;
    for (int i = 0; i < 4; ++i)
      *tolerance_field(d, i) = exact(std::uniform_real_distribution<double>(thom::lo(*q[i]), thom::hi(*q[i]))(rng));
    designs.push_back(d);
  }
  return designs;
}

// θ2 ∈ [−2.5, 3], θ3 ∈ [−3.1, 2]: borders in both angles, far from ±π, and not
// symmetric under θ2 ↦ −θ2 (so the mirror is off).
const JointBorders kFarJ = {"-2.5", "3", "-3.1", "2"};

TEST(BorderedJ, AToleranceBoxIsProvedWithBothCountsInJAndTheOracleAgrees) {
  const reference::Design nominal = case_e();
  const thom::Parameters box = tolerance_box(nominal);
  double seconds = 0.0;
  const thom::CaseReport r = run_case(box, kFarJ.settings(1e-4, true), &seconds);
  std::cout << "case e +-0.005 on [-2.5, 3] x [-3.1, 2]: " << r.cusps.size() << " cusps, " << r.nodes.size()
            << " nodes, " << r.cusp_stats.boxes << " + " << r.node_stats.boxes << " boxes, " << seconds << " s"
            << std::endl;
  ASSERT_TRUE(r.cusps_proved()) << r.cusp_undecided.size() << " cusp boxes undecided";
  ASSERT_TRUE(r.nodes_proved()) << r.node_undecided.size() << " + " << r.pair_undecided.size() << " undecided";
  EXPECT_TRUE(r.cusps_at_centre && r.nodes_at_centre) << "the counts hold for the box by continuation";
  const std::vector<reference::Design> designs = designs_in(nominal, box, 4);
  std::set<std::size_t> torus_cusps;
  for (const reference::Design& d : designs) {
    const reference::Census census = reference::take_census(d, kFarJ.census());
    ASSERT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0) << d.describe();
    EXPECT_EQ(census.cusps.size(), r.cusps.size()) << d.describe();
    EXPECT_EQ(census.nodes.size(), r.nodes.size()) << d.describe();
    if (&d == &designs[16]) {
      check_cusps(r, d, cusp_points(census), "centre of the box on [-2.5, 3] x [-3.1, 2]");
      check_nodes(r, d, node_pairs(census), "centre of the box on [-2.5, 3] x [-3.1, 2]");
      torus_cusps.insert(reference::take_census(d, torus_census()).cusps.size());
    }
  }
  // The border matters here: J holds some of the robot's roots, not all of them.
  ASSERT_EQ(torus_cusps.size(), 1u);
  EXPECT_GT(r.cusps.size(), 0u);
  EXPECT_LT(r.cusps.size(), *torus_cusps.begin()) << "J holds every cusp: the test would not show the border";
}

TEST(BorderedJ, AChartCellIsProvedOnJAndTheOracleFindsItsCountsInside) {
  const std::string text = "[manipulator]\nd2 = 1\nr2 = 0.5\nr3 = 0\n[search]\n" + kFarJ.config() +
                           "cusp_precision = 5e-3\n[sweep]\nd3 = [2.0, 2.1] / 1\nd4 = [1.0, 1.1] / 1\n"
                           "refine_depth = 0\nwitnesses = 0\n";
  const thom::RunRecord run = thom::drive::finished(thom::parse_config("far_j.cfg", text));
  ASSERT_EQ(run.cells.size(), 1u);
  const thom::CellState& s = run.cells[0];
  ASSERT_EQ(s.status, thom::CellStatus::Proved) << s.report.cusp_undecided.size() << " + "
                                                << s.report.node_undecided.size() << " + "
                                                << s.report.pair_undecided.size() << " boxes undecided";
  std::mt19937_64 rng(1225);
  auto in = [&](const thom::Interval& x) { return std::uniform_real_distribution<double>(thom::lo(x), thom::hi(x))(rng); };
  std::vector<std::pair<double, double>> points;
  for (int k = 0; k < 4; ++k)
    points.push_back({k & 1 ? thom::hi(s.params.d3) : thom::lo(s.params.d3), k & 2 ? thom::hi(s.params.d4) : thom::lo(s.params.d4)});
  for (int k = 0; k < 4; ++k) points.push_back({in(s.params.d3), in(s.params.d4)});
  for (const auto& [d3, d4] : points) {
    reference::Design d;
    d.d2 = "1", d.r2 = "0.5", d.r3 = "0", d.d3 = exact(d3), d.d4 = exact(d4);
    const reference::Census census = reference::take_census(d, kFarJ.census());
    ASSERT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0) << d.describe();
    EXPECT_EQ(census.cusps.size(), s.report.cusps.size()) << d.describe();
    EXPECT_EQ(census.nodes.size(), s.report.nodes.size()) << d.describe();
  }
  std::cout << "cell [2, 2.1] x [1, 1.1] on [-2.5, 3] x [-3.1, 2]: " << s.report.cusps.size() << " cusps, "
            << s.report.nodes.size() << " nodes; the oracle agrees at " << points.size() << " designs" << std::endl;
}

// The oracle's counts in J at the box's 16 corners: more than one value when a root
// crosses the border inside the box.
std::set<std::size_t> corner_counts(const std::vector<reference::Design>& designs, const JointBorders& j, bool nodes) {
  std::set<std::size_t> counts;
  for (int corner = 0; corner < 16; ++corner) {
    const reference::Census census = reference::take_census(designs[corner], j.census());
    EXPECT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0) << designs[corner].describe();
    counts.insert(nodes ? census.nodes.size() : census.cusps.size());
  }
  return counts;
}

// The largest θ3 below 3 among the points `of` finds in a census (a cusp, or the points of
// the nodes), at every corner and at the centre of the box.
template <class Points>
std::pair<reference::Real, reference::Real> highest_at_centre_and_corners(const std::vector<reference::Design>& designs,
                                                                         Points of) {
  auto highest = [&](const reference::Design& d) {
    reference::Real top("-4");
    for (const reference::Real& t3 : of(reference::take_census(d, torus_census())))
      if (t3 < reference::Real("3") && t3 > top) top = t3;
    return top;
  };
  reference::Real corners("-4");
  for (int corner = 0; corner < 16; ++corner) corners = std::max(corners, highest(designs[corner]));
  return {highest(designs[16]), corners};
}

// θ3's upper border halfway between where the highest root is at the centre and where it
// is highest at a corner: the centre's root lies clearly inside J (its point search proves
// it there), a corner's clearly outside. A continuation that let the root cross the
// border would prove the centre's count for the whole box.
JointBorders border_between(const std::pair<reference::Real, reference::Real>& centre_and_corner) {
  const reference::Real half = (centre_and_corner.first + centre_and_corner.second) / 2;
  return {std::string("-") + kPi, kPi, "-3.1", reference::to_string(half, 20)};
}

std::pair<reference::Real, reference::Real> highest_cusp_at_centre_and_corners(
    const std::vector<reference::Design>& designs) {
  return highest_at_centre_and_corners(designs, [](const reference::Census& c) {
    std::vector<reference::Real> t3;
    for (const reference::CuspRoot& k : c.cusps) t3.push_back(k.theta[1]);
    return t3;
  });
}

TEST(BorderedJ, ABoxWhoseCuspCrossesTheBorderIsNotProved) {
  const reference::Design nominal = case_e();
  const thom::Parameters box = tolerance_box(nominal);
  const std::vector<reference::Design> designs = designs_in(nominal, box, 0);
  const auto heights = highest_cusp_at_centre_and_corners(designs);
  ASSERT_GT(heights.second - heights.first, reference::Real("1e-4")) << "the cusp does not move up";
  const JointBorders j = border_between(heights);
  ASSERT_GT(corner_counts(designs, j, false).size(), 1u) << "the cusp stays on one side of the border";
  const thom::CaseReport r = run_case(box, j.settings(1e-2, false));
  EXPECT_FALSE(r.cusps_proved()) << r.cusps.size() << " cusps proved while one crosses the border of J";
}

// A node far from the diagonal (case e: its points 3.6 apart, system (3)), and one near it
// (a swallowtail at d3 ∈ [1.38, 1.385], d4 ∈ [0.33, 0.335], r2 = 0.5: its points about
// 0.6 apart in max-norm, within the ball system's coverage; the box is proved on the
// torus): each crosses the border, not proved.
void expect_node_across_the_border_not_proved(const reference::Design& nominal, const thom::Parameters& box,
                                              double precision) {
  const std::vector<reference::Design> designs = designs_in(nominal, box, 0);
  const auto heights = highest_at_centre_and_corners(designs, [](const reference::Census& c) {
    std::vector<reference::Real> t3;
    for (const reference::NodeRoot& n : c.nodes) t3.push_back(n.first[1]), t3.push_back(n.second[1]);
    return t3;
  });
  ASSERT_GT(heights.second - heights.first, reference::Real("1e-4")) << "the node does not move up";
  const JointBorders j = border_between(heights);
  // No cusp near the border: it crosses a node only.
  for (const reference::CuspRoot& c : reference::take_census(designs[16], torus_census()).cusps)
    ASSERT_GT(abs(c.theta[1] - heights.first), reference::Real("0.05"));
  ASSERT_GT(corner_counts(designs, j, true).size(), 1u) << "the node stays on one side of the border";
  const thom::CaseReport r = run_case(box, j.settings(precision, true));
  EXPECT_FALSE(r.nodes_proved()) << r.nodes.size() << " nodes proved while one crosses the border of J";
}

TEST(BorderedJ, ABoxWhoseFarNodeCrossesTheBorderIsNotProved) {
  expect_node_across_the_border_not_proved(case_e(), tolerance_box(case_e()), 1e-2);
}

TEST(BorderedJ, ABoxWhoseNearNodeCrossesTheBorderIsNotProved) {
  reference::Design swallowtail;
  swallowtail.d2 = "1", swallowtail.d3 = "1.38", swallowtail.d4 = "0.33", swallowtail.r2 = "0.5";
  swallowtail.r3 = "0";
  thom::Parameters box = parameters_of(swallowtail);
  box.d3 = decimal_hull("1.38", "1.385");
  box.d4 = decimal_hull("0.33", "0.335");
  const reference::Census centre = reference::take_census(designs_in(swallowtail, box, 0)[16], torus_census());
  ASSERT_FALSE(centre.nodes.empty());
  for (const reference::NodeRoot& n : centre.nodes)  // near: the ball system's part
    ASSERT_LT(reference::distance(n.first, n.second), 1.0);
  expect_node_across_the_border_not_proved(swallowtail, box, 1e-3);
}

// A single box (no sweep to refine it) across which a cusp crosses the border, run as
// thom_mpi runs it: each continuation item stops at its first undecided box, and the
// report holds one undecided box of reason 3 over J in place of them all — the same
// whether the work is run in order or last first with every item split
// (SearchSettings::give_up_continuation). Listing them all at cusp precision 1e-3 took
// 11 s and 256,000 node boxes; at 1e-4, minutes.
TEST(BorderedJ, ASingleBoxAcrossTheBorderReportsOneUndecidedBoxWhateverTheCut) {
  const reference::Design nominal = case_e();
  const thom::Parameters box = tolerance_box(nominal);
  const std::vector<reference::Design> designs = designs_in(nominal, box, 0);
  const auto heights = highest_cusp_at_centre_and_corners(designs);
  const JointBorders j = border_between(heights);
  std::string text = "[manipulator]\nr3 = 0\n";
  for (int i = 0; i < 4; ++i) {
    reference::Design d = nominal;
    const char* names[4] = {"d2", "d3", "d4", "r2"};
    text += std::string(names[i]) + " = [" + shifted(*tolerance_field(d, i), -1) + ", " +
            shifted(*tolerance_field(d, i), +1) + "]\n";
  }
  text += "[search]\n" + j.config() + "cusp_precision = 1e-3\n";
  const thom::JobConfig c = thom::parse_config("across.cfg", text);
  const thom::RunRecord in_order = thom::drive::finished(c);
  thom::drive::How cut;
  cut.reverse = cut.donate = true;
  const thom::RunRecord split = thom::drive::finished(c, cut);
  ASSERT_EQ(in_order.cells.size(), 1u);
  const thom::CaseReport& r = in_order.cells[0].report;
  EXPECT_FALSE(r.cusps_proved());
  std::size_t bifurcations = 0;
  for (const auto& u : r.cusp_undecided)
    if (u.why == thom::Undecided::Bifurcation) {
      ++bifurcations;
      EXPECT_EQ(thom::lo(u.box(1)), thom::lo(c.search.theta3));
      EXPECT_EQ(thom::hi(u.box(1)), thom::hi(c.search.theta3));
    }
  EXPECT_EQ(bifurcations, 1u);
  for (const auto* boxes : {&r.node_undecided, &r.pair_undecided}) {
    std::size_t n = 0;
    for (const auto& u : *boxes) n += u.why == thom::Undecided::Bifurcation;
    EXPECT_LE(n, 1u);
  }
  EXPECT_GT(r.cusps.size(), 0u) << "the centre's cusps are still certified";
  thom::drive::expect_same_results(in_order, split);
  std::ostringstream summary;
  thom::print_summary(summary, in_order, "across.h5");
  EXPECT_NE(summary.str().find("the continuation stopped at its first such box"), std::string::npos) << summary.str();
}

}  // namespace
}  // namespace thom_test
