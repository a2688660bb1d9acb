#include "io/decimal_order.hpp"

#include <cctype>
#include <limits>
#include <string>

namespace thom {
namespace {

// value = sign · 0.digits · 10^exponent, digits without leading or trailing zeros
// (empty for zero).
struct Scientific {
  int sign = 0;
  std::string digits;
  long long exponent = 0;
};

bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

Scientific normalize(std::string_view s) {
  Scientific r;
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  std::string all;            // every mantissa digit
  long long point = -1;       // digits before the decimal point
  for (; i < s.size() && (digit(s[i]) || s[i] == '.'); ++i) {
    if (s[i] == '.') point = static_cast<long long>(all.size());
    else all += s[i];
  }
  if (point < 0) point = static_cast<long long>(all.size());
  long long e = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
    constexpr long long cap = std::numeric_limits<long long>::max() / 20;  // saturate
    for (; i < s.size() && digit(s[i]); ++i) e = e < cap ? 10 * e + (s[i] - '0') : cap;
    if (eneg) e = -e;
  }
  const std::size_t first = all.find_first_not_of('0');
  if (first == std::string::npos) return r;  // zero, whatever its sign
  const std::size_t last = all.find_last_not_of('0');
  r.sign = negative ? -1 : 1;
  r.digits = all.substr(first, last - first + 1);
  r.exponent = e + point - static_cast<long long>(first);
  return r;
}

}  // namespace

int compare_decimals(std::string_view a, std::string_view b) {
  const Scientific x = normalize(a), y = normalize(b);
  if (x.sign != y.sign) return x.sign < y.sign ? -1 : 1;
  if (x.sign == 0) return 0;
  int magnitude = 0;  // order of |x| and |y|
  if (x.exponent != y.exponent) magnitude = x.exponent < y.exponent ? -1 : 1;
  else if (x.digits != y.digits) magnitude = x.digits < y.digits ? -1 : 1;
  return x.sign * magnitude;
}

}  // namespace thom
