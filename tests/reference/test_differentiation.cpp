// The oracle's own differentiation and its chain, checked against things derived by
// hand: Taylor-series derivatives of an explicit function, the paper's closed form of
// f for β2 = β3 = 0, and MPFR central differences for every derivative the oracle uses.
#include <gtest/gtest.h>

#include <random>

#include "chain.hpp"
#include "point_reading.hpp"
#include "taylor.hpp"

namespace reference {
namespace {

const Real kTight("1e-70");

Real rel_error(const Real& a, const Real& b) { return abs(a - b) / std::max(Real(1), Real(abs(b))); }

TEST(Taylor, DerivativesOfAnExplicitFunctionUpToOrderThree) {
  // g = sin θ2 · cos² θ3 + cos³ θ2, differentiated by hand.
  const Real t2("0.7311"), t3("-2.05");
  using S = Taylor<Real, 3>;
  const Real c2 = cos(t2), s2 = sin(t2), c3 = cos(t3), s3 = sin(t3);
  const S C2 = S::cos_seed(c2, s2, 0), S2 = S::sin_seed(c2, s2, 0);
  const S C3 = S::cos_seed(c3, s3, 1);
  const S g = S2 * C3 * C3 + C2 * C2 * C2;
  EXPECT_LT(rel_error(g.value(), s2 * c3 * c3 + c2 * c2 * c2), kTight);
  // ∂/∂θ2 = c2 c3² − 3 c2² s2;  ∂/∂θ3 = −2 s2 c3 s3
  EXPECT_LT(rel_error(g.coeff(1, 0), c2 * c3 * c3 - 3 * c2 * c2 * s2), kTight);
  EXPECT_LT(rel_error(g.coeff(0, 1), -2 * s2 * c3 * s3), kTight);
  // ∂²/∂θ2∂θ3 = −2 c2 c3 s3 (coefficient 1!1!);  ∂²/∂θ3² = −2 s2 (c3² − s3²) (coefficient 2!)
  EXPECT_LT(rel_error(g.coeff(1, 1), -2 * c2 * c3 * s3), kTight);
  EXPECT_LT(rel_error(2 * g.coeff(0, 2), -2 * s2 * (c3 * c3 - s3 * s3)), kTight);
  // cos³ θ2 = (3 cos θ2 + cos 3θ2)/4 has ∂³/∂θ2³ = (3 sin θ2 + 27 sin 3θ2)/4; s2 c3² has −c2 c3².
  const Real third = (3 * s2 + 27 * sin(3 * t2)) / 4 - c2 * c3 * c3;
  EXPECT_LT(rel_error(6 * g.coeff(3, 0), third), kTight);
  // ∂³/∂θ2∂θ3² of s2 c3² = c2 · (−2)(c3² − s3²)
  EXPECT_LT(rel_error(2 * g.coeff(1, 2), -2 * c2 * (c3 * c3 - s3 * s3)), kTight);
  // Differentiating the series keeps the remaining coefficients exact.
  const S d = g.derivative(1);
  EXPECT_EQ(d.order(), 2);
  EXPECT_LT(rel_error(d.coeff(1, 0), -2 * c2 * c3 * s3), kTight);
}

struct RandomDesigns {
  std::mt19937_64 rng{20240611};
  std::string decimal(double lo, double hi) {
    std::uniform_int_distribution<long> u(static_cast<long>(lo * 10000), static_cast<long>(hi * 10000));
    const long v = u(rng);
    std::string s = std::to_string(std::labs(v) / 10000) + "." + std::to_string(10000 + std::labs(v) % 10000).substr(1);
    return v < 0 ? "-" + s : s;
  }
  Design general() {
    Design d;
    d.d2 = decimal(0.2, 3), d.d3 = decimal(0.2, 3), d.d4 = decimal(0.2, 3), d.r2 = decimal(-1.5, 1.5);
    d.r3 = decimal(-1.5, 1.5), d.beta2 = decimal(-1.2, 1.2), d.beta3 = decimal(-1.2, 1.2);
    return d;
  }
  Real angle() { return Real(std::uniform_real_distribution<double>(-3.14159, 3.14159)(rng)); }
};

TEST(Chain, OrthogonalFamilyGivesThePapersMap) {
  RandomDesigns gen;
  for (int trial = 0; trial < 200; ++trial) {
    Design d = gen.general();
    d.beta2 = d.beta3 = "0";
    const DesignValues<Real> p = d.exact();
    const Real t2 = gen.angle(), t3 = gen.angle();
    const PointReading<Real> r = evaluate(p, t2, t3, 1);
    const Real c2 = cos(t2), s2 = sin(t2), c3 = cos(t3), s3 = sin(t3);
    const Real a = c2 * (p.d4 * c3 + p.d3) + p.d2 - p.r3 * s2, b = p.d4 * s3 + p.r2;
    EXPECT_LT(rel_error(r.f[0], a * a + b * b), kTight) << d.describe();
    EXPECT_LT(rel_error(r.f[1], s2 * (p.d4 * c3 + p.d3) + p.r3 * c2), kTight) << d.describe();
  }
}

TEST(Chain, RotationsPreserveDistances) {
  // |P − (joint-2 origin)| does not depend on θ2 or on the twists in front of it.
  RandomDesigns gen;
  for (int trial = 0; trial < 50; ++trial) {
    const DesignValues<Real> p = gen.general().exact();
    const Real t3 = gen.angle();
    const auto q = joint2_tip(p, t3);
    const Real inner = q[0][0] * q[0][0] + q[1][0] * q[1][0] + q[2][0] * q[2][0];
    for (int k = 0; k < 3; ++k) {
      const PointReading<Real> r = evaluate(p, gen.angle(), t3, 1);
      // joint-2 origin: RotX(α2) TransX(d2) applied to 0 = (d2, 0, 0)
      const Real dx = r.x - p.d2;
      EXPECT_LT(rel_error(dx * dx + r.y * r.y + r.z * r.z, inner), kTight);
    }
  }
}

// Central differences with step 1e-25 in MPFR: error ~1e-50 times the third derivative.
TEST(PointReading, DerivativesAgreeWithCentralDifferences) {
  RandomDesigns gen;
  const Real eps("1e-25"), tol("1e-40");
  for (int trial = 0; trial < 40; ++trial) {
    const Design d = gen.general();
    const DesignValues<Real> p = d.exact();
    const Real t2 = gen.angle(), t3 = gen.angle();
    const PointReading<Real> r = evaluate(p, t2, t3, 3);
    for (int j = 0; j < 2; ++j) {
      const Real a2 = j == 0 ? t2 + eps : t2, a3 = j == 1 ? t3 + eps : t3;
      const Real b2 = j == 0 ? t2 - eps : t2, b3 = j == 1 ? t3 - eps : t3;
      const PointReading<Real> plus = evaluate(p, a2, a3, 3), minus = evaluate(p, b2, b3, 3);
      auto diff = [&](const Real& u, const Real& v) { return (u - v) / (2 * eps); };
      for (int i = 0; i < 2; ++i) {
        EXPECT_LT(rel_error(r.df[i][j], diff(plus.f[i], minus.f[i])), tol) << d.describe();
        EXPECT_LT(rel_error(r.cusp_jacobian[i][j], diff(plus.cusp[i], minus.cusp[i])), tol)
            << d.describe();
      }
      EXPECT_LT(rel_error(r.grad_det[j], diff(plus.det, minus.det)), tol) << d.describe();
    }
    // And the definitions: det, w, F from Df and ∇det.
    EXPECT_LT(rel_error(r.det, r.df[0][0] * r.df[1][1] - r.df[0][1] * r.df[1][0]), kTight);
    EXPECT_EQ(r.w[0], -r.grad_det[1]);
    EXPECT_EQ(r.w[1], r.grad_det[0]);
    for (int i = 0; i < 2; ++i)
      EXPECT_LT(rel_error(r.cusp[i], r.df[i][0] * r.w[0] + r.df[i][1] * r.w[1]), kTight);
    EXPECT_LT(rel_error(r.f[0], r.x * r.x + r.y * r.y), kTight);
    EXPECT_EQ(r.f[1], r.z);
  }
}

TEST(PointReading, ReducedDeterminantTimesAxisOffsetIsTheDeterminant) {
  RandomDesigns gen;
  const Real eps("1e-25"), tol("1e-40");
  for (int trial = 0; trial < 40; ++trial) {
    Design d = gen.general();
    d.r3 = d.beta3 = "0";
    const DesignValues<Real> p = d.exact();
    const Real t2 = gen.angle(), t3 = gen.angle();
    const ReducedDeterminant<Real> g = reduced_determinant(p, t2, t3);
    const Real px = joint2_tip(p, t3)[0][0];
    EXPECT_LT(rel_error(g.value * px, evaluate(p, t2, t3, 1).det), kTight);
    const Real d2 = (reduced_determinant(p, Real(t2 + eps), t3).value -
                     reduced_determinant(p, Real(t2 - eps), t3).value) / (2 * eps);
    const Real d3 = (reduced_determinant(p, t2, Real(t3 + eps)).value -
                     reduced_determinant(p, t2, Real(t3 - eps)).value) / (2 * eps);
    EXPECT_LT(rel_error(g.grad[0], d2), tol);
    EXPECT_LT(rel_error(g.grad[1], d3), tol);
    // p_y ≡ 0 for r3 = β3 = 0: the factorisation's premise.
    EXPECT_LT(abs(joint2_tip(p, t3)[1][0]), kTight);
  }
}

TEST(PointReading, ReducedReadingIsTheDeterminantOverTheAxisOffset) {
  // evaluate_reduced forms G without dividing by p_x; it must agree with det/p_x and
  // with the quotient rule, its derivatives with central differences, and on an
  // internal-motion line (where det ≡ 0) G = (∂det/∂θ3)/p_x′ (det = p_x·G).
  RandomDesigns gen;
  const Real eps("1e-25"), tol("1e-40");
  for (int trial = 0; trial < 40; ++trial) {
    Design d = gen.general();
    d.r3 = d.beta3 = "0";
    const DesignValues<Real> p = d.exact();
    ASSERT_TRUE(has_factored_determinant(p));
    const Real t2 = gen.angle(), t3 = gen.angle();
    const PointReading<Real> r = evaluate_reduced(p, t2, t3, 3);
    const PointReading<Real> plain = evaluate(p, t2, t3, 3);
    const ReducedDeterminant<Real> q = reduced_determinant(p, t2, t3);
    EXPECT_EQ(r.det, plain.det);  // the reduced reading keeps the plain one
    EXPECT_EQ(r.px, joint2_tip(p, t3)[0][0]);
    EXPECT_LT(rel_error(r.g * r.px, plain.det), kTight) << d.describe();
    EXPECT_LT(rel_error(r.g, q.value), tol) << d.describe();
    for (int j = 0; j < 2; ++j) {
      EXPECT_LT(rel_error(r.grad_g[j], q.grad[j]), tol) << d.describe();
      const Real a2 = j == 0 ? t2 + eps : t2, a3 = j == 1 ? t3 + eps : t3;
      const Real b2 = j == 0 ? t2 - eps : t2, b3 = j == 1 ? t3 - eps : t3;
      const PointReading<Real> plus = evaluate_reduced(p, a2, a3, 3), minus = evaluate_reduced(p, b2, b3, 3);
      auto diff = [&](const Real& u, const Real& v) { return (u - v) / (2 * eps); };
      EXPECT_LT(rel_error(r.grad_g[j], diff(plus.g, minus.g)), tol) << d.describe();
      for (int i = 0; i < 2; ++i)
        EXPECT_LT(rel_error(r.reduced_cusp_jacobian[i][j], diff(plus.reduced_cusp[i], minus.reduced_cusp[i])),
                  tol)
            << d.describe();
    }
    EXPECT_EQ(r.w_g[0], -r.grad_g[1]);
    EXPECT_EQ(r.w_g[1], r.grad_g[0]);
    for (int i = 0; i < 2; ++i)
      EXPECT_LT(rel_error(r.reduced_cusp[i], r.df[i][0] * r.w_g[0] + r.df[i][1] * r.w_g[1]), kTight);

    // On a line p_x = 0 (if the design has one): G is finite and det's θ3-slope over p_x′.
    if (abs(p.d3) < abs(p.d4)) {
      const Real line = acos(-p.d3 / p.d4);  // d3 + d4 cos θ3 = 0 (β3 = 0)
      const auto tip = joint2_tip(p, line);
      ASSERT_LT(abs(tip[0][0]), kTight);
      const PointReading<Real> on = evaluate_reduced(p, t2, line, 2);
      const PointReading<Real> on_plain = evaluate(p, t2, line, 2);
      EXPECT_LT(abs(on_plain.det), kTight);
      EXPECT_LT(rel_error(on.g, on_plain.grad_det[1] / tip[0][1]), Real("1e-60")) << d.describe();
    }
  }
}

}  // namespace
}  // namespace reference
