// The θ2 mirror (src/model/mirror.hpp; src/DESIGN.md §Model "The mirror", §Continuation
// "Half the domains"). The claim the continuation searches rest on is checked on the
// oracle's own chain (MPFR, tests/reference), not on thom's polynomials: for robots with
// r3 = β2 = β3 = 0, S(θ2, θ3) = (−θ2, θ3) gives f∘S = (ρ², −z), det Df∘S = det Df and
// F∘S = −R·F (R = diag(1, −1)) with its Jacobian mapped alike, and each of r3, β2, β3
// alone breaks it. thom's ball system maps as B∘T = diag(1, −1, 1, 1)·B with
// T(m2, m3, r, φ) = (−m2, m3, r, π − φ). CaseAnalysis halves the continuation domains
// exactly when every robot of its box has the mirror. (That cells are proved with the
// same counts with and without it: test_chart_cells, MirrorCells.)
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

#include "model/kinematic_map.hpp"
#include "model/mirror.hpp"
#include "point_reading.hpp"
#include "search/case_analysis.hpp"
#include "systems/ball_system.hpp"
#include "thom_oracle.hpp"

namespace thom_test {
namespace {

using reference::Real;

std::string decimal3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

reference::Design random_design(std::mt19937_64& rng) {
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  reference::Design d;
  d.d2 = decimal3(u(0.5, 2)), d.d3 = decimal3(u(0.2, 4)), d.d4 = decimal3(u(0.2, 4)), d.r2 = decimal3(u(0, 2));
  return d;
}

// The largest violation of the mirror identities over `points` random joint points,
// relative to the size of the values.
double mirror_defect(const reference::Design& design, std::mt19937_64& rng, int points) {
  const reference::DesignValues<Real> p = design.exact();
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  double worst = 0.0;
  auto defect = [&](const Real& mirrored, const Real& expected) {
    const Real scale = 1 + abs(expected);
    worst = std::max(worst, static_cast<double>(abs(mirrored - expected) / scale));
  };
  const int r[2] = {1, -1}, s[2] = {-1, 1};  // R = diag(1, −1) on (ρ², z), S = diag(−1, 1) on θ
  for (int k = 0; k < points; ++k) {
    const Real t2 = angle(rng), t3 = angle(rng);
    const auto at = reference::evaluate<Real>(p, t2, t3);
    const auto mirror = reference::evaluate<Real>(p, Real(-t2), t3);
    for (int i = 0; i < 2; ++i) {
      defect(mirror.f[i], r[i] * at.f[i]);                       // f∘S = R·f
      defect(mirror.cusp[i], -r[i] * at.cusp[i]);                // F∘S = −R·F
      for (int j = 0; j < 2; ++j) {
        defect(mirror.df[i][j], r[i] * at.df[i][j] * s[j]);      // Df∘S = R·Df·S
        defect(mirror.cusp_jacobian[i][j], -r[i] * at.cusp_jacobian[i][j] * s[j]);
      }
    }
    defect(mirror.det, at.det);
  }
  return worst;
}

TEST(Mirror, TheOracleFindsItForEveryRobotWithR3Beta2Beta3ZeroAndOnlyThen) {
  std::mt19937_64 rng(20261222);
  for (int n = 0; n < 12; ++n) {
    const reference::Design d = random_design(rng);
    ASSERT_TRUE(thom::has_theta2_mirror(parameters_of(d))) << d.describe();
    EXPECT_LT(mirror_defect(d, rng, 8), 1e-60) << d.describe();
    // Each of r3, β2, β3 alone breaks it, and thom does not claim it then.
    for (int broken = 0; broken < 3; ++broken) {
      reference::Design e = d;
      (broken == 0 ? e.r3 : broken == 1 ? e.beta2 : e.beta3) = "0.1";
      EXPECT_FALSE(thom::has_theta2_mirror(parameters_of(e))) << e.describe();
      EXPECT_GT(mirror_defect(e, rng, 8), 1e-6) << e.describe() << ": mirrored all the same";
    }
  }
}

TEST(Mirror, TheBallSystemMapsByT) {
  std::mt19937_64 rng(7);
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  for (int n = 0; n < 6; ++n) {
    const thom::KinematicMap map(parameters_of(random_design(rng)));
    const thom::BallSystem ball(map);
    for (int k = 0; k < 20; ++k) {
      const double m2 = u(-3, 3), m3 = u(-3, 3), r = u(0, 0.5), phi = u(0, 3.14);
      const thom::Box<4> y{thom::Interval(m2), thom::Interval(m3), thom::Interval(r), thom::Interval(phi)};
      const thom::Box<4> ty{thom::Interval(-m2), thom::Interval(m3), thom::Interval(r),
                            thom::Interval(3.14159265358979323846 - phi)};
      const thom::IVector<4> b = ball.value(y), tb = ball.value(ty);
      const double l[4] = {1, -1, 1, 1};
      for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(thom::mid(tb(i)), l[i] * thom::mid(b(i)), 1e-9 * (1 + thom::mag(b(i))))
            << "component " << i << " at (" << m2 << ", " << m3 << ", " << r << ", " << phi << ")";
    }
  }
}

// Cusp and node counts over a chart cell: mirrored exactly when r3, β2, β3 are exactly 0
// over the whole box, J is symmetric and [search] mirror is on; then every continuation
// item lies in the half (θ2 ≥ 0, m2 ≥ 0, or θ2(a) + θ2(b) ≥ 0 somewhere in it).
TEST(Mirror, CaseAnalysisHalvesTheContinuationDomainsOnlyWhenEveryRobotHasIt) {
  thom::Parameters cell;
  cell.d2 = thom::Interval(1.0);
  cell.r2 = decimal("0.5");
  cell.d3 = decimal_hull("2.0", "2.1");
  cell.d4 = decimal_hull("1.0", "1.1");
  const thom::SearchSettings s = torus_settings(5e-3, true);
  const thom::CaseAnalysis a(cell, s);
  ASSERT_TRUE(a.by_continuation());
  EXPECT_TRUE(a.mirrored());
  std::uint64_t next = 0;
  std::size_t continuation = 0;
  for (const thom::WorkItem& w : a.initial_items(0, next)) {
    const thom::FlatBox& b = w.boxes.at(0);
    if (w.kind == thom::SearchKind::CuspContinuation || w.kind == thom::SearchKind::BallContinuation) {
      EXPECT_GE(b[0], 0.0) << "a continuation item in θ2 < 0 (or m2 < 0)";
      ++continuation;
    }
    if (w.kind == thom::SearchKind::PairContinuation) {
      EXPECT_GE(b[1] + b[5], 0.0) << "a pair item with θ2(a) + θ2(b) < 0";
    }
  }
  EXPECT_GT(continuation, 0u);

  auto mirrored = [&](const thom::Parameters& p, const thom::SearchSettings& t) {
    const thom::CaseAnalysis c(p, t);
    EXPECT_TRUE(c.by_continuation());
    return c.mirrored();
  };
  thom::Parameters p = cell;
  p.r3 = decimal("0.01");
  EXPECT_FALSE(mirrored(p, s)) << "r3 = 0.01";
  p.r3 = decimal_hull("0", "0.01");
  EXPECT_FALSE(mirrored(p, s)) << "r3 wide around 0";
  p = cell;
  p.beta2 = decimal("0.01");
  EXPECT_FALSE(mirrored(p, s)) << "beta2 = 0.01";
  p = cell;
  p.beta3 = decimal_hull("-0.01", "0.01");
  EXPECT_FALSE(mirrored(p, s)) << "beta3 wide around 0";
  thom::SearchSettings off = s;
  off.mirror = false;
  EXPECT_FALSE(mirrored(cell, off)) << "[search] mirror = no";
  thom::SearchSettings shifted = s;
  shifted.theta2 = decimal_hull("-3.0", "3.3");  // the whole circle, not symmetric about 0
  EXPECT_FALSE(mirrored(cell, shifted)) << "J not symmetric";
}

}  // namespace
}  // namespace thom_test
