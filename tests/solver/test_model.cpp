// thom's model against MPFR: at β2 = β3 = 0 its f equals the paper's closed form, and for
// general parameters (β ≠ 0, r3 ≠ 0) every polynomial it derives — tip, f, Df, det, σ,
// ∇σ, the axis offset and the cusp system with its Jacobian — encloses the oracle's value
// (computed from the Denavit–Hartenberg chain with its own differentiation).
#include <gtest/gtest.h>

#include <random>

#include "model/kinematic_map.hpp"
#include "point_reading.hpp"
#include "systems/cusp_system.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

using reference::Real;

struct Random {
  std::mt19937_64 rng{8675309};
  // A decimal with four fractional digits, uniformly in [lo, hi].
  std::string decimal(double lo, double hi) {
    std::uniform_int_distribution<long> u(std::lround(lo * 1e4), std::lround(hi * 1e4));
    const long v = u(rng), a = std::labs(v);
    const std::string s = std::to_string(a / 10000) + "." + std::to_string(10000 + a % 10000).substr(1);
    return v < 0 ? "-" + s : s;
  }
  double angle() { return std::uniform_real_distribution<double>(-3.2, 3.2)(rng); }
  reference::Design design(bool twisted) {
    reference::Design d;
    d.d2 = decimal(0.1, 3), d.d3 = decimal(0.1, 3), d.d4 = decimal(0.1, 3);
    d.r2 = decimal(-2, 2), d.r3 = decimal(-2, 2);
    if (twisted) d.beta2 = decimal(-1.5, 1.5), d.beta3 = decimal(-1.5, 1.5);
    return d;
  }
};

TEST(Model, OrthogonalMapIsThePapersFormula) {
  Random gen;
  int checked = 0;
  for (int design = 0; design < 60; ++design) {
    const reference::Design d = gen.design(false);
    const reference::DesignValues<Real> p = d.exact();
    const thom::KinematicMap map(parameters_of(d));
    for (int point = 0; point < 20; ++point) {
      const double t2 = gen.angle(), t3 = gen.angle();
      thom::Interval f1, f2;
      {
        thom::UpwardRounding up;
        f1 = map.f(0).at(t2, t3);
        f2 = map.f(1).at(t2, t3);
      }
      // src/DESIGN.md §Model, in MPFR at the exact double angles.
      const Real c2 = cos(Real(t2)), s2 = sin(Real(t2)), c3 = cos(Real(t3)), s3 = sin(Real(t3));
      const Real a = c2 * (p.d4 * c3 + p.d3) + p.d2 - p.r3 * s2, b = p.d4 * s3 + p.r2;
      const Real rho2 = a * a + b * b, z = s2 * (p.d4 * c3 + p.d3) + p.r3 * c2;
      EXPECT_TRUE(contains(f1, rho2)) << d.describe() << " at " << t2 << ", " << t3;
      EXPECT_TRUE(contains(f2, z)) << d.describe() << " at " << t2 << ", " << t3;
      EXPECT_LT(thom::width(f1), 1e-12 * (1 + std::abs(double(rho2))));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1200);
}

void expect_contains(const thom::Interval& x, const Real& v, const std::string& what,
                     const reference::Design& d, double t2, double t3) {
  EXPECT_TRUE(contains(x, v)) << what << " = " << reference::to_string(v) << " not in ["
                              << thom::lo(x) << ", " << thom::hi(x) << "] for " << d.describe()
                              << " at " << t2 << ", " << t3;
  EXPECT_LT(thom::width(x), 1e-9 * (1 + std::abs(double(v)))) << what << " too wide";
}

void check_derivatives(const reference::Design& d, Random& gen, int points) {
  const reference::DesignValues<Real> p = d.exact();
  const thom::KinematicMap map(parameters_of(d));
  const thom::CuspSystem cusp(map);
  for (int k = 0; k < points; ++k) {
    const double t2 = gen.angle(), t3 = gen.angle();
    const reference::PointReading<Real> r = reference::evaluate(p, Real(t2), Real(t3), 3);
    const auto j2 = reference::joint2_tip(p, Real(t3));
    thom::UpwardRounding up;
    const Real tip[3] = {r.x, r.y, r.z};
    for (int i = 0; i < 3; ++i) expect_contains(map.tip()[i].at(t2, t3), tip[i], "tip", d, t2, t3);
    for (int i = 0; i < 2; ++i) {
      expect_contains(map.f(i).at(t2, t3), r.f[i], "f", d, t2, t3);
      for (int j = 0; j < 2; ++j)
        expect_contains(map.df(i, j).at(t2, t3), r.df[i][j], "df", d, t2, t3);
      expect_contains(map.axis2_offset(i).at(t2, t3), j2[i][0], "axis2_offset", d, t2, t3);
    }
    expect_contains(map.det().at(t2, t3), r.det, "det", d, t2, t3);
    Real sigma = r.det;
    reference::Vec2<Real> dsigma = r.grad_det;
    if (map.det_factors()) {
      const auto g = reference::reduced_determinant(p, Real(t2), Real(t3));
      sigma = g.value;
      dsigma = g.grad;
    }
    expect_contains(map.sigma().at(t2, t3), sigma, "sigma", d, t2, t3);
    for (int j = 0; j < 2; ++j) expect_contains(map.dsigma(j).at(t2, t3), dsigma[j], "dsigma", d, t2, t3);
    if (!map.det_factors()) {  // σ = det: thom's cusp system is the oracle's
      const thom::Box<2> x = thom::point_box<2>(thom::Point<2>(t2, t3));
      const thom::IVector<2> F = cusp.value(x);
      const thom::IMatrix<2> J = cusp.jacobian(x);
      for (int i = 0; i < 2; ++i) {
        expect_contains(F(i), r.cusp[i], "Df.w", d, t2, t3);
        for (int j = 0; j < 2; ++j) expect_contains(J(i, j), r.cusp_jacobian[i][j], "D(Df.w)", d, t2, t3);
      }
    }
  }
}

TEST(Model, GeneralPolynomialsEncloseTheOracle) {
  Random gen;
  for (int design = 0; design < 40; ++design) {
    const reference::Design d = gen.design(true);
    {
      const thom::KinematicMap map(parameters_of(d));
      EXPECT_FALSE(map.det_factors()) << d.describe();
    }
    check_derivatives(d, gen, 10);
  }
}

TEST(Model, FactoredDeterminantEnclosesTheOracle) {
  // r3 = β3 = 0: det = p_x·G and σ = G; β2 stays general.
  Random gen;
  for (int design = 0; design < 30; ++design) {
    reference::Design d = gen.design(true);
    d.r3 = d.beta3 = "0";
    {
      const thom::KinematicMap map(parameters_of(d));
      ASSERT_TRUE(map.det_factors()) << d.describe();
    }
    check_derivatives(d, gen, 10);
  }
}

TEST(Model, TwistOnlyOrOffsetOnly) {
  // One non-orthogonal feature at a time: β3 ≠ 0 alone, r3 ≠ 0 alone, β2 ≠ 0 alone.
  Random gen;
  for (int design = 0; design < 30; ++design) {
    reference::Design d = gen.design(false);
    const int which = design % 3;
    if (which != 1) d.r3 = "0";
    if (which == 0) d.beta3 = gen.decimal(-1.5, 1.5);
    if (which == 2) d.beta2 = gen.decimal(-1.5, 1.5);
    check_derivatives(d, gen, 8);
  }
}

}  // namespace
}  // namespace thom_test
