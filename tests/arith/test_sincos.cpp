// thom's guaranteed sin/cos (src/arith/sincos.hpp) against the exact ranges computed in
// MPFR at 256 bits (mpfr_interval.hpp: end-point values rounded outward, plus ±1 or 0 at
// every multiple of π/2 inside, placed against a bracket of π). Over 100,000 intervals:
// points, tiny, moderate and wide widths, negative arguments, magnitudes up to 1e8,
// end points a few ulps either side of multiples of π/2, and signed zeros.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "arith/sincos.hpp"
#include "mpfr_interval.hpp"
#include "random_doubles.hpp"
#include "test_support.hpp"

namespace {

using thom::Interval;
using thom_test::CaseLog;
using thom_test::Mp;
using thom_test::MpI;
using thom_test::RandomDoubles;
using thom_test::str;
using thom_test::upward;

constexpr double kMaxAngle = 1e8;

// A double nearest to k·π/2, moved j ulps.
double near_quarter_turn(long long k, int j) {
  Mp x(thom_test::kRefPrec);
  mpfr_const_pi(x.get(), MPFR_RNDN);
  mpfr_mul_si(x.get(), x.get(), static_cast<long>(k), MPFR_RNDN);
  mpfr_div_2ui(x.get(), x.get(), 1, MPFR_RNDN);
  return RandomDoubles::ulps(thom_test::to_double(x, MPFR_RNDN), j);
}

double random_angle(RandomDoubles& r) {
  switch (r.integer(0, 9)) {
    case 0: case 1: case 2: return r.sign() * r.log_uniform(-300, 8);
    case 3: case 4: return r.sign() * r.uniform(0, kMaxAngle);
    default: return r.uniform(-100, 100);
  }
}

// k with |k·π/2| ≤ 1e8, mostly small.
long long random_quarter(RandomDoubles& r) {
  return r.coin() ? r.integer(-64, 64) : r.integer(-63000000, 63000000);
}

double random_width(RandomDoubles& r, int kind) {
  switch (kind) {
    case 0: return r.log_uniform(-16, -8);  // tiny
    case 1: return r.log_uniform(-8, 0.5);  // moderate
    default: return r.uniform(1, 12);       // wide: crosses 2π
  }
}

// [a, a + w], with at least one ulp of width.
Interval from(double a, double w) {
  double b = a + w;
  if (!(b > a)) b = std::nextafter(a, 1e300);
  return Interval(a, b, true);
}

struct Sample {
  Interval x;
  const char* kind;
};

Sample random_interval(RandomDoubles& r) {
  switch (r.integer(0, 9)) {
    case 0: case 1: return {from(random_angle(r), random_width(r, 0)), "tiny"};
    case 2: case 3: return {from(random_angle(r), random_width(r, 1)), "moderate"};
    case 4: return {from(random_angle(r), random_width(r, 2)), "wide"};
    case 5: case 6: case 7: {  // an end point at a multiple of π/2, give or take a few ulps
      const long long k = random_quarter(r);
      const double e = near_quarter_turn(k, static_cast<int>(r.integer(-4, 4)));
      double other;
      switch (r.integer(0, 2)) {
        case 0: other = near_quarter_turn(k + r.integer(1, 4), static_cast<int>(r.integer(-4, 4))); break;
        case 1: other = e + random_width(r, 0); break;
        default: other = e + random_width(r, 1); break;
      }
      if (!(other > e)) other = std::nextafter(e, 1e300);
      // e is the lower end or, mirrored, the upper one.
      return r.coin() ? Sample{Interval(e, other, true), "near k*pi/2"}
                      : Sample{Interval(-other, -e, true), "near k*pi/2"};
    }
    default: {  // signed zeros as end points
      const double z = r.coin() ? 0.0 : -0.0;
      const double w = r.coin() ? random_width(r, static_cast<int>(r.integer(0, 2))) : 0.0;
      return r.coin() ? Sample{Interval(z, w, true), "zero end"} : Sample{Interval(-w, z, true), "zero end"};
    }
  }
}

double random_point(RandomDoubles& r) {
  switch (r.integer(0, 9)) {
    case 0: case 1: return near_quarter_turn(random_quarter(r), static_cast<int>(r.integer(-4, 4)));
    case 2: return static_cast<double>(r.integer(-1000, 1000)) * 0.5;
    default: return random_angle(r);
  }
}

// Loose tightness checks only: plain double subtraction is good enough.
double width_of(const Interval& x) { return thom::hi(x) - thom::lo(x); }

double exact_width(const MpI& r) {
  Mp w(thom_test::kRefPrec);
  mpfr_sub(w.get(), r.hi.get(), r.lo.get(), MPFR_RNDU);
  return thom_test::to_double(w, MPFR_RNDU);
}

std::string describe(const Interval& x, const MpI& s, const MpI& c, const thom::SinCos& got) {
  return "x = " + str(x) + "\n  sin " + str(got.sin) + " exact " + thom_test::str(s) +
         "\n  cos " + str(got.cos) + " exact " + thom_test::str(c);
}

TEST(Trig, PointsEncloseSinAndCos) {
  RandomDoubles rnd(1618033);
  CaseLog log("sincos_point / sincos on points"), tight("point width <= 4e-15 (|x| <= 1e8)");
  double widest = 0.0;
  std::vector<double> points = {0.0, -0.0, 1e8, -1e8, 1e-300, 5e-324, 1e15, -1e300};
  for (int i = 0; i < 40000; ++i) points.push_back(random_point(rnd));
  for (double a : points) {
    const MpI s = thom_test::sin(MpI::point(a)), c = thom_test::cos(MpI::point(a));
    const thom::SinCos p = upward([&] { return thom::sincos_point(a); });
    const thom::SinCos q = upward([&] { return thom::sincos(Interval(a)); });
    const Interval si = upward([&] { return thom::sin(Interval(a)); });
    const Interval co = upward([&] { return thom::cos(Interval(a)); });
    const bool ok = thom_test::encloses(p.sin, s) && thom_test::encloses(p.cos, c) &&
                    thom_test::encloses(q.sin, s) && thom_test::encloses(q.cos, c) &&
                    thom_test::encloses(si, s) && thom_test::encloses(co, c);
    log.check(ok, [&] { return describe(Interval(a), s, c, p); });
    if (std::abs(a) > kMaxAngle) continue;  // beyond the reduction's tight range
    const double w = std::max(width_of(p.sin), width_of(p.cos));
    widest = std::max(widest, w);
    tight.check(w <= 4e-15, [&] { return describe(Interval(a), s, c, p); });
  }
  std::printf("[arith] widest point enclosure for |x| <= 1e8: %.3g\n", widest);
}

TEST(Trig, IntervalsEncloseTheExactRange) {
  RandomDoubles rnd(2718281);
  CaseLog log("sincos / sin / cos on intervals"),
      tight("interval excess width <= 1e-14 (width < 6, |x| <= 1e8)");
  const long long undecided_before = thom_test::undecided_extrema();
  double worst_excess = 0.0;
  for (int i = 0; i < 80000; ++i) {
    const Sample smp = random_interval(rnd);
    const Interval x = smp.x;
    const MpI X(Mp(thom::lo(x), thom_test::kRefPrec), Mp(thom::hi(x), thom_test::kRefPrec));
    const MpI s = thom_test::sin(X), c = thom_test::cos(X);
    const thom::SinCos got = upward([&] { return thom::sincos(x); });
    const Interval si = upward([&] { return thom::sin(x); });
    const Interval co = upward([&] { return thom::cos(x); });
    const bool ok = thom_test::encloses(got.sin, s) && thom_test::encloses(got.cos, c) &&
                    thom_test::encloses(si, s) && thom_test::encloses(co, c);
    log.check(ok, [&] { return std::string(smp.kind) + " " + describe(x, s, c, got); });
    // sincos gives [-1, 1] by design from width 6 on; below that it must be tight.
    if (!(thom::hi(x) - thom::lo(x) < 6.0) || thom::mag(x) > kMaxAngle) continue;
    const double excess = std::max(width_of(got.sin) - exact_width(s),
                                   width_of(got.cos) - exact_width(c));
    worst_excess = std::max(worst_excess, excess);
    tight.check(excess <= 1e-14, [&] { return std::string(smp.kind) + " " + describe(x, s, c, got); });
  }
  std::printf("[arith] worst excess width of sincos over the exact range: %.3g\n", worst_excess);
  std::printf("[arith] extrema the 256-bit pi bracket could not place: %lld\n",
              thom_test::undecided_extrema() - undecided_before);
}

// sincos_point keeps its last few results (src/DESIGN.md §Arithmetic). A kept result must
// be the one computing gives, bit for bit, and a call outside the upward mode (a bug in its
// caller) must neither be served a kept result nor leave one behind.
TEST(Trig, KeptPointResultsAreTheComputedOnes) {
  auto bits_equal = [](const thom::SinCos& a, const thom::SinCos& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
  };
  RandomDoubles rnd(1414213);
  std::vector<double> xs;
  for (int i = 0; i < 64; ++i) xs.push_back(random_point(rnd));
  std::vector<thom::SinCos> computed;
  for (double x : xs) computed.push_back(upward([&] { return thom::sincos_point(x); }));
  int differ = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    // Asked again at once: kept.
    EXPECT_TRUE(bits_equal(upward([&] { return thom::sincos_point(xs[i]); }), computed[i])) << xs[i];
    // Asked in the nearest mode, then again in the upward mode: never the nearest answer.
    std::fesetround(FE_TONEAREST);
    const thom::SinCos nearest = thom::sincos_point(xs[i]);
    differ += bits_equal(nearest, computed[i]) ? 0 : 1;
    EXPECT_TRUE(bits_equal(upward([&] { return thom::sincos_point(xs[i]); }), computed[i])) << xs[i];
  }
  EXPECT_GT(differ, 0) << "the modes gave the same bits everywhere: this test could not fail";
}

}  // namespace
