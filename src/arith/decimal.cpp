#include "arith/decimal.hpp"

#include <cctype>
#include <cerrno>
#include <cfenv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace thom {
namespace {

bool is_decimal_literal(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == s.size();
}

// glibc's strtod rounds correctly in the current rounding mode (since glibc 2.17), so
// parsing once downward and once upward brackets the decimal by adjacent doubles.
double strtod_rounded(const std::string& s, int mode) {
  const int saved = std::fegetround();
  std::fesetround(mode);
  errno = 0;
  const double v = std::strtod(s.c_str(), nullptr);
  std::fesetround(saved);
  return v;
}

}  // namespace

std::optional<Interval> parse_decimal(std::string_view text) {
  if (!is_decimal_literal(text)) return std::nullopt;
  const std::string s(text);
  const double l = strtod_rounded(s, FE_DOWNWARD);
  const double h = strtod_rounded(s, FE_UPWARD);
  if (!std::isfinite(l) || !std::isfinite(h) || l > h) return std::nullopt;
  return Interval(l, h, true);
}

}  // namespace thom
