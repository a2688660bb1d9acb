#include "io/config_values.hpp"

#include <cctype>
#include <cfenv>
#include <cfloat>
#include <cmath>
#include <charconv>
#include <cstdlib>
#include <utility>

#include "arith/constants.hpp"
#include "arith/decimal.hpp"
#include "io/decimal_order.hpp"
#include "io/job_config.hpp"
#include "io/message_text.hpp"

namespace thom {
namespace {

// A value from the file inside a message: escaped and cut (excerpt).
std::string quoted(const std::string& value) { return "'" + excerpt(value) + "'"; }

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

}  // namespace

void ConfigSite::fail(const std::string& message) const { throw ConfigError(file, line, key, message); }

Interval read_number(const ConfigSite& at, const std::string& value) {
  const std::optional<Interval> x = parse_decimal(value);
  if (!x) at.fail("bad number " + quoted(value) + " (expected a decimal such as 0.7 or -2.5e-3)");
  // A decimal that is not 0 but below the smallest normal double (1e-400 would become
  // [0, 5e-324]) means nothing thom can compute with: refused, not rounded to 0.
  const bool zero = lo(*x) == 0.0 && hi(*x) == 0.0;
  if (!zero && std::max(std::fabs(lo(*x)), std::fabs(hi(*x))) < DBL_MIN)
    at.fail("number " + quoted(value) + " is below 2.2e-308, the smallest normal double (write 0 or a larger number)");
  return *x;
}

namespace {

// The enclosures of the two decimals of "[lo, hi]", checked to be in order.
std::pair<Interval, Interval> interval_ends(const ConfigSite& at, const std::string& value) {
  if (value.size() < 2 || value.front() != '[' || value.back() != ']')
    at.fail("expected an interval '[lo, hi]', got " + quoted(value));
  const std::string inside = trim(value.substr(1, value.size() - 2));
  if (inside.empty()) at.fail("empty interval " + quoted(value));
  const std::size_t comma = inside.find(',');
  if (comma == std::string::npos || inside.find(',', comma + 1) != std::string::npos)
    at.fail("expected an interval '[lo, hi]', got " + quoted(value));
  const std::string a = trim(inside.substr(0, comma)), b = trim(inside.substr(comma + 1));
  const Interval x = read_number(at, a), y = read_number(at, b);
  // Compare the decimals themselves: their enclosures may overlap although a > b.
  if (compare_decimals(a, b) > 0) at.fail("reversed interval " + quoted(value) + " (lo > hi)");
  return {x, y};
}

}  // namespace

Interval read_interval(const ConfigSite& at, const std::string& value) {
  const auto [x, y] = interval_ends(at, value);
  return Interval(lo(x), hi(y), true);
}

Interval read_joint_range(const ConfigSite& at, const std::string& value) {
  const auto [x, y] = interval_ends(at, value);
  UpwardRounding up;
  // Reject only what is certainly wider than 2π: the decimals, not their enclosures,
  // are what the user wrote (the enclosure of [-π, π] to 20 digits is wider by ulps).
  const Interval w = y - x;
  if (lo(w) > hi(two_pi_interval()))
    at.fail("joint interval " + quoted(value) + " is wider than 2*pi");
  // Joint angles are taken in [-pi, pi] (the singular-set cover, the node pairs and the
  // output are reduced to it); again only what is certainly outside is refused.
  if (hi(x) < -hi(pi_interval()) || lo(y) > hi(pi_interval()))
    at.fail("joint interval " + quoted(value) + " is not inside [-pi, pi] (shift it by a multiple of 2*pi)");
  if (!(hi(w) > 0.0)) at.fail("joint interval " + quoted(value) + " has no width: there is nothing to search");
  return Interval(lo(x), hi(y), true);
}

Interval read_number_or_interval(const ConfigSite& at, const std::string& value) {
  return !value.empty() && value.front() == '[' ? read_interval(at, value) : read_number(at, value);
}

double read_positive(const ConfigSite& at, const std::string& value) {
  const Interval x = read_number(at, value);
  if (!(lo(x) > 0.0)) at.fail("must be positive, got " + quoted(value));
  // A precision or a period is a plain double: the nearest one (1e-9 is 1e-9), whatever
  // rounding mode the caller runs in.
  const int saved = std::fegetround();
  std::fesetround(FE_TONEAREST);
  const double v = std::strtod(value.c_str(), nullptr);
  std::fesetround(saved);
  return v;
}

int read_integer(const ConfigSite& at, const std::string& value, int min) {
  int n = 0;
  const char* end = value.data() + value.size();
  const auto [p, ec] = std::from_chars(value.data(), end, n);
  if (ec != std::errc() || p != end || value.empty())
    at.fail("expected a whole number, got " + quoted(value));
  if (n < min) at.fail("must be at least " + std::to_string(min) + ", got " + quoted(value));
  return n;
}

bool read_yes_no(const ConfigSite& at, const std::string& value) {
  if (value == "yes") return true;
  if (value == "no") return false;
  at.fail("expected 'yes' or 'no', got " + quoted(value));
}

SweepRange read_sweep_range(const ConfigSite& at, const std::string& value) {
  const std::size_t close = value.rfind(']');
  const std::size_t slash = value.find('/', close == std::string::npos ? 0 : close);
  if (value.empty() || value.front() != '[' || close == std::string::npos || slash == std::string::npos ||
      !trim(value.substr(close + 1, slash - close - 1)).empty())
    at.fail("expected '[lo, hi] / n', got " + quoted(value));
  SweepRange r;
  r.range = read_interval(at, trim(value.substr(0, close + 1)));
  const std::string n = trim(value.substr(slash + 1));
  int cells = 0;
  const auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), cells);
  if (n.empty() || ec != std::errc() || p != n.data() + n.size() || cells < 1)
    at.fail("the number of cells after '/' must be a whole number >= 1, got " + quoted(n));
  r.cells = cells;
  return r;
}

}  // namespace thom
