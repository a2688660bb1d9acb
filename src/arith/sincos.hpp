// Guaranteed sine and cosine. Boost.Interval's own sin/cos trust the C library; these
// use only +, −, × in outward rounding (Cody–Waite reduction, Taylor series with a
// Lagrange remainder), so they enclose the exact values whatever libm does.
#pragma once

#include "arith/interval.hpp"

namespace thom {

struct SinCos {
  Interval sin;
  Interval cos;
};

/// Enclosures of sin x and cos x at a double x.
SinCos sincos_point(double x);

/// Enclosures of {sin t : t ∈ x} and {cos t : t ∈ x}.
SinCos sincos(const Interval& x);
Interval sin(const Interval& x);
Interval cos(const Interval& x);

}  // namespace thom
