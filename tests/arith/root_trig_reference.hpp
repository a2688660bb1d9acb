// Reference values and exact ranges of the ball-system functions (src/arith/root_trig.hpp)
//   C(t) = cos √t  (cosh √−t),   S(t) = sin √t / √t  (sinh √−t / √−t),   S'(t),
// in MPFR interval arithmetic from the closed forms only (thom uses a power series near
// 0), on t ∈ [−4, 400].
//
// Ranges over [a, b] are the hull of the end-point values and of the values at the
// critical points inside. Where those can lie:
//  * on [−4, 1] nowhere: C' = −S/2 < 0; with u = −t ∈ [−1, 4],
//    −S' = Σ (n+1) uⁿ/(2n+3)! and S'' = Σ (n+1)(n+2) uⁿ/(2n+5)! are positive (all terms
//    are for u ≥ 0; for u ∈ [−1, 0) the series alternate with shrinking terms, so they
//    exceed their first term minus their second: 1/6 − 2/120 and 1/60 − 6/5040);
//  * on [1, 400] only inside brackets certified once by branch and bound: a piece is
//    discarded when the interval extension of f' excludes 0, or when that of f'' excludes
//    0 and f' has the same strict sign at both ends; pieces still undecided at width
//    2^-150 are kept as brackets. Over a bracket Y ∩ [a, b] the value is bounded by the
//    mean-value form f(y0) + f'(Y)(Y − y0), whose slack is of order 2^-300.
// f' and f'' come from the differential equation 4tS'' + 6S' + S = 0 (and its derivative
// 4tS''' + 10S'' + S' = 0), C' = −S/2 and S' = (C − S)/(2t).
#pragma once

#include <vector>

#include "mpfr_interval.hpp"

namespace thom_test {

struct RootTrigRef {
  MpI c, s, ds;
};

/// Enclosures of C(t), S(t), S'(t) at a double t ∈ [−4, 400] (S'(0) = −1/6).
RootTrigRef root_trig_at(double t);

/// Enclosures of the exact ranges of C, S, S' over [a, b] ⊂ [−4, 400].
RootTrigRef root_trig_range(double a, double b);

enum class RootTrigFn { kC = 0, kS = 1, kDS = 2 };

/// The certified brackets (intervals of t) holding every critical point of C, S or S'
/// on [1, 400].
const std::vector<MpI>& critical_brackets(RootTrigFn f);

}  // namespace thom_test
