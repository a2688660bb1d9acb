// thom::parse_decimal against MPFR's decimal reader: the result must be the tightest
// double interval holding the decimal, [RD(x), RU(x)]. MPFR reads the string at 128 bits
// rounding down (up); rounding that to double in the same direction gives RD(x) (RU(x)),
// because every double is a 128-bit MPFR number.
#include <gtest/gtest.h>

#include <gmp.h>

#include <cfenv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "arith/decimal.hpp"
#include "mpfr_interval.hpp"
#include "random_doubles.hpp"
#include "test_support.hpp"

namespace {

using thom::Interval;
using thom_test::CaseLog;
using thom_test::Mp;
using thom_test::RandomDoubles;
using thom_test::str;

struct Expected {
  bool accepted;
  double lo, hi;
};

// What parse_decimal must return for a well-formed literal s.
Expected reference(const std::string& s) {
  Mp down(128), up(128);
  char* end = nullptr;
  mpfr_strtofr(down.get(), s.c_str(), &end, 10, MPFR_RNDD);
  EXPECT_EQ(*end, '\0') << "MPFR did not read all of " << s;
  mpfr_strtofr(up.get(), s.c_str(), nullptr, 10, MPFR_RNDU);
  const double l = thom_test::to_double(down, MPFR_RNDD), h = thom_test::to_double(up, MPFR_RNDU);
  return {std::isfinite(l) && std::isfinite(h), l, h};
}

std::string digits(RandomDoubles& r, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += static_cast<char>('0' + r.integer(0, 9));
  return s;
}

// Sign, integer digits, fraction, trailing zeros and exponent drawn independently, with
// the exponent chosen so the value's decade lies in 1e-300 … 1e300 (a few beyond, to hit
// subnormals and overflow).
std::string random_literal(RandomDoubles& r) {
  std::string s;
  switch (r.integer(0, 2)) {
    case 0: s += '-'; break;
    case 1: s += '+'; break;
    default: break;
  }
  const int int_digits = static_cast<int>(r.integer(0, 20));
  const int frac_digits = static_cast<int>(r.integer(0, 25));
  const bool point = frac_digits > 0 || r.integer(0, 3) == 0;
  s += digits(r, int_digits);
  if (point) s += '.';
  s += digits(r, frac_digits);
  if (int_digits + frac_digits == 0) s += '7';
  if (r.integer(0, 3) == 0) s += std::string(static_cast<std::size_t>(r.integer(1, 6)), '0');
  if (r.integer(0, 4) != 0) {
    const int decade = r.integer(0, 50) == 0 ? static_cast<int>(r.integer(-330, 320))
                                              : static_cast<int>(r.integer(-300, 300));
    const int e = decade - int_digits + 1;
    s += r.coin() ? 'e' : 'E';
    if (e >= 0 && r.coin()) s += '+';
    if (e < 0) s += '-';
    if (r.integer(0, 5) == 0) s += '0';  // leading zero in the exponent
    s += std::to_string(std::abs(e));
  }
  return s;
}

// m / 2^j written out in decimal (m·5^j with the point j digits from the right): exact.
std::string dyadic_literal(RandomDoubles& r, double& value) {
  const unsigned long m = static_cast<unsigned long>(r.bits() >> 24);  // < 2^40
  const unsigned long j = static_cast<unsigned long>(r.integer(0, 40));
  value = std::ldexp(static_cast<double>(m), -static_cast<int>(j));
  mpz_t z;
  mpz_init(z);
  mpz_ui_pow_ui(z, 5, j);
  mpz_mul_ui(z, z, m);
  char* c = mpz_get_str(nullptr, 10, z);
  std::string d(c);
  free(c);
  mpz_clear(z);
  if (d.size() <= j) d = std::string(j + 1 - d.size(), '0') + d;
  d.insert(d.size() - j, ".");
  if (r.coin()) d += "000";
  if (r.coin()) {
    d = "-" + d;
    value = -value;
  }
  return d;
}

TEST(Decimal, RandomLiteralsGiveTheTightestInterval) {
  RandomDoubles rnd(31337);
  CaseLog log("parse_decimal random literals");
  long long accepted = 0, points = 0;
  for (int i = 0; i < 40000; ++i) {
    const std::string s = random_literal(rnd);
    const Expected e = reference(s);
    const std::optional<Interval> got = thom::parse_decimal(s);
    const bool ok = e.accepted ? got && thom::lo(*got) == e.lo && thom::hi(*got) == e.hi
                               : !got.has_value();
    accepted += e.accepted;
    points += e.accepted && e.lo == e.hi;
    log.check(ok, [&] {
      return "\"" + s + "\" -> " + (got ? str(*got) : std::string("rejected")) + ", expected " +
             (e.accepted ? str(Interval(e.lo, e.hi, true)) : std::string("rejected"));
    });
  }
  std::printf("[arith] parse_decimal: %lld accepted (%lld exact points), rest overflow\n",
              accepted, points);
  EXPECT_GT(points, 100);  // the generator does produce exact decimals (integers)
}

TEST(Decimal, ExactDecimalsArePoints) {
  RandomDoubles rnd(4242);
  CaseLog log("parse_decimal dyadic literals");
  for (int i = 0; i < 10000; ++i) {
    double v = 0.0;
    const std::string s = dyadic_literal(rnd, v);
    const std::optional<Interval> got = thom::parse_decimal(s);
    log.check(got && thom::lo(*got) == v && thom::hi(*got) == v,
              [&] { return "\"" + s + "\" -> " + (got ? str(*got) : std::string("rejected")); });
  }
}

TEST(Decimal, PaperValues) {
  for (const char* s : {"0.7", "0.2", "1.3", "0.3"}) {
    const std::optional<Interval> x = thom::parse_decimal(s);
    ASSERT_TRUE(x) << s;
    const Expected e = reference(s);
    EXPECT_EQ(thom::lo(*x), e.lo) << s;
    EXPECT_EQ(thom::hi(*x), e.hi) << s;
    EXPECT_EQ(std::nextafter(thom::lo(*x), 2.0), thom::hi(*x)) << s << ": not two consecutive doubles";
  }
  for (double v : {0.5, 1.5}) {
    const std::optional<Interval> x = thom::parse_decimal(v == 0.5 ? "0.5" : "1.5");
    ASSERT_TRUE(x);
    EXPECT_EQ(thom::lo(*x), v);
    EXPECT_EQ(thom::hi(*x), v);
  }
}

TEST(Decimal, MalformedInputsAreRejected) {
  for (const char* s : {"", "1.2.3", "abc", "1e", "--1", "inf", "nan", "1e400", "-1e400", ".",
                        "+", "-", "e5", "1e+", "1e-", " 1", "1 ", "0x1p3", "1,5", "1..2",
                        "1e5.5", "infinity", "NaN", "+-1", "1ee5", "1e5e5", "1e4000000000",
                        "1.7976931348623159e308"})
    EXPECT_FALSE(thom::parse_decimal(s).has_value()) << '"' << s << '"';
}

// The parser switches the rounding mode for itself and must hand back the caller's.
TEST(Decimal, LeavesTheRoundingModeAlone) {
  for (int mode : {FE_TONEAREST, FE_UPWARD, FE_DOWNWARD}) {
    ASSERT_EQ(std::fesetround(mode), 0);
    const std::optional<Interval> x = thom::parse_decimal("0.7");
    EXPECT_EQ(std::fegetround(), mode);
    std::fesetround(FE_TONEAREST);
    ASSERT_TRUE(x);
    const Expected e = reference("0.7");
    EXPECT_EQ(thom::lo(*x), e.lo);
    EXPECT_EQ(thom::hi(*x), e.hi);
  }
}

}  // namespace
