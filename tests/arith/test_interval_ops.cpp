// +, −, ×, ÷, square and square root of thom::Interval against MPFR. Each operation is
// monotone in each argument on sign-definite pieces, so its exact range is spanned by
// end-point combinations; MPFR at 256 bits gives that range rounded outward, and its
// rounding to double in the same direction is the best possible double bound. Boost's
// "opposite" policy promises exactly that bound, so the tests demand equality, not just
// enclosure (a compiler folding −(−a − b) into a + b would break both).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "arith/interval.hpp"
#include "mpfr_interval.hpp"
#include "random_doubles.hpp"
#include "test_support.hpp"

namespace {

using thom::Interval;
using thom_test::CaseLog;
using thom_test::MpI;
using thom_test::RandomDoubles;
using thom_test::str;
using thom_test::upward;

constexpr double kInf = std::numeric_limits<double>::infinity();

double random_value(RandomDoubles& r) {
  switch (r.integer(0, 9)) {
    case 0: return r.sign() * r.binary(-1074, 1023);  // anything, subnormals included
    case 1: return r.sign() * r.binary(-1074, -1000);
    case 2: return r.sign() * r.binary(960, 1023);     // products overflow
    case 3: return r.coin() ? 0.0 : -0.0;
    case 4: return static_cast<double>(r.integer(-8, 8));
    default: return r.sign() * r.binary(-30, 30);
  }
}

Interval random_interval(RandomDoubles& r) {
  double a = random_value(r), b;
  switch (r.integer(0, 4)) {
    case 0: b = a; break;                                                  // point
    case 1: b = RandomDoubles::ulps(a, static_cast<int>(r.integer(1, 4))); break;
    case 2: a = -std::abs(a); b = std::abs(random_value(r)); break;         // mixed signs
    default: b = random_value(r); break;
  }
  if (b < a) std::swap(a, b);
  return Interval(a, b, true);
}

MpI ref(const Interval& x) {
  return MpI(thom_test::Mp(thom::lo(x), thom_test::kRefPrec),
             thom_test::Mp(thom::hi(x), thom_test::kRefPrec));
}

// Exact range of v² over x, rounded outward.
MpI ref_square(const MpI& x) {
  if (!thom_test::contains_zero(x)) return x * x;  // one sign: corners are lo², lo·hi, hi²
  MpI r = MpI::point(0.0);
  for (const thom_test::Mp* e : {&x.lo, &x.hi})
    r = thom_test::hull(r, MpI::point(*e) * MpI::point(*e));
  return r;
}

bool is_best(const Interval& got, const MpI& exact) {
  return thom::lo(got) == thom_test::to_double(exact.lo, MPFR_RNDD) &&
         thom::hi(got) == thom_test::to_double(exact.hi, MPFR_RNDU);
}

std::string args(const Interval& x, const Interval& y) { return str(x) + " op " + str(y); }

TEST(IntervalOps, ArithmeticGivesTheBestEnclosure) {
  RandomDoubles rnd(20240601);
  CaseLog add("Interval +"), sub("Interval -"), mul("Interval *"), div("Interval / (0 not in divisor)"),
      neg("Interval unary -"), mixed("Interval op double");
  constexpr int kPairs = 60000;
  for (int i = 0; i < kPairs; ++i) {
    const Interval x = random_interval(rnd), y = random_interval(rnd);
    const MpI X = ref(x), Y = ref(y);
    const double d = thom::lo(y);
    const MpI D = MpI::point(d);
    const auto [s, t, p, n, xd, dx, xtd] = upward([&] {
      return std::tuple{x + y, x - y, x * y, -x, x + d, d - x, x * d};
    });
    add.check(is_best(s, X + Y), [&] { return args(x, y) + " = " + str(s); });
    sub.check(is_best(t, X - Y), [&] { return args(x, y) + " = " + str(t); });
    mul.check(is_best(p, X * Y), [&] { return args(x, y) + " = " + str(p); });
    neg.check(is_best(n, -X), [&] { return str(x) + " -> " + str(n); });
    mixed.check(is_best(xd, X + D) && is_best(dx, D - X) && is_best(xtd, X * D),
                [&] { return args(x, y) + ": " + str(xd) + " " + str(dx) + " " + str(xtd); });
    if (!thom_test::contains_zero(Y)) {
      const auto [q, qd, dq] = upward([&] { return std::tuple{x / y, x / d, d / x}; });
      div.check(is_best(q, X / Y) && is_best(qd, X / D),
                [&] { return args(x, y) + " = " + str(q) + ", / lo(y) = " + str(qd); });
      if (!thom_test::contains_zero(X))
        div.check(is_best(dq, D / X), [&] { return args(x, y) + ": lo(y) / x = " + str(dq); });
    }
  }
}

// The exact range of x / y over y ∖ {0} when y touches 0 is unbounded; a single interval
// enclosing it must be infinite on the side(s) the quotient escapes to.
TEST(IntervalOps, DivisionByIntervalsTouchingZero) {
  RandomDoubles rnd(7);
  CaseLog log("Interval / (0 in divisor)");
  for (int i = 0; i < 20000; ++i) {
    Interval x = random_interval(rnd);
    if (thom::lo(x) == 0.0 && thom::hi(x) == 0.0) continue;  // 0 / y is 0: nothing unbounded
    const double y_end = std::abs(random_value(rnd)) + 1.0;
    const int shape = static_cast<int>(rnd.integer(0, 2));
    const Interval y = shape == 0 ? Interval(0.0, y_end, true)
                     : shape == 1 ? Interval(-y_end, 0.0, true)
                                  : Interval(-y_end, y_end, true);
    const Interval q = upward([&] { return x / y; });
    // Points of the range: x's end points over y's nonzero end points.
    bool ok = true;
    const MpI X = ref(x);
    for (double ye : {thom::lo(y), thom::hi(y)})
      if (ye != 0.0) ok = ok && thom_test::encloses(q, X / MpI::point(ye));
    // Sides to which x / y escapes as y → 0 from inside y.
    const bool x_pos = thom::lo(x) > 0.0 || (thom::lo(x) == 0.0 && thom::hi(x) > 0.0);
    const bool x_neg = thom::hi(x) < 0.0 || (thom::hi(x) == 0.0 && thom::lo(x) < 0.0);
    const bool x_both = !x_pos && !x_neg;
    const bool y_pos = thom::hi(y) > 0.0, y_neg = thom::lo(y) < 0.0;
    const bool up = x_both || (x_pos && y_pos) || (x_neg && y_neg);
    const bool down = x_both || (x_pos && y_neg) || (x_neg && y_pos);
    if (up) ok = ok && thom::hi(q) == kInf;
    if (down) ok = ok && thom::lo(q) == -kInf;
    log.check(ok, [&] { return args(x, y) + " = " + str(q); });
  }
}

TEST(IntervalOps, SquareAndSquareRoot) {
  RandomDoubles rnd(99);
  CaseLog sq("thom::sqr"), rt("thom::sqrt_nonneg");
  for (int i = 0; i < 100000; ++i) {
    const Interval x = random_interval(rnd);
    const MpI X = ref(x);
    const Interval s = upward([&] { return thom::sqr(x); });
    sq.check(is_best(s, ref_square(X)), [&] { return str(x) + "^2 = " + str(s); });
    if (thom::hi(x) < 0.0) continue;
    const Interval r = upward([&] { return thom::sqrt_nonneg(x); });
    const MpI R = thom_test::sqrt(X);  // √ of x ∩ [0, ∞)
    // The lower bound is the upward root stepped down: one ulp below the best bound
    // when the root is exact, the best bound otherwise.
    const double best_lo = thom_test::to_double(R.lo, MPFR_RNDD);
    const bool ok = thom_test::encloses(r, R) &&
                    thom::lo(r) >= std::nextafter(best_lo, -kInf) &&
                    thom::hi(r) == thom_test::to_double(R.hi, MPFR_RNDU);
    rt.check(ok, [&] { return "sqrt " + str(x) + " = " + str(r) + ", exact " + thom_test::str(R); });
  }
}

// The helpers the solver uses to size boxes and pick points must bound what they claim.
TEST(IntervalOps, WidthRadiusMidpointMagnitude) {
  RandomDoubles rnd(5);
  CaseLog log("width/radius_about/mid/mag/mig");
  for (int i = 0; i < 50000; ++i) {
    const Interval x = random_interval(rnd);
    if (std::isinf(thom::lo(x)) || std::isinf(thom::hi(x))) continue;
    const MpI X = ref(x);
    const auto [w, m, rad, mg, mi] = upward([&] {
      const double c = thom::mid(x);
      return std::tuple{thom::width(x), c, thom::radius_about(x, c), thom::mag(x), thom::mig(x)};
    });
    thom_test::Mp exact_w(thom_test::kRefPrec), gap(thom_test::kRefPrec), c(m, thom_test::kRefPrec);
    mpfr_sub(exact_w.get(), X.hi.get(), X.lo.get(), MPFR_RNDU);
    bool ok = mpfr_cmp_d(exact_w.get(), w) <= 0;                  // width ≥ hi − lo
    ok = ok && thom::lo(x) <= m && m <= thom::hi(x);               // mid ∈ x
    mpfr_sub(gap.get(), c.get(), X.lo.get(), MPFR_RNDU);
    ok = ok && mpfr_cmp_d(gap.get(), rad) <= 0;                    // radius ≥ c − lo
    mpfr_sub(gap.get(), X.hi.get(), c.get(), MPFR_RNDU);
    ok = ok && mpfr_cmp_d(gap.get(), rad) <= 0;                    // radius ≥ hi − c
    ok = ok && mg == std::max(std::abs(thom::lo(x)), std::abs(thom::hi(x)));
    const bool has_zero = thom::lo(x) <= 0.0 && 0.0 <= thom::hi(x);
    ok = ok && mi == (has_zero ? 0.0 : std::min(std::abs(thom::lo(x)), std::abs(thom::hi(x))));
    log.check(ok, [&] { return str(x) + ": width, mid, radius " + str(Interval(w)) + str(Interval(m)) + str(Interval(rad)); });
  }
}

}  // namespace
