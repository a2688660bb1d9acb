// thom::root_trig against the exact ranges of C, S, S' computed in MPFR from the closed
// forms (root_trig_reference.hpp documents how the ranges are made rigorous).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "arith/root_trig.hpp"
#include "mpfr_interval.hpp"
#include "random_doubles.hpp"
#include "root_trig_reference.hpp"
#include "test_support.hpp"

namespace {

using thom::Interval;
using thom_test::CaseLog;
using thom_test::RandomDoubles;
using thom_test::RootTrigRef;
using thom_test::str;
using thom_test::upward;

constexpr double kLo = -4.0, kHi = 400.0;

double clamp_t(double t) { return std::clamp(t, kLo, kHi); }

double random_t(RandomDoubles& r) {
  switch (r.integer(0, 9)) {
    case 0: case 1: return r.sign() * r.log_uniform(-300, 0);  // near 0, both sides
    case 2: return RandomDoubles::ulps(1.0, static_cast<int>(r.integer(-4, 4)));
    case 3: return r.uniform(-4, 1);                           // the series region
    default: return r.uniform(kLo, kHi);
  }
}

struct Sample {
  double a, b;
  const char* kind;
};

Sample random_sample(RandomDoubles& r) {
  const double t = random_t(r);
  auto upto = [&](double w) { return clamp_t(std::max(t + w, std::nextafter(t, 1e300))); };
  switch (r.integer(0, 9)) {
    case 0: case 1: return {t, t, "point"};
    case 2: case 3: return {t, upto(r.log_uniform(-16, -8)), "tiny"};
    case 4: return {t, upto(r.log_uniform(-8, 0)), "moderate"};
    case 5: {
      const double a = r.uniform(kLo, kHi - 1);
      return {a, clamp_t(a + r.uniform(1, 404)), "wide"};
    }
    case 6: case 7: return {-r.log_uniform(-300, 0.6), r.log_uniform(-300, 0.6), "across 0"};
    default: return {1.0 - r.log_uniform(-16, 0.6), 1.0 + r.log_uniform(-16, 2.6), "across 1"};
  }
}

std::string describe(const Sample& s, const thom::RootTrig& got, const RootTrigRef& ref) {
  return std::string(s.kind) + " t = " + str(Interval(s.a, s.b, true)) + "\n  C  " + str(got.c) +
         " exact " + thom_test::str(ref.c) + "\n  S  " + str(got.s) + " exact " +
         thom_test::str(ref.s) + "\n  S' " + str(got.ds) + " exact " + thom_test::str(ref.ds);
}

double width_of(const Interval& x) { return thom::hi(x) - thom::lo(x); }

TEST(RootTrig, EnclosesTheExactRanges) {
  RandomDoubles rnd(141421356);
  CaseLog log("root_trig on t in [-4, 400]"), tight("root_trig point width <= 1e-14");
  std::vector<Sample> samples = {{0, 0, "point"}, {-0.0, 0.0, "point"}, {-4, -4, "point"},
                                 {1, 1, "point"}, {400, 400, "point"}, {-4, 400, "wide"},
                                 {-4, 1, "wide"}, {0, 1, "wide"}, {1, 400, "wide"}};
  for (int i = 0; i < 24000; ++i) samples.push_back(random_sample(rnd));
  double widest = 0.0;
  for (const Sample& s : samples) {
    ASSERT_LE(s.a, s.b);
    const RootTrigRef ref = thom_test::root_trig_range(s.a, s.b);
    const thom::RootTrig got = upward([&] { return thom::root_trig(Interval(s.a, s.b, true)); });
    const bool ok = thom_test::encloses(got.c, ref.c) && thom_test::encloses(got.s, ref.s) &&
                    thom_test::encloses(got.ds, ref.ds);
    log.check(ok, [&] { return describe(s, got, ref); });
    if (s.a != s.b) continue;
    const double w = std::max({width_of(got.c), width_of(got.s), width_of(got.ds)});
    widest = std::max(widest, w);
    tight.check(w <= 1e-14, [&] { return describe(s, got, ref); });
  }
  std::printf("[arith] widest root_trig point enclosure: %.3g\n", widest);
}

// A check on the reference's branch and bound: C' = −S/2 vanishes on [1, 400] exactly at
// t = (kπ)², k = 1..6, so it must report six brackets, the k-th holding (kπ)².
TEST(RootTrig, ReferenceFindsTheCriticalPointsOfC) {
  using thom_test::RootTrigFn;
  const std::vector<thom_test::MpI>& c = thom_test::critical_brackets(RootTrigFn::kC);
  ASSERT_EQ(c.size(), 6u);
  for (int k = 1; k <= 6; ++k) {
    thom_test::MpI pi(400);
    mpfr_const_pi(pi.lo.get(), MPFR_RNDD);
    mpfr_const_pi(pi.hi.get(), MPFR_RNDU);
    const thom_test::MpI t = (static_cast<double>(k) * pi) * (static_cast<double>(k) * pi);
    const thom_test::MpI& b = c[static_cast<std::size_t>(k - 1)];
    EXPECT_LE(mpfr_cmp(b.lo.get(), t.hi.get()), 0) << k;
    EXPECT_GE(mpfr_cmp(b.hi.get(), t.lo.get()), 0) << k;
  }
  std::printf("[arith] certified critical brackets on [1, 400]: C %zu, S %zu, S' %zu\n", c.size(),
              thom_test::critical_brackets(RootTrigFn::kS).size(),
              thom_test::critical_brackets(RootTrigFn::kDS).size());
}

// Below −4 the series bound no longer holds; thom promises only the whole line there.
TEST(RootTrig, BelowMinusFourIsTheWholeLine) {
  const thom::RootTrig r = upward([] { return thom::root_trig(Interval(-4.5, -3.0, true)); });
  for (const Interval& x : {r.c, r.s, r.ds}) {
    EXPECT_EQ(thom::lo(x), -HUGE_VAL);
    EXPECT_EQ(thom::hi(x), HUGE_VAL);
  }
}

}  // namespace
