// Tight enclosures of the constants the angle arithmetic needs (checked against MPFR
// in tests/arith/test_constants.cpp; src/DESIGN.md §Arithmetic).
#pragma once

#include "arith/interval.hpp"

namespace thom {

/// The doubles just below and just above π and 2π: the bounds of the enclosures below.
/// kPi and kTwoPi (the doubles nearest π and 2π) serve wherever a double only chooses —
/// a lift of the torus, a cut, a default range — and proves nothing.
constexpr double kPi = 0x1.921fb54442d18p+1;
constexpr double kPiUp = 0x1.921fb54442d19p+1;
constexpr double kTwoPi = 0x1.921fb54442d18p+2;
constexpr double kTwoPiUp = 0x1.921fb54442d19p+2;

inline Interval pi_interval() { return Interval(kPi, kPiUp, true); }
inline Interval two_pi_interval() { return Interval(kTwoPi, kTwoPiUp, true); }
inline Interval half_pi_interval() { return Interval(0x1.921fb54442d18p+0, 0x1.921fb54442d19p+0, true); }

// π/2 = P1 + P2 + P3 with P1, P2 of 26 significant bits each (Cody–Waite): k·P1 and k·P2
// are exact for |k| < 2^27, so argument reduction stays tight up to |x| ≈ 2·10^8.
constexpr double kHalfPiChunk1 = 0x1.921fb58p+0;
constexpr double kHalfPiChunk2 = -0x1.dde974p-27;
inline Interval half_pi_chunk3() { return Interval(0x1.1a62633145c06p-54, 0x1.1a62633145c07p-54, true); }

}  // namespace thom
