// Exact order of two decimal literals. An interval "[lo, hi]" is reversed when the
// decimals are, even if their tightest enclosures overlap (0.70000000000000001 > 0.7
// although both round into the same pair of doubles).
#pragma once

#include <string_view>

namespace thom {

/// -1, 0 or 1 as a < b, a = b, a > b. Both must be decimal literals (parse_decimal
/// accepts them).
int compare_decimals(std::string_view a, std::string_view b);

}  // namespace thom
