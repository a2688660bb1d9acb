// The /singular_set covering (src/search/singular_cover: singular_set_boxes) against the
// oracle: every point of the singular set {det Df = 0} — the singular curves traced by
// the oracle (tests/reference, marching squares in double precision, each point then
// polished onto det = 0 in MPFR along θ3) and, with internal motion, the lines
// θ3 = ±arccos(−d3/d4) — lies in some box of the covering.
#include <gtest/gtest.h>

#include "census.hpp"
#include "point_reading.hpp"
#include "search/singular_cover.hpp"
#include "singular_curves.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

using reference::Real;

bool covered(const std::vector<thom::Box<2>>& boxes, const Real& t2, const Real& t3) {
  const reference::JointPoint t = {t2, t3};
  for (const thom::Box<2>& b : boxes)
    if (contains_angles(b, t)) return true;
  return false;
}

// A point of S near (t2, t3): det polished to 0 along θ3 by the secant method in MPFR.
Real polish_theta3(const reference::DesignValues<Real>& p, const Real& t2, Real t3) {
  Real a = t3 - Real("1e-6"), b = t3 + Real("1e-6");
  Real fa = reference::evaluate(p, t2, a, 1).det, fb = reference::evaluate(p, t2, b, 1).det;
  for (int i = 0; i < 80 && fb != fa; ++i) {
    const Real c = b - fb * (b - a) / (fb - fa);
    a = b, fa = fb, b = c, fb = reference::evaluate(p, t2, b, 1).det;
    if (abs(fb) < Real("1e-60")) break;
  }
  return b;
}

void check(const reference::Design& d, std::size_t lines) {
  const thom::KinematicMap map(parameters_of(d));
  const thom::MapReadings readings(map);
  const std::vector<thom::Box<2>> boxes = thom::singular_set_boxes(readings, 0.05);
  ASSERT_FALSE(boxes.empty());
  const reference::DesignValues<Real> p = d.exact();
  const reference::SingularCurves s = reference::trace_singular_curves(d.approximate(), 128);
  ASSERT_GT(s.points.size(), 100u);
  int missed = 0;
  for (const auto& x : s.points) {
    const Real t2(x[0]), t3 = polish_theta3(p, Real(x[0]), Real(x[1]));
    if (abs(reference::evaluate(p, t2, t3, 1).det) > Real("1e-40")) continue;  // did not polish
    if (!covered(boxes, t2, t3)) ++missed;
  }
  EXPECT_EQ(missed, 0) << d.describe();
  const std::vector<Real> im = reference::internal_motion_lines(p);
  ASSERT_EQ(im.size(), lines) << d.describe();
  for (const Real& l : im)
    for (int k = 0; k < 64; ++k) {
      const Real t2 = Real(-3.14159265) + Real(6.2831853) * k / 64;
      EXPECT_TRUE(covered(boxes, t2, l)) << d.describe() << " line " << double(l) << " at " << double(t2);
    }
}

TEST(SingularSet, CoversTheSingularCurvesOfCaseE) {
  reference::Design d;
  d.d3 = "1.5", d.d4 = "0.7", d.r2 = "0.5";
  check(d, 0);
}

TEST(SingularSet, CoversTheCurvesAndTheInternalMotionLinesOfCaseF) {
  reference::Design d;
  d.d3 = "0.5", d.d4 = "1.3", d.r2 = "0.2";
  check(d, 2);
}

}  // namespace
}  // namespace thom_test
