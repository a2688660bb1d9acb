// ε-inflation (src/newton/interval_newton: prove_by_inflation; src/DESIGN.md
// §Interval Newton): from a point within a few ulps of a root, or from a small box around one (the
// root off centre), it proves a unique root in a small box that holds the true one; where
// there is no root — far from every root within the limit box, or for a system with
// none — it fails, whatever the operator.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "arith/rounding.hpp"
#include "newton/interval_newton.hpp"
#include "operator_names.hpp"
#include "small_systems.hpp"

namespace thom_test {
namespace {

using thom::Box;
using thom::Interval;
using thom::NewtonOperator;
using thom::NewtonVerdict;

class Inflation : public ::testing::TestWithParam<NewtonOperator> {};

Box<2> point(double x, double y) { return Box<2>(Interval(x), Interval(y)); }

TEST_P(Inflation, FromAPointNearARootProvesABoxHoldingIt) {
  thom::UpwardRounding up;
  const CircleAndDiagonal f;
  const double a = CircleAndDiagonal::root();
  const Box<2> limit(Interval(-2.0, 2.0), Interval(-2.0, 2.0));
  // The nearest double to the root and points a few ulps away (the first inflation
  // reaches about 15 ulps).
  const double below = std::nextafter(a, 0.0), above = std::nextafter(a, 1.0);
  for (const auto& [x, y] : {std::pair{a, a}, std::pair{below, above}, std::pair{above, a},
                             std::pair{std::nextafter(below, 0.0), std::nextafter(above, 1.0)}}) {
    Box<2> u;
    ASSERT_TRUE(thom::prove_by_inflation<2>(f, point(x, y), limit, GetParam(), u)) << x - a << ", " << y - a;
    EXPECT_TRUE(holds(u(0), a) && holds(u(1), a));
    EXPECT_LT(thom::max_width<2>(u), 1e-12);
    EXPECT_TRUE(thom::box_subset<2>(u, limit));
    // What inflation proved, one step proves again: U holds exactly one root.
    EXPECT_EQ(thom::newton_step<2>(f, u, f.jacobian(u), GetParam()).verdict, NewtonVerdict::Unique);
  }
  Box<2> u;
  ASSERT_TRUE(thom::prove_by_inflation<2>(f, point(-a, -a), limit, GetParam(), u));
  EXPECT_TRUE(holds(u(0), -a) && holds(u(1), -a));
}

TEST_P(Inflation, FromABoxAroundARootOffCentreProvesABoxHoldingIt) {
  thom::UpwardRounding up;
  const CircleAndDiagonal f;
  const double a = CircleAndDiagonal::root();
  const Box<2> limit(Interval(-2.0, 2.0), Interval(-2.0, 2.0));
  for (const double r : {1e-12, 1e-9, 1e-6, 1e-3}) {
    // The root at 0.6 r and 0.3 r from the centre, as near a box border as the search
    // leaves it.
    const Box<2> around(Interval(a - 0.6 * r) + thom::symmetric(r), Interval(a + 0.3 * r) + thom::symmetric(r));
    Box<2> u;
    ASSERT_TRUE(thom::prove_by_inflation<2>(f, around, limit, GetParam(), u)) << r;
    EXPECT_TRUE(holds(u(0), a) && holds(u(1), a)) << r;
    EXPECT_LT(thom::max_width<2>(u), 3 * r + 1e-12) << r;
  }
  // Clipped by a limit whose border passes next to the root: still proved, inside it.
  const Box<2> tight_limit(Interval(a - 1e-6, a + 1e-3), Interval(a - 1e-3, a + 1e-6));
  Box<2> u;
  ASSERT_TRUE(thom::prove_by_inflation<2>(f, point(a, a), tight_limit, GetParam(), u));
  EXPECT_TRUE(thom::box_subset<2>(u, tight_limit));
}

TEST_P(Inflation, FromASmallBoxAroundARootProvesIt) {
  thom::UpwardRounding up;
  const FourSquares f;
  Box<4> around, limit;
  for (int i = 0; i < 4; ++i) {
    const double r = FourSquares::root(i);
    around(i) = Interval(r - 1e-9, r + 2e-9);
    limit(i) = Interval(0.5, 3.0);
  }
  Box<4> u;
  ASSERT_TRUE(thom::prove_by_inflation<4>(f, around, limit, GetParam(), u));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(holds(u(i), FourSquares::root(i))) << i;
}

TEST_P(Inflation, FailsWhereTheLimitBoxHoldsNoRoot) {
  thom::UpwardRounding up;
  const CircleAndDiagonal f;
  // Roots ±(0.707, 0.707) lie outside these limits; starts inside and near their edges.
  const Box<2> limit(Interval(-0.5, 0.5), Interval(0.5, 3.0));
  for (const Box<2>& start : {point(0.0, 3.0), point(0.4, 0.6), point(0.49, 0.51), point(-0.3, 1.0)}) {
    Box<2> u;
    EXPECT_FALSE(thom::prove_by_inflation<2>(f, start, limit, GetParam(), u)) << thom::lo(start(0)) << ", " << thom::lo(start(1));
  }
}

TEST_P(Inflation, FailsForASystemWithoutRealRoots) {
  thom::UpwardRounding up;
  const CircleAndDiagonal none(2.0);
  const Box<2> limit(Interval(-3.0, 3.0), Interval(-3.0, 3.0));
  for (const Box<2>& start : {point(0.0, 0.0), point(0.7, 0.7), point(1e-3, -1e-3), point(2.0, -1.0)}) {
    Box<2> u;
    EXPECT_FALSE(thom::prove_by_inflation<2>(none, start, limit, GetParam(), u)) << thom::lo(start(0)) << ", " << thom::lo(start(1));
  }
}

INSTANTIATE_TEST_SUITE_P(Operators, Inflation, both_operators(), operator_name);

}  // namespace
}  // namespace thom_test
