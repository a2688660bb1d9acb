#include "soundness_checks.hpp"

#include <gtest/gtest.h>

#include "point_reading.hpp"
#include "thom_oracle.hpp"

namespace thom_test {

using reference::JointPoint;
using reference::Real;

void check_cusps(const thom::CaseReport& r, const reference::Design& d,
                 const std::vector<JointPoint>& expected, const std::string& label) {
  const reference::DesignValues<Real> p = d.exact();
  for (const thom::CuspRecord& c : r.cusps) {
    const auto root = reference::newton_cusp(p, midpoint_of(c.tight));
    ASSERT_TRUE(root) << label << ": oracle Newton diverged from cusp box " << describe(c.tight);
    EXPECT_TRUE(contains_angles(c.tight, *root))
        << label << ": oracle cusp (" << reference::to_string((*root)[0]) << ", "
        << reference::to_string((*root)[1]) << ") outside tight box " << describe(c.tight);
    EXPECT_TRUE(contains_angles(c.unique, *root)) << label << ": outside unique box";
    const reference::PointReading<Real> at = reference::evaluate(p, (*root)[0], (*root)[1], 2);
    EXPECT_GT(std::max(abs(at.w[0]), abs(at.w[1])), Real("1e-6")) << label << ": w = 0 there";
    EXPECT_TRUE(contains(c.workspace(0), at.f[0]) && contains(c.workspace(1), at.f[1]))
        << label << ": image outside workspace box " << describe(c.workspace);
  }
  for (const JointPoint& e : expected) {
    int holders = 0;
    for (const thom::CuspRecord& c : r.cusps) holders += contains_angles(c.tight, e) ? 1 : 0;
    EXPECT_EQ(holders, 1) << label << ": expected cusp (" << reference::to_string(e[0]) << ", "
                          << reference::to_string(e[1]) << ") in " << holders << " boxes";
  }
}

void check_nodes(const thom::CaseReport& r, const reference::Design& d,
                 const std::vector<std::pair<JointPoint, JointPoint>>& expected,
                 const std::string& label) {
  const reference::DesignValues<Real> p = d.exact();
  for (const thom::NodeRecord& n : r.nodes) {
    const JointPoint a = midpoint_of(n.first), b = midpoint_of(n.second);
    const auto root = reference::newton_node(p, {a[0], a[1], b[0], b[1]});
    ASSERT_TRUE(root) << label << ": oracle Newton diverged from node " << describe(n.first)
                      << " / " << describe(n.second);
    const JointPoint x1 = {(*root)[0], (*root)[1]}, x2 = {(*root)[2], (*root)[3]};
    EXPECT_GT(reference::distance(x1, x2), 1e-6) << label << ": oracle pair collapsed";
    EXPECT_TRUE(contains_angles(n.first, x1) && contains_angles(n.second, x2))
        << label << ": oracle node outside " << describe(n.first) << " / " << describe(n.second);
    const reference::PointReading<Real> at = reference::evaluate(p, x1[0], x1[1], 1);
    EXPECT_TRUE(contains(n.workspace(0), at.f[0]) && contains(n.workspace(1), at.f[1]))
        << label << ": node image outside workspace box " << describe(n.workspace);
  }
  for (const auto& [e1, e2] : expected) {
    int holders = 0;
    for (const thom::NodeRecord& n : r.nodes)
      holders += (contains_angles(n.first, e1) && contains_angles(n.second, e2)) ||
                         (contains_angles(n.first, e2) && contains_angles(n.second, e1))
                     ? 1
                     : 0;
    EXPECT_EQ(holders, 1) << label << ": expected node at (" << reference::to_string(e1[0])
                          << ", " << reference::to_string(e1[1]) << ") in " << holders << " records";
  }
}

std::vector<JointPoint> cusp_points(const reference::Census& c) {
  std::vector<JointPoint> out;
  for (const auto& k : c.cusps) out.push_back(k.theta);
  return out;
}

std::vector<std::pair<JointPoint, JointPoint>> node_pairs(const reference::Census& c) {
  std::vector<std::pair<JointPoint, JointPoint>> out;
  for (const auto& n : c.nodes) out.push_back({n.first, n.second});
  return out;
}

}  // namespace thom_test
