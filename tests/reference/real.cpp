#include "real.hpp"

#include <cmath>
#include <regex>
#include <stdexcept>

namespace reference {

Real parse_real(std::string_view decimal) {
  static const std::regex literal(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  const std::string s(decimal);
  if (!std::regex_match(s, literal)) throw std::invalid_argument("not a decimal: " + s);
  return Real(s);  // mpfr_set_str: correctly rounded
}

Real pi() {
  static const Real value = boost::math::constants::pi<Real>();  // mpfr_const_pi
  return value;
}
Real two_pi() { return 2 * pi(); }

Real reduce_angle(const Real& a) {
  const Real t = two_pi();
  Real r = a - t * floor((a + pi()) / t);
  if (r >= pi()) r -= t;
  return r;
}

double reduce_angle(double a) {
  constexpr double t = 6.283185307179586;
  double r = a - t * std::floor((a + 0.5 * t) / t);
  if (r >= 0.5 * t) r -= t;
  return r;
}

Real angle_distance(const Real& a, const Real& b) { return abs(reduce_angle(a - b)); }

std::string to_string(const Real& x, int digits) {
  return x.str(digits, std::ios_base::scientific);
}

}  // namespace reference
