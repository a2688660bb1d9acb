// Rotating a point value by an unknown small angle e ∈ [−ρ, ρ]:
//   cos(c + e) = cos c cos e − sin c sin e,  with cos e ∈ [1 − ρ²/2, 1], sin e ∈ [−ρ, ρ].
// This "centred" enclosure is what makes one sincos per variable enough for every wave.
#pragma once

#include <algorithm>

#include "arith/interval.hpp"

namespace thom {

struct Rotor {
  Interval cos_e;
  Interval sin_e;
};

/// Enclosures of cos e and sin e for all |e| ≤ rho.
inline Rotor rotor(double rho) {
  if (rho == 0.0) return {Interval(1.0), Interval(0.0)};
  const double c_lo = lo(Interval(1.0) - Interval(0.5) * sqr(Interval(rho)));
  const double s = std::min(rho, 1.0);
  return {Interval(std::max(c_lo, -1.0), 1.0, true), symmetric(s)};
}

struct UnitPair {
  Interval c;  // cos of the angle
  Interval s;  // sin of the angle
};

inline UnitPair rotate(const UnitPair& p, const Rotor& e) {
  return {p.c * e.cos_e - p.s * e.sin_e, p.s * e.cos_e + p.c * e.sin_e};
}

inline UnitPair times(const UnitPair& p, const UnitPair& q) {
  return {p.c * q.c - p.s * q.s, p.s * q.c + p.c * q.s};
}

inline UnitPair conj(const UnitPair& p) { return {p.c, -p.s}; }

inline UnitPair clamp_unit(const UnitPair& p) {
  const Interval unit(-1.0, 1.0);
  UnitPair r = p;
  if (!intersect(p.c, unit, r.c)) r.c = unit;
  if (!intersect(p.s, unit, r.s)) r.s = unit;
  return r;
}

}  // namespace thom
