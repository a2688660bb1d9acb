// UpwardRounding is the only thing that makes thom's intervals enclosures: the interval
// type saves no rounding state. These tests pin down the guard's contract.
#include <gtest/gtest.h>

#include <cfenv>

#include "arith/interval.hpp"
#include "arith/rounding.hpp"
#include "mpfr_interval.hpp"

namespace {

using thom::Interval;
using thom_test::MpI;

TEST(RoundingGuard, SetsUpwardAndRestoresAnyPreviousMode) {
  for (int before : {FE_TONEAREST, FE_DOWNWARD, FE_TOWARDZERO, FE_UPWARD}) {
    ASSERT_EQ(std::fesetround(before), 0);
    {
      thom::UpwardRounding outer;
      EXPECT_TRUE(thom::rounding_is_upward());
      {
        thom::UpwardRounding inner;
        EXPECT_TRUE(thom::rounding_is_upward());
      }
      EXPECT_TRUE(thom::rounding_is_upward()) << "inner guard must restore upward";
    }
    EXPECT_EQ(std::fegetround(), before);
  }
  std::fesetround(FE_TONEAREST);
}

// The arithmetic assumes the guard rather than setting the mode itself: in the default
// mode both bounds of 1/3 are the same nearest double, which lies below 1/3. So a test
// (or a solver entry point) that forgot the guard would compute non-enclosures.
TEST(RoundingGuard, WithoutTheGuardBoundsAreNotEnclosures) {
  ASSERT_EQ(std::fegetround(), FE_TONEAREST);
  volatile double one = 1.0, three = 3.0;
  const MpI third = MpI::point(1.0) / MpI::point(3.0);

  const double a = one, b = three;
  const Interval unguarded = Interval(a) / Interval(b);
  EXPECT_FALSE(thom_test::encloses(unguarded, third)) << thom_test::str(unguarded);

  Interval guarded;
  {
    thom::UpwardRounding up;
    guarded = Interval(a) / Interval(b);
  }
  EXPECT_TRUE(thom_test::encloses(guarded, third)) << thom_test::str(guarded);
  EXPECT_LT(thom::lo(guarded), thom::hi(guarded));
}

}  // namespace
