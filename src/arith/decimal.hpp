// Decimal numbers as the tightest intervals that contain them: "0.7" becomes
// [RD(0.7), RU(0.7)], two consecutive doubles; "0.5" stays a point.
#pragma once

#include <optional>
#include <string_view>

#include "arith/interval.hpp"

namespace thom {

/// Parses a decimal literal (optional sign, digits, optional fraction and exponent).
/// Returns nothing for anything else, including overflow to infinity.
std::optional<Interval> parse_decimal(std::string_view text);

}  // namespace thom
