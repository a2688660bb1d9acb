// The proofs that a certified root lies on an internal-motion line (src/search/line_roots),
// against points the oracle (tests/reference, MPFR) computes on the line: the line
// θ3 = arccos(−d3/d4), the zeros of ∂G/∂θ2 along it (roots of the cusp system H that are
// no cusps) and the zeros of G along it (pairs of one line with one image).
#include <gtest/gtest.h>

#include <vector>

#include "census.hpp"
#include "soundness_checks.hpp"
#include "point_reading.hpp"
#include "search/case_analysis.hpp"
#include "search/internal_motion.hpp"
#include "search/line_roots.hpp"
#include "systems/ball_system.hpp"
#include "systems/pair_system.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

using reference::Real;

reference::Design design() {  // d4 > d3, r3 = 0: two lines, two cusps 0.037 from them
  reference::Design d;
  d.d2 = "1", d.r2 = "0.5", d.r3 = "0", d.d3 = "0.45", d.d4 = "0.58";
  return d;
}

Real line_theta3(const reference::DesignValues<Real>& p) { return acos(-p.d3 / p.d4); }

// Zeros in θ2 of g(θ2) along the line, by sign changes on a grid and bisection in MPFR.
template <class G>
std::vector<Real> zeros_along(G g) {
  std::vector<Real> out;
  const int n = 2000;
  const double pi = 3.141592653589793;
  Real a = Real(-pi), ga = g(a);
  for (int i = 1; i <= n; ++i) {
    Real b = Real(-pi + 2 * pi * i / n), gb = g(b);
    if ((ga < 0) != (gb < 0)) {
      Real l = a, h = b, gl = ga;
      for (int k = 0; k < 200; ++k) {
        const Real m = (l + h) / 2, gm = g(m);
        if ((gm < 0) == (gl < 0)) l = m, gl = gm;
        else h = m;
      }
      out.push_back((l + h) / 2);
    }
    a = b, ga = gb;
  }
  return out;
}

thom::Box<2> around(const Real& t2, const Real& t3, double r) {
  return thom::Box<2>(thom::Interval(double(t2) - r, double(t2) + r), thom::Interval(double(t3) - r, double(t3) + r));
}

class LineRoots : public ::testing::Test {
 protected:
  reference::DesignValues<Real> p = design().exact();
  thom::KinematicMap map{parameters_of(design())};
  thom::CuspSystem sys{map};
  Real line = line_theta3(p);
};

TEST_F(LineRoots, TheLineIsEnclosedAndBoxesOffItAreSeen) {
  ASSERT_TRUE(sys.det_factors());
  thom::UpwardRounding up;
  const auto l = thom::line_in(sys, thom::Interval(double(line) - 0.01, double(line) + 0.01));
  ASSERT_TRUE(l.has_value());
  EXPECT_TRUE(contains(*l, line));
  EXPECT_LT(thom::width(*l), 1e-12);
  EXPECT_FALSE(thom::off_lines(sys, *l));
  EXPECT_TRUE(thom::off_lines(sys, thom::Interval(double(line) - 0.1, double(line) - 0.02)));
  // Two lines in the interval: not one zero.
  EXPECT_FALSE(thom::line_in(sys, thom::Interval(-2.6, 2.6)).has_value());
  EXPECT_FALSE(thom::line_in(sys, thom::Interval(double(line) + 0.01, double(line) + 0.1)).has_value());
}

TEST_F(LineRoots, RootsOfTheCuspSystemOnTheLineAreProvedOnItAndCuspsAreNot) {
  thom::UpwardRounding up;
  // On the line H = (∂f/∂θ3)·∂G/∂θ2: the zeros of ∂G/∂θ2 along it are roots of H.
  const std::vector<Real> z = zeros_along([&](const Real& t2) { return reference::evaluate_reduced(p, t2, line, 2).grad_g[0]; });
  ASSERT_GE(z.size(), 2u);
  for (const Real& t2 : z) {
    thom::Box<2> u;
    ASSERT_TRUE(thom::prove_by_inflation<2>(sys, around(t2, line, 1e-9), thom::Box<2>::Constant(thom::Interval(-4, 4)),
                                            thom::NewtonOperator::HansenSengupta, u))
        << double(t2);
    EXPECT_TRUE(thom::cusp_root_on_line(sys, u)) << double(t2);
  }
  // The oracle's cusps (off the lines) are not.
  const reference::Census census = reference::take_census(design());
  ASSERT_EQ(census.cusps.size(), 2u);
  for (const auto& c : census.cusps) {
    thom::Box<2> u;
    ASSERT_TRUE(thom::prove_by_inflation<2>(sys, around(c.theta[0], c.theta[1], 1e-9),
                                            thom::Box<2>::Constant(thom::Interval(-4, 4)),
                                            thom::NewtonOperator::HansenSengupta, u));
    EXPECT_TRUE(thom::off_lines(sys, u(1)));
    EXPECT_FALSE(thom::cusp_root_on_line(sys, u));
  }
}

TEST_F(LineRoots, TwoPointsOfOneLineWhereGVanishesAreProvedAPairOfTheLine) {
  thom::UpwardRounding up;
  const std::vector<Real> z = zeros_along([&](const Real& t2) { return reference::evaluate_reduced(p, t2, line, 1).g; });
  ASSERT_GE(z.size(), 2u);
  const Real a = z[0], b = z[1];
  // In pair coordinates (system (3)).
  const thom::MapReadings readings(map);
  const thom::PairSystem pair(readings);
  thom::Box<4> u;
  const thom::Box<4> start = thom::PairSystem::join(around(a, line, 1e-9), around(b, line, 1e-9));
  ASSERT_TRUE(thom::prove_by_inflation<4>(pair, start, thom::Box<4>::Constant(thom::Interval(-4, 4)),
                                          thom::NewtonOperator::HansenSengupta, u));
  EXPECT_TRUE(thom::pair_root_on_line(sys, u));
  const auto lp = thom::pair_on_line(sys, thom::Box<2>(u(0), u(1)), thom::Box<2>(u(2), u(3)));
  ASSERT_TRUE(lp.has_value());
  EXPECT_TRUE(contains(lp->line, line));
  EXPECT_TRUE(contains(lp->a2, a));
  EXPECT_TRUE(contains(lp->b2, b));
  // In ball coordinates, in the lift where the two points are nearest: x+ the one with
  // the larger θ2, m = midpoint, r = (half the distance)², φ = 0.
  const thom::BallSystem ball(map);
  const Real pi = acos(Real(-1));
  const Real lower = b - a > pi ? b - 2 * pi : a, upper = b - a > pi ? a : b;
  const Real half = (upper - lower) / 2, m2 = (upper + lower) / 2, r = half * half;
  ASSERT_LT(double(half), 0.6);
  const thom::Box<4> ball_start(thom::Interval(double(m2) - 1e-9, double(m2) + 1e-9),
                                thom::Interval(double(line) - 1e-9, double(line) + 1e-9),
                                thom::Interval(double(r) - 1e-9, double(r) + 1e-9), thom::Interval(-1e-9, 1e-9));
  thom::Box<4> v;
  ASSERT_TRUE(thom::prove_by_inflation<4>(ball, ball_start, thom::Box<4>::Constant(thom::Interval(-4, 4)),
                                          thom::NewtonOperator::HansenSengupta, v));
  EXPECT_TRUE(thom::ball_root_on_line(sys, v));
  // A pair whose points are not on one line: refused.
  EXPECT_FALSE(thom::pair_on_line(sys, around(a, line + 0.2, 1e-3), around(b, line, 1e-3)).has_value());
}

// At the onset d4 = d3 (r3 = 0) the two lines θ3 = ±arccos(−d3/d4) meet in one double
// line θ3 = π: p_x and ∂p_x/∂θ3 vanish there, and no root on it can be proved to lie on
// it. Searched through, the pairs of that line were cut down to the floor (minutes, no
// end in sight); the line must be set aside instead, its band reported, no count claimed,
// and what is certified outside it must still be true.
TEST(LineOnset, TheDoubleLineAtTheOnsetIsSetAsideAndTheSearchEnds) {
  reference::Design d;
  d.d2 = "1", d.r2 = "0.5", d.r3 = "0", d.d3 = "1.3", d.d4 = "1.3";
  const thom::Parameters p = parameters_of(d);
  const thom::SearchSettings s = torus_settings(1e-3, true);
  const thom::InternalMotion im = thom::find_internal_motion(thom::KinematicMap(p), s.theta3, s.band());
  ASSERT_FALSE(im.lines.empty());
  EXPECT_TRUE(im.set_aside);
  for (const std::int8_t proved : im.proved) EXPECT_EQ(proved, 0);  // p_x does not cross zero
  const Real pi = acos(Real(-1));
  bool pi_in_a_band = false;
  for (const thom::Interval& band : im.bands) pi_in_a_band = pi_in_a_band || contains(band, pi) || contains(band, -pi);
  EXPECT_TRUE(pi_in_a_band);

  const thom::CaseReport r = run_case(p, s);
  EXPECT_FALSE(r.cusps_proved());
  EXPECT_FALSE(r.nodes_proved());
  for (const auto& u : r.cusp_undecided) EXPECT_EQ(u.why, thom::Undecided::InternalMotion);
  // Before, the node search alone took millions of boxes without ending.
  EXPECT_LT(r.cusp_stats.boxes + r.node_stats.boxes, 1'000'000u);
  const reference::Census census = reference::take_census(d, torus_census());
  check_cusps(r, d, cusp_points(census), "onset d3 = d4 = 1.3");
  check_nodes(r, d, node_pairs(census), "onset d3 = d4 = 1.3");

  // A box across the onset (some robots have the two lines, some none) is not a double
  // line: the continuation runs through its lines, as for a sweep cell.
  thom::Parameters box = p;
  box.d3 = box.d4 = decimal_hull("1.29", "1.31");
  const thom::CaseAnalysis across(box, s);
  EXPECT_FALSE(across.internal_motion().set_aside);
  EXPECT_TRUE(across.internal_motion().may_straddle());
}

}  // namespace
}  // namespace thom_test
