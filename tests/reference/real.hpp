// The oracle's number type: MPFR floating point with 266 bits (80 decimal digits), far
// beyond what any double interval of thom can resolve. Independent of thom's arithmetic.
#pragma once

#include <string>
#include <string_view>

#include <boost/multiprecision/mpfr.hpp>

namespace reference {

using Real = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<80>,
                                           boost::multiprecision::et_off>;

/// A decimal literal ("0.7", "-3.1415", "2.26513371857848340539993547552") rounded
/// once by MPFR to the nearest Real. Throws std::invalid_argument on anything else.
Real parse_real(std::string_view decimal);

Real pi();
Real two_pi();

/// The representative of the angle a in [−π, π).
Real reduce_angle(const Real& a);
double reduce_angle(double a);

/// |a − b| on the circle R/2πZ.
Real angle_distance(const Real& a, const Real& b);

/// Scientific notation with `digits` significant digits (for messages).
std::string to_string(const Real& x, int digits = 35);

}  // namespace reference
