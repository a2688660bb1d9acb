// The 4-D domain of the ball system that parameterises unordered pairs of the torus
// near the diagonal: m ∈ [−π, π]², φ ∈ [0, π], r ∈ [−r0, r_near] (src/DESIGN.md
// §Ball system; the pairs farther apart are searched by PairProblem). Every side is
// widened by a margin so that roots on a seam are interior to some box; roots found
// twice are merged afterwards.
#pragma once

#include "arith/box.hpp"

namespace thom {

struct BallDomain {
  static constexpr double kMargin = 0.02;  // radians, on m, φ and the pair difference
  static constexpr double kRMin = -0.02;   // r0: keeps the cusps (r = 0) interior

  static Box<4> box() { return box_covering(kCovered); }
  /// The same domain for every pair within max-norm distance d (the continuation
  /// searches cover more of the pairs with the ball system: node_continuation.hpp).
  static Box<4> box_covering(double d);
  /// Largest |x+ − x−| component kept: π + margin.
  static double max_difference();
  /// Every pair of the torus within this max-norm distance has a lift in box().
  static constexpr double kCovered = 0.55;
  /// Largest r: every pair within d (max norm) on the torus.
  static double max_r(double d = kCovered);
};

}  // namespace thom
