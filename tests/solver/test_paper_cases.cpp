// Solver soundness on the paper's cases a, b, d, e, f (Table 1) with the paper's
// settings: thom's counts, nothing undecided, and every certified box holding the
// oracle's root and the 30-digit reference root of tests/data.
#include <gtest/gtest.h>

#include <iostream>

#include "census.hpp"
#include "paper_cases.hpp"
#include "search/case_analysis.hpp"
#include "soundness_checks.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

const std::vector<reference::PaperCase>& cases() {
  static const auto c = reference::load_paper_cases(THOM_TEST_DATA "/paper_cases_reference.json");
  return c;
}

struct TableRow {
  const char* name;
  std::size_t cusps, nodes;
  double cusp_precision;
};
// Printed by GoogleTest (test logs, test lists): the case, not the struct's bytes.
void PrintTo(const TableRow& r, std::ostream* os) { *os << r.name; }

class PaperCase : public ::testing::TestWithParam<TableRow> {};

TEST_P(PaperCase, CountsProvedAndEveryBoxHoldsTheTrueRoot) {
  const TableRow row = GetParam();
  const reference::PaperCase& ref = reference::find_case(cases(), row.name);
  double seconds = 0.0;
  const thom::CaseReport r =
      run_case(parameters_of(ref.design), paper_settings(row.cusp_precision), &seconds);
  std::cout << "case " << row.name << ": thom " << r.cusps.size() << " cusps, " << r.nodes.size()
            << " nodes in " << seconds << " s (cusps " << r.cusp_seconds << " s, nodes "
            << r.node_seconds << " s)\n";
  RecordProperty("thom_seconds", std::to_string(seconds));

  EXPECT_TRUE(r.cusps_proved()) << r.cusp_undecided.size() << " cusp boxes undecided";
  EXPECT_TRUE(r.nodes_proved()) << r.node_undecided.size() << " node boxes undecided";
  EXPECT_EQ(r.cusps.size(), row.cusps);
  EXPECT_EQ(r.nodes.size(), row.nodes);
  EXPECT_EQ(r.cusps_without_ball_root, 0);

  // The 30-digit reference roots, and the oracle's own census, each in exactly one box.
  check_cusps(r, ref.design, ref.cusps, row.name);
  std::vector<std::pair<reference::JointPoint, reference::JointPoint>> ref_nodes;
  for (const auto& n : ref.nodes) ref_nodes.push_back({n.first, n.second});
  check_nodes(r, ref.design, ref_nodes, row.name);
  const reference::Census census = reference::take_census(ref.design);
  check_cusps(r, ref.design, cusp_points(census), std::string(row.name) + " (census)");
  check_nodes(r, ref.design, node_pairs(census), std::string(row.name) + " (census)");
}

INSTANTIATE_TEST_SUITE_P(TableOne, PaperCase,
                         ::testing::Values(TableRow{"a", 4, 0, 1e-4}, TableRow{"b", 4, 0, 1e-4},
                                           TableRow{"d", 0, 0, 1e-4}, TableRow{"e", 4, 2, 1e-4},
                                           TableRow{"f", 0, 2, 1e-3}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(PaperCaseF, TwoInternalMotionLinesEnclosingTheOraclesLines) {
  const reference::PaperCase& ref = reference::find_case(cases(), "f");
  const thom::CaseAnalysis an(parameters_of(ref.design), paper_settings(1e-3));
  const std::vector<reference::Real> lines = reference::internal_motion_lines(ref.design.exact());
  ASSERT_EQ(lines.size(), 2u);
  const auto& found = an.internal_motion().lines;
  ASSERT_EQ(found.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(contains(found[i], lines[i])) << reference::to_string(lines[i]);
    EXPECT_LT(thom::width(found[i]), 1e-6);
    EXPECT_TRUE(thom::subset(found[i], an.internal_motion().bands[i]));
  }
}

}  // namespace
}  // namespace thom_test
