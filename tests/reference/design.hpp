// A point manipulator as the user writes it: seven decimal strings (modified
// Denavit–Hartenberg, src/DESIGN.md §Model), and their values in a number type T.
#pragma once

#include <string>

#include "real.hpp"

namespace reference {

template <class T>
struct DesignValues {
  T d2, d3, d4, r2, r3, beta2, beta3;
};

struct Design {
  std::string d2 = "1", d3 = "0", d4 = "0", r2 = "0", r3 = "0", beta2 = "0", beta3 = "0";

  /// The decimals rounded once by MPFR.
  DesignValues<Real> exact() const {
    return {parse_real(d2), parse_real(d3), parse_real(d4), parse_real(r2),
            parse_real(r3), parse_real(beta2), parse_real(beta3)};
  }
  /// The nearest doubles (for the coarse double-precision sampling only).
  DesignValues<double> approximate() const {
    const DesignValues<Real> e = exact();
    return {double(e.d2), double(e.d3), double(e.d4), double(e.r2),
            double(e.r3), double(e.beta2), double(e.beta3)};
  }
  std::string describe() const {
    return "d2=" + d2 + " d3=" + d3 + " d4=" + d4 + " r2=" + r2 + " r3=" + r3 +
           " beta2=" + beta2 + " beta3=" + beta3;
  }
};

}  // namespace reference
