// The tightest double enclosure of a decimal, from MPFR: an oracle independent of the
// glibc strtod that thom::parse_decimal uses.
#pragma once

#include <string>
#include <utility>

namespace thom::samples {

std::pair<double, double> mpfr_enclosure(const std::string& decimal);

/// Order of two decimals (-1, 0, 1), from 4000-bit MPFR values.
int mpfr_compare(const std::string& a, const std::string& b);

}  // namespace thom::samples
