// Non-orthogonal manipulators (β2, β3 ≠ 0 and r3 ≠ 0): no symmetry, no factorisation of
// det Df, odd node counts. The designs were found by a search with the oracle's census
// (tests/reference/census.hpp), whose counts agreed on grids of 512 and 1024; thom must
// prove the same counts, and every certified box must hold the oracle's root.
#include <gtest/gtest.h>

#include <iostream>

#include "census.hpp"
#include "soundness_checks.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

struct Design {
  const char* name;
  reference::Design design;
  std::size_t cusps, nodes;  // the oracle's census
};
// Printed by GoogleTest (test logs, test lists): the name, not the struct's bytes.
void PrintTo(const Design& d, std::ostream* os) { *os << d.name; }

reference::Design make(const char* d2, const char* d3, const char* d4, const char* r2,
                       const char* r3, const char* beta2, const char* beta3) {
  reference::Design d;
  d.d2 = d2, d.d3 = d3, d.d4 = d4, d.r2 = r2, d.r3 = r3, d.beta2 = beta2, d.beta3 = beta3;
  return d;
}

class NonOrthogonal : public ::testing::TestWithParam<Design> {};

TEST_P(NonOrthogonal, CountsEqualTheOraclesAndEveryBoxHoldsItsRoot) {
  const Design& c = GetParam();
  const reference::Census census = reference::take_census(c.design);
  ASSERT_EQ(census.cusps.size(), c.cusps) << c.design.describe();
  ASSERT_EQ(census.nodes.size(), c.nodes) << c.design.describe();
  ASSERT_EQ(census.unresolved_cusp_candidates + census.unresolved_node_candidates, 0);

  double seconds = 0.0;
  const thom::CaseReport r = run_case(parameters_of(c.design), paper_settings(), &seconds);
  std::cout << c.name << " (" << c.design.describe() << "): thom " << r.cusps.size()
            << " cusps, " << r.nodes.size() << " nodes in " << seconds << " s (cusps "
            << r.cusp_seconds << " s, nodes " << r.node_seconds << " s)\n";
  RecordProperty("thom_seconds", std::to_string(seconds));

  EXPECT_TRUE(r.cusps_proved()) << r.cusp_undecided.size() << " cusp boxes undecided";
  EXPECT_TRUE(r.nodes_proved()) << r.node_undecided.size() << " node boxes undecided";
  EXPECT_EQ(r.cusps.size(), census.cusps.size());
  EXPECT_EQ(r.nodes.size(), census.nodes.size());
  EXPECT_EQ(r.cusps_without_ball_root, 0);
  check_cusps(r, c.design, cusp_points(census), c.name);
  check_nodes(r, c.design, node_pairs(census), c.name);
}

INSTANTIATE_TEST_SUITE_P(
    Designs, NonOrthogonal,
    ::testing::Values(
        Design{"twisted_4_2", make("1.9", "0.7", "1.1", "-0.9", "-0.8", "0.5", "0.1"), 4, 2},
        Design{"twisted_4_4", make("1.1", "0.5", "1.4", "0.7", "-0.1", "-0.3", "-0.8"), 4, 4},
        Design{"twisted_2_2", make("2.0", "1.0", "1.2", "-0.7", "-0.9", "0.6", "0.6"), 2, 2},
        Design{"twisted_4_1", make("0.6", "1.3", "1.7", "-0.3", "-0.9", "0.2", "0.4"), 4, 1},
        Design{"twist_only_4_2", make("1.3", "1.9", "0.8", "-0.8", "0", "-0.8", "0.8"), 4, 2}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace thom_test
