// compare_decimals: the exact order of decimal literals, checked against MPFR.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "decimal_oracle.hpp"
#include "io/decimal_order.hpp"

using thom::compare_decimals;

namespace {

TEST(DecimalOrder, KnownCases) {
  EXPECT_EQ(compare_decimals("0.7", "0.70"), 0);
  EXPECT_EQ(compare_decimals("0.70000000000000001", "0.7"), 1);
  EXPECT_EQ(compare_decimals("0.7", "0.70000000000000001"), -1);
  EXPECT_EQ(compare_decimals("-1", "1"), -1);
  EXPECT_EQ(compare_decimals("0", "-0.0"), 0);
  EXPECT_EQ(compare_decimals("+0e5", "0"), 0);
  EXPECT_EQ(compare_decimals("1e3", "999"), 1);
  EXPECT_EQ(compare_decimals("1.5e-3", "0.0015"), 0);
  EXPECT_EQ(compare_decimals("-2", "-10"), 1);
  EXPECT_EQ(compare_decimals("00012.50", "12.5"), 0);
  EXPECT_EQ(compare_decimals(".5", "5e-1"), 0);
  EXPECT_EQ(compare_decimals("5.", "5"), 0);
  EXPECT_EQ(compare_decimals("1e-400", "0"), 1);  // below the doubles, still positive
}

// Random decimals with varied digits, leading/trailing zeros and exponents.
std::string random_decimal(std::mt19937_64& g) {
  std::uniform_int_distribution<int> digit(0, 9), count(0, 25), sign(0, 2), expo(-300, 300), pick(0, 3);
  std::string s;
  const int sg = sign(g);
  if (sg == 1) s += '-';
  if (sg == 2) s += '+';
  const int before = count(g) % 6, after = count(g);
  for (int i = 0; i < before; ++i) s += static_cast<char>('0' + (pick(g) == 0 ? 0 : digit(g)));
  if (before == 0 || pick(g) != 0) {
    s += '.';
    for (int i = 0; i < (before == 0 ? after + 1 : after); ++i) s += static_cast<char>('0' + digit(g));
  }
  if (pick(g) == 0) s += "e" + std::to_string(expo(g));
  return s;
}

TEST(DecimalOrder, AgreesWithMpfr) {
  std::mt19937_64 g(2024);
  int equal = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string a = random_decimal(g);
    // Half the time compare with a neighbour: the same digits with one changed or
    // trailing zeros added, where the order is decided far down.
    std::string b = random_decimal(g);
    if (i % 2 == 0) {
      b = a;
      const std::size_t e = b.find('e');
      if (i % 4 == 0) b.insert(e == std::string::npos ? b.size() : e, b.find('.') == std::string::npos ? ".000" : "000");
      else {
        const std::size_t d = b.find_last_of("0123456789", e == std::string::npos ? std::string::npos : e - 1);
        b[d] = b[d] == '9' ? '8' : static_cast<char>(b[d] + 1);
      }
    }
    const int expected = thom::samples::mpfr_compare(a, b);
    equal += expected == 0;
    ASSERT_EQ(compare_decimals(a, b), expected) << a << " vs " << b;
  }
  EXPECT_GT(equal, 1000);  // the equal case is exercised, not only the easy orders
}

}  // namespace
