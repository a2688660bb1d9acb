// One interval Newton step (src/newton/interval_newton: newton_step, newton_contract,
// tighten) on systems whose roots are known (small_systems.hpp): a box around a root is
// proved to hold exactly one, a box away from both roots is proved empty, a box holding
// both roots is left undecided and keeps them. Both operators. src/DESIGN.md §Interval Newton.
#include <gtest/gtest.h>

#include <string>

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

class NewtonStep : public ::testing::TestWithParam<NewtonOperator> {};

Box<2> square(double cx, double cy, double r) {
  return Box<2>(Interval(cx - r, cx + r), Interval(cy - r, cy + r));
}

TEST_P(NewtonStep, ABoxAroundARootHoldsExactlyOne) {
  thom::UpwardRounding up;
  const CircleAndDiagonal f;
  const double a = CircleAndDiagonal::root();
  for (const double r : {0.2, 0.05, 1e-3}) {
    const Box<2> x = square(a + 0.3 * r, a - 0.2 * r, r);  // the root off centre
    const auto res = thom::newton_step<2>(f, x, f.jacobian(x), GetParam());
    ASSERT_EQ(res.verdict, NewtonVerdict::Unique) << "radius " << r;
    EXPECT_TRUE(thom::box_subset<2>(res.box, x));
    EXPECT_TRUE(holds(res.box(0), a) && holds(res.box(1), a)) << "radius " << r;
    // The negative root −(a, a) the same way.
    const Box<2> y = square(-a, -a, r);
    EXPECT_EQ(thom::newton_step<2>(f, y, f.jacobian(y), GetParam()).verdict, NewtonVerdict::Unique);
  }
}

TEST_P(NewtonStep, TighteningAProvedBoxKeepsTheRootAndShrinksToUlps) {
  thom::UpwardRounding up;
  const CircleAndDiagonal f;
  const double a = CircleAndDiagonal::root();
  const Box<2> x = square(a, a, 0.1);
  ASSERT_EQ(thom::newton_step<2>(f, x, f.jacobian(x), GetParam()).verdict, NewtonVerdict::Unique);
  const Box<2> t = thom::tighten<2>(f, x, GetParam());
  EXPECT_TRUE(holds(t(0), a) && holds(t(1), a));
  EXPECT_LT(thom::max_width<2>(t), 1e-14);
}

TEST_P(NewtonStep, ABoxAwayFromTheRootsIsProvedEmpty) {
  thom::UpwardRounding up;
  const CircleAndDiagonal f;
  for (const Box<2>& x : {square(2.5, 2.5, 0.5), square(-2.5, -2.0, 0.4), square(0.7, 0.2, 0.1)}) {
    const auto res = thom::newton_step<2>(f, x, f.jacobian(x), GetParam());
    EXPECT_EQ(res.verdict, NewtonVerdict::Empty) << "box at " << thom::lo(x(0)) << ", " << thom::lo(x(1));
  }
  // A system without any real root: every box is empty.
  const CircleAndDiagonal none(2.0);
  const Box<2> x = square(0.7, 0.7, 0.1);
  EXPECT_EQ(thom::newton_contract<2>(none, x, GetParam()).verdict, NewtonVerdict::Empty);
}

TEST_P(NewtonStep, ABoxHoldingBothRootsIsUndecidedAndKeepsThem) {
  thom::UpwardRounding up;
  const CircleAndDiagonal f;
  const double a = CircleAndDiagonal::root();
  const Box<2> x(Interval(-0.9, 1.0), Interval(-0.8, 0.9));
  for (const auto& res : {thom::newton_step<2>(f, x, f.jacobian(x), GetParam()),
                          thom::newton_contract<2>(f, x, GetParam())}) {
    EXPECT_TRUE(res.verdict == NewtonVerdict::Contracted || res.verdict == NewtonVerdict::Stalled)
        << static_cast<int>(res.verdict);
    // Every root of X stays in X ∩ N(X).
    EXPECT_TRUE(holds(res.box(0), a) && holds(res.box(1), a));
    EXPECT_TRUE(holds(res.box(0), -a) && holds(res.box(1), -a));
  }
}

TEST_P(NewtonStep, ASingularMidpointJacobianStalls) {
  thom::UpwardRounding up;
  const CircleAndDiagonal f;
  // Midpoint (0, 0): the midpoint Jacobian [[0, 0], [1, −1]] has no inverse.
  const Box<2> x = square(0.0, 0.0, 1.0);
  const auto res = thom::newton_step<2>(f, x, f.jacobian(x), GetParam());
  EXPECT_EQ(res.verdict, NewtonVerdict::Stalled);
  EXPECT_TRUE(thom::box_subset<2>(x, res.box) && thom::box_subset<2>(res.box, x));
}

TEST_P(NewtonStep, FourDimensionalVerdicts) {
  thom::UpwardRounding up;
  const FourSquares f;
  Box<4> around, away, both;
  for (int i = 0; i < 4; ++i) {
    const double r = FourSquares::root(i);
    around(i) = Interval(r - 0.1, r + 0.05);
    away(i) = i == 2 ? Interval(r + 0.5, r + 1.0) : Interval(r - 0.1, r + 0.1);
    both(i) = i == 1 ? Interval(-r - 0.2, r + 0.3) : Interval(r - 0.1, r + 0.1);
  }
  const auto u = thom::newton_step<4>(f, around, f.jacobian(around), GetParam());
  ASSERT_EQ(u.verdict, NewtonVerdict::Unique);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(holds(u.box(i), FourSquares::root(i))) << i;
  EXPECT_EQ(thom::newton_contract<4>(f, away, GetParam()).verdict, NewtonVerdict::Empty);
  const auto b = thom::newton_contract<4>(f, both, GetParam());
  EXPECT_NE(b.verdict, NewtonVerdict::Unique);
  EXPECT_NE(b.verdict, NewtonVerdict::Empty);
  EXPECT_TRUE(holds(b.box(1), FourSquares::root(1)) && holds(b.box(1), -FourSquares::root(1)));
}

INSTANTIATE_TEST_SUITE_P(Operators, NewtonStep, both_operators(), operator_name);

}  // namespace
}  // namespace thom_test
