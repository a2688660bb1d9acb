// The θ2 mirror of a 3R manipulator (src/DESIGN.md §Model, "The mirror"). With
// r3 = β3 = 0 the tip in the frame of joint 2 is (p_x(θ3), 0, h(θ3)), and with β2 = 0
// (α2 = π/2)
//   ρ² = (d2 + p_x cos θ2)² + h²,   z = p_x sin θ2,
// so S: (θ2, θ3) ↦ (−θ2, θ3) mirrors the workspace section: f∘S = (ρ², −z). Then
// σ∘S = σ, the singular set, the cusps, the internal-motion lines and the nodes (pairs
// {S a, S b}) are all S-invariant, for every d2, d3, d4, r2. The continuation searches
// use it to search half of their domains (node_continuation.hpp).
#pragma once

#include "model/parameters.hpp"

namespace thom {

/// Every manipulator of the box has the θ2 mirror: r3, β2 and β3 are exactly 0 (a box
/// where they are only near 0, or wide around it, holds robots without it).
inline bool has_theta2_mirror(const Parameters& p) {
  auto exactly_zero = [](const Interval& x) { return lo(x) == 0.0 && hi(x) == 0.0; };
  return exactly_zero(p.r3) && exactly_zero(p.beta2) && exactly_zero(p.beta3);
}

}  // namespace thom
