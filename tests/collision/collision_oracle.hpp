// An independent reading of the collision geometry, in long double, for the tests: the
// chain composed literally one elementary motion at a time in the world frame (θ1
// included, α2 = π/2 − β2 and α3 = −π/2 + β3 by cosl/sinl), and the distance of two
// segments by minimising the quadratic over [0, 1]² (its stationary point, then the four
// edges), a formulation that shares nothing with src/collision.
#pragma once

#include <array>
#include <vector>

#include "collision/spec.hpp"
#include "model/parameters.hpp"

namespace collision_oracle {

using L = long double;
using V = std::array<L, 3>;

struct Arm {
  L d2, d3, d4, r2, r3, beta2, beta3;
};
/// The midpoints of the parameter intervals.
Arm arm_of(const thom::Parameters& p);

/// The world position of point q of `body` (0 base … 3 link3) at θ = (t1, t2, t3).
V world(const Arm& arm, int body, const V& q, L t1, L t2, L t3);
/// The tip at θ.
V tip(const Arm& arm, L t1, L t2, L t3);

L segment_distance(const V& p0, const V& p1, const V& q0, const V& q1);

struct Capsule {
  int body = 0;  // 0 base (and obstacles), 1, 2, 3
  V a{}, b{};
  L radius = 0;
};
/// The capsules of a spec (midpoints of its intervals).
std::vector<Capsule> capsules(const thom::CollisionSpec& spec);

/// Distance of the two segments minus the sum of the radii at θ: > 0 free, ≤ 0 colliding.
L gap(const Arm& arm, const Capsule& a, const Capsule& b, L t1, L t2, L t3);

}  // namespace collision_oracle
