// The oracle's Newton reproduces every root of tests/data/paper_cases_reference.json
// (computed there by resultant elimination and by curve tracing) to at least 25 digits,
// and the roots are what they claim to be: cusps have w ≠ 0 and Df ≠ 0, node points are
// distinct with one common image.
#include <gtest/gtest.h>

#include "newton.hpp"
#include "paper_cases.hpp"

namespace reference {
namespace {

const std::vector<PaperCase>& cases() {
  static const std::vector<PaperCase> c = load_paper_cases(THOM_TEST_DATA "/paper_cases_reference.json");
  return c;
}

// 25 significant digits.
bool agrees(const Real& a, const Real& b) {
  return abs(a - b) <= Real("1e-25") * std::max(Real(1), Real(abs(b)));
}

TEST(ReferenceRoots, FileHoldsTheExpectedCases) {
  for (const char* name : {"a", "b", "d", "e", "f", "e_r3=0.5", "c_centre", "c_corner_0000", "c_corner_1111"})
    EXPECT_NO_THROW(find_case(cases(), name)) << name;
  EXPECT_EQ(cases().size(), 23u);
}

TEST(ReferenceRoots, CuspsAgreeTo25Digits) {
  int checked = 0;
  for (const PaperCase& c : cases()) {
    const DesignValues<Real> p = c.design.exact();
    for (const JointPoint& ref : c.cusps) {
      const auto root = newton_cusp(p, ref);
      ASSERT_TRUE(root) << c.name << " " << to_string(ref[0]);
      EXPECT_TRUE(agrees((*root)[0], ref[0]) && agrees((*root)[1], ref[1]))
          << c.name << ": oracle " << to_string((*root)[0]) << ", " << to_string((*root)[1])
          << " vs file " << to_string(ref[0]) << ", " << to_string(ref[1]);
      const PointReading<Real> r = evaluate(p, (*root)[0], (*root)[1], 2);
      EXPECT_LT(abs(r.det), Real("1e-50")) << c.name;
      EXPECT_GT(std::max(abs(r.w[0]), abs(r.w[1])), Real("1e-3")) << c.name;
      EXPECT_GT(std::max(abs(r.df[0][0]), abs(r.df[1][1])), Real("1e-3")) << c.name;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4 * 4 + 17 * 4);  // a, b, e, e_r3=0.5 and the 17 case-c points
}

TEST(ReferenceRoots, NodesAgreeTo25Digits) {
  int checked = 0;
  for (const PaperCase& c : cases()) {
    const DesignValues<Real> p = c.design.exact();
    for (const ReferencePair& ref : c.nodes) {
      const JointPair start = {ref.first[0], ref.first[1], ref.second[0], ref.second[1]};
      const auto root = newton_node(p, start);
      ASSERT_TRUE(root) << c.name;
      for (int i = 0; i < 4; ++i)
        EXPECT_TRUE(agrees((*root)[i], start[i]))
            << c.name << " coordinate " << i << ": " << to_string((*root)[i]) << " vs "
            << to_string(start[i]);
      for (const Real& v : node_system(p, *root)) EXPECT_LT(abs(v), Real("1e-50"));
      EXPECT_GT(abs((*root)[0] - (*root)[2]) + abs((*root)[1] - (*root)[3]), Real("0.1"));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);  // e, f, e_r3=0.5
}

TEST(ReferenceRoots, NewtonRefusesToReportWhatDidNotConverge) {
  // Far from any root Newton must not return a point: the travel limit and the
  // residual check stop it (case a's cusps are all more than 0.9 away from (0, 0)).
  const DesignValues<Real> p = find_case(cases(), "a").design.exact();
  NewtonOptions o;
  o.max_travel = 0.1;
  EXPECT_FALSE(newton_cusp(p, {Real(0), Real(0)}, o));
  o.max_iterations = 2;  // too few to reach 1e-50 from a start 1e-3 away
  const JointPoint ref = find_case(cases(), "a").cusps[0];
  EXPECT_FALSE(newton_cusp(p, {Real(ref[0] + Real("1e-3")), ref[1]}, o));
}

}  // namespace
}  // namespace reference
