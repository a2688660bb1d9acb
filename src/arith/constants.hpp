// Tight enclosures of the constants the angle arithmetic needs (checked against MPFR
// in tests/unit/test_trig.cpp).
#pragma once

#include "arith/interval.hpp"

namespace thom {

inline Interval pi_interval() { return Interval(0x1.921fb54442d18p+1, 0x1.921fb54442d19p+1, true); }
inline Interval two_pi_interval() { return Interval(0x1.921fb54442d18p+2, 0x1.921fb54442d19p+2, true); }
inline Interval half_pi_interval() { return Interval(0x1.921fb54442d18p+0, 0x1.921fb54442d19p+0, true); }

// π/2 = P1 + P2 + P3 with P1, P2 of 26 significant bits each (Cody–Waite): k·P1 and k·P2
// are exact for |k| < 2^27, so argument reduction stays tight up to |x| ≈ 2·10^8.
constexpr double kHalfPiChunk1 = 0x1.921fb58p+0;
constexpr double kHalfPiChunk2 = -0x1.dde974p-27;
inline Interval half_pi_chunk3() { return Interval(0x1.1a62633145c06p-54, 0x1.1a62633145c07p-54, true); }

}  // namespace thom
