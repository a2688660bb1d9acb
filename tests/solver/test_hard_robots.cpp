// Hard robots (issue 11, item 3), with the default precisions (J the whole torus, cusp
// precision 1e-4, node precision 1e-10) and checked against the oracle's census: both
// counts proved and equal to the oracle's, every oracle root in exactly one certified
// box, every certified box holding MPFR Newton's root. Before the attack below the
// precision and the mean-value exclusions (deep_attack.hpp, mean_value.hpp) none of them
// was proved: the first left all its cusps undecided (tens of thousands of boxes), the
// others half their cusps.
#include <gtest/gtest.h>

#include <cctype>
#include <iostream>

#include "census.hpp"
#include "soundness_checks.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

struct HardRobot {
  const char* name;
  const char* why;
  reference::Design design;
  std::size_t cusps, nodes;  // the oracle's counts (asserted against the census too)
};

reference::Design orthogonal(const char* d3, const char* d4, const char* r2, const char* r3) {
  reference::Design d;
  d.d2 = "1", d.d3 = d3, d.d4 = d4, d.r2 = r2, d.r3 = r3;
  return d;
}

const HardRobot kRobots[] = {
    {"tiny_singular_value",
     "r3 ~ -0.6, d3 < 1: a cusp whose Jacobian's smallest singular value is 4.5e-5, a critical point of "
     "sigma with sigma = 4.9e-5 beside it; 1e-4 from r2 = 0, where the singular set holds whole lines",
     orthogonal("0.5755", "0.7599", "0.0001", "-0.5518"), 2, 4},
    {"near_degenerate_0.5%",
     "d3, d4 within 0.5%, r3 = 0.6: 8 cusps, two pairs 0.04 rad apart (smallest singular value 3.6e-4)",
     orthogonal("1", "1.005", "0.11", "0.6"), 8, 4},
    {"near_degenerate_0.01%", "d3, d4 within 0.01%, r3 = 0.6", orthogonal("1", "1.0001", "0.11", "0.6"), 8, 4},
};

// thom's defaults (cusp precision 1e-4, node precision 1e-10), J the torus.
thom::SearchSettings default_settings() {
  thom::SearchSettings s = torus_settings(1e-4, true);
  s.node_precision = 1e-10;
  return s;
}

class HardRobots : public ::testing::TestWithParam<HardRobot> {};

TEST_P(HardRobots, ProvedWithTheDefaultPrecisionsAndAgreeWithTheOracle) {
  const HardRobot& h = GetParam();
  const std::string label = std::string(h.name) + " (" + h.design.describe() + ")";
  SCOPED_TRACE(label);
  const reference::Census census = reference::take_census(h.design, torus_census());
  ASSERT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0) << "census inconclusive";
  ASSERT_EQ(census.cusps.size(), h.cusps);
  ASSERT_EQ(census.nodes.size(), h.nodes);
  double seconds = 0.0;
  const thom::CaseReport r = run_case(parameters_of(h.design), default_settings(), &seconds);
  std::cout << label << ": " << r.cusps.size() << " cusps, " << r.nodes.size() << " nodes, undecided "
            << r.cusp_undecided.size() << "/" << r.node_undecided.size() << "/" << r.pair_undecided.size() << "; "
            << r.cusp_stats.boxes << " + " << r.node_stats.boxes << " boxes\n";
  EXPECT_TRUE(r.cusps_proved()) << r.cusp_undecided.size() << " cusp boxes undecided";
  EXPECT_TRUE(r.nodes_proved()) << r.node_undecided.size() << " + " << r.pair_undecided.size()
                                << " node boxes undecided";
  EXPECT_EQ(r.cusps.size(), h.cusps);
  EXPECT_EQ(r.nodes.size(), h.nodes);
  EXPECT_EQ(r.cusps_without_ball_root, 0);
  check_cusps(r, h.design, cusp_points(census), label);
  check_nodes(r, h.design, node_pairs(census), label);
}

INSTANTIATE_TEST_SUITE_P(Issue11, HardRobots, ::testing::ValuesIn(kRobots),
                         [](const ::testing::TestParamInfo<HardRobot>& i) {
                           std::string n = i.param.name;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace thom_test
