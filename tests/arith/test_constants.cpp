// The constants of the angle arithmetic (src/arith/constants.hpp) against MPFR's π.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "arith/constants.hpp"
#include "mpfr_interval.hpp"

namespace {

using thom::Interval;
using thom_test::Mp;
using thom_test::MpI;

// π·2^e rounded outward at 256 bits (scaling by a power of two is exact).
MpI pi_times_pow2(long e) {
  MpI r(thom_test::kRefPrec);
  mpfr_const_pi(r.lo.get(), MPFR_RNDD);
  mpfr_const_pi(r.hi.get(), MPFR_RNDU);
  mpfr_mul_2si(r.lo.get(), r.lo.get(), e, MPFR_RNDN);
  mpfr_mul_2si(r.hi.get(), r.hi.get(), e, MPFR_RNDN);
  return r;
}

void expect_one_ulp_enclosure(const Interval& x, const MpI& exact, const char* name) {
  EXPECT_TRUE(thom_test::encloses(x, exact)) << name << " " << thom_test::str(x);
  EXPECT_LT(thom::lo(x), thom::hi(x)) << name << " (π is irrational: no point can hold it)";
  EXPECT_EQ(std::nextafter(thom::lo(x), std::numeric_limits<double>::infinity()), thom::hi(x))
      << name << " is wider than one ulp";
}

TEST(Constants, PiIntervalsHoldPiAndAreOneUlpWide) {
  expect_one_ulp_enclosure(thom::pi_interval(), pi_times_pow2(0), "pi_interval");
  expect_one_ulp_enclosure(thom::two_pi_interval(), pi_times_pow2(1), "two_pi_interval");
  expect_one_ulp_enclosure(thom::half_pi_interval(), pi_times_pow2(-1), "half_pi_interval");
}

// The doubles kPi, kPiUp, kTwoPi, kTwoPiUp are the bounds of the enclosures, and kPi and
// kTwoPi the doubles nearest π and 2π (the literals 3.141592653589793 and
// 6.283185307179586 they replace in the code).
TEST(Constants, PiDoublesAreTheEnclosuresBounds) {
  EXPECT_EQ(thom::kPi, thom::lo(thom::pi_interval()));
  EXPECT_EQ(thom::kPiUp, thom::hi(thom::pi_interval()));
  EXPECT_EQ(thom::kTwoPi, thom::lo(thom::two_pi_interval()));
  EXPECT_EQ(thom::kTwoPiUp, thom::hi(thom::two_pi_interval()));
  EXPECT_EQ(thom::kPi, 3.141592653589793);
  EXPECT_EQ(thom::kPiUp, 3.1415926535897936);
  EXPECT_EQ(thom::kTwoPi, 6.283185307179586);
  EXPECT_EQ(thom::kTwoPi, 2 * thom::kPi);
  EXPECT_EQ(thom::kPi, std::acos(-1.0));  // the nearest double
}

// k·P1 and k·P2 are exact in double for |k| < 2^27 only if P1 and P2 have ≤ 26 bits.
TEST(Constants, CodyWaiteChunksAreShort) {
  const Mp p1(thom::kHalfPiChunk1, 53), p2(thom::kHalfPiChunk2, 53);
  EXPECT_LE(mpfr_min_prec(p1.get()), 26);
  EXPECT_LE(mpfr_min_prec(p2.get()), 26);
  EXPECT_NE(thom::kHalfPiChunk2, 0.0);
}

TEST(Constants, CodyWaiteChunksSumToHalfPi) {
  const Interval p3 = thom::half_pi_chunk3();
  // P1 + P2 + P3 in MPFR: exact at 256 bits (all terms lie within 2^1 … 2^-110).
  const MpI sum = MpI::point(thom::kHalfPiChunk1) + MpI::point(thom::kHalfPiChunk2) +
                  MpI(Mp(thom::lo(p3), 256), Mp(thom::hi(p3), 256));
  const MpI half_pi = pi_times_pow2(-1);
  EXPECT_LE(mpfr_cmp(sum.lo.get(), half_pi.lo.get()), 0) << thom_test::str(sum);
  EXPECT_GE(mpfr_cmp(sum.hi.get(), half_pi.hi.get()), 0) << thom_test::str(sum);
  // Tightness: P3 is one ulp wide, so the reduction loses nothing to the constant.
  EXPECT_EQ(std::nextafter(thom::lo(p3), 1.0), thom::hi(p3));
}

}  // namespace
