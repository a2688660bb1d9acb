// The entire functions of the ball system (src/DESIGN.md §Ball system):
//   C(t) = cos √t,        continued by cosh √−t for t < 0,
//   S(t) = sin √t / √t,   continued by sinh √−t / √−t,
//   S'(t) = (C − S)/(2t), and C'(t) = −S(t)/2.
// All three are power series in t; near 0 that series (with its remainder) is used,
// from t = 1 on the closed forms in interval arithmetic.
#pragma once

#include "arith/interval.hpp"

namespace thom {

struct RootTrig {
  Interval c;   // C(t)
  Interval s;   // S(t)
  Interval ds;  // S'(t)
};

/// Enclosures of C, S and S' over the interval t. For t below −4 (never reached by the
/// ball system, whose r ≥ −r0 is tiny) the result is the whole line.
RootTrig root_trig(const Interval& t);

}  // namespace thom
