// The oracle's counting method (census.hpp) reproduces the paper's counts and finds
// exactly the reference roots of tests/data/paper_cases_reference.json, for every case
// there, including r3 ≠ 0, internal motion (f) and the 17 points of parameter box c.
#include <gtest/gtest.h>

#include <chrono>

#include "census.hpp"
#include "paper_cases.hpp"

namespace reference {
namespace {

const std::vector<PaperCase>& cases() {
  static const std::vector<PaperCase> c = load_paper_cases(THOM_TEST_DATA "/paper_cases_reference.json");
  return c;
}

void expect_matches_reference(const PaperCase& ref, const Census& got) {
  ASSERT_EQ(got.cusps.size(), ref.cusps.size()) << ref.name;
  ASSERT_EQ(got.nodes.size(), ref.nodes.size()) << ref.name;
  for (const JointPoint& r : ref.cusps) {
    double best = 1e9;
    for (const CuspRoot& c : got.cusps) best = std::min(best, distance(c.theta, r));
    EXPECT_LT(best, 1e-25) << ref.name << " cusp " << to_string(r[0]) << ", " << to_string(r[1]);
  }
  for (const ReferencePair& r : ref.nodes) {
    double best = 1e9;
    for (const NodeRoot& n : got.nodes) best = std::min(best, pair_distance(n, r.first, r.second));
    EXPECT_LT(best, 1e-25) << ref.name << " node at " << to_string(r.first[0]);
  }
  EXPECT_EQ(got.unresolved_cusp_candidates, 0) << ref.name;
  EXPECT_EQ(got.unresolved_node_candidates, 0) << ref.name;
}

class CensusOfPaperCase : public ::testing::TestWithParam<std::string> {};

TEST_P(CensusOfPaperCase, ReproducesTheReference) {
  const PaperCase& ref = find_case(cases(), GetParam());
  const auto t0 = std::chrono::steady_clock::now();
  const Census got = take_census(ref.design);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("census_seconds", std::to_string(seconds));
  expect_matches_reference(ref, got);
}

INSTANTIATE_TEST_SUITE_P(PaperCases, CensusOfPaperCase,
                         ::testing::Values("a", "b", "d", "e", "f", "e_r3=0.5"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(Census, TableOneCounts) {
  const std::pair<const char*, std::pair<std::size_t, std::size_t>> table[] = {
      {"a", {4, 0}}, {"b", {4, 0}}, {"d", {0, 0}}, {"e", {4, 2}}, {"f", {0, 2}}, {"e_r3=0.5", {4, 2}}};
  for (const auto& [name, counts] : table) {
    const Census got = take_census(find_case(cases(), name).design);
    EXPECT_EQ(got.cusps.size(), counts.first) << name;
    EXPECT_EQ(got.nodes.size(), counts.second) << name;
  }
}

TEST(Census, CaseFHasTwoInternalMotionLinesAtArccosMinusFiveThirteenths) {
  const Census got = take_census(find_case(cases(), "f").design);
  ASSERT_EQ(got.internal_motion.size(), 2u);
  const Real line = acos(Real(-5) / 13);  // d3 + d4 cos θ3 = 0.5 + 1.3 cos θ3 = 0
  EXPECT_LT(abs(got.internal_motion[0] + line), Real("1e-50"));
  EXPECT_LT(abs(got.internal_motion[1] - line), Real("1e-50"));
  for (const double t : find_case(cases(), "f").internal_motion_theta3) {
    EXPECT_TRUE(std::abs(t - double(got.internal_motion[0])) < 1e-13 ||
                std::abs(t - double(got.internal_motion[1])) < 1e-13);
  }
  // Without internal motion there is none.
  EXPECT_TRUE(take_census(find_case(cases(), "e").design).internal_motion.empty());
}

TEST(Census, CaseCCornersAndCentre) {
  int seen = 0;
  for (const PaperCase& ref : cases()) {
    if (ref.name.rfind("c_", 0) != 0) continue;
    expect_matches_reference(ref, take_census(ref.design));
    ++seen;
  }
  EXPECT_EQ(seen, 17);
}

TEST(Census, CountsDoNotDependOnTheGrid) {
  // A convergence check of the method itself: a coarser and a finer grid agree.
  for (const char* name : {"e", "f", "e_r3=0.5"}) {
    const PaperCase& ref = find_case(cases(), name);
    for (const int grid : {300, 1024}) {
      CensusOptions o;
      o.grid = grid;
      const Census got = take_census(ref.design, o);
      EXPECT_EQ(got.cusps.size(), ref.cusps.size()) << name << " grid " << grid;
      EXPECT_EQ(got.nodes.size(), ref.nodes.size()) << name << " grid " << grid;
    }
  }
}

TEST(Census, RestrictingTheJointBoxDropsTheRootsOutsideIt) {
  // Case e with θ2 ≥ 0 only: the two cusps with θ2 > 0 remain; each node has a point
  // with θ2 < 0 except one (θ2 = 1.279.., 2.734..).
  CensusOptions o;
  o.joints.lo2 = "0";
  const Census got = take_census(find_case(cases(), "e").design, o);
  EXPECT_EQ(got.cusps.size(), 2u);
  EXPECT_EQ(got.nodes.size(), 1u);
  for (const CuspRoot& c : got.cusps) EXPECT_GT(c.theta[0], 0);
}

}  // namespace
}  // namespace reference
