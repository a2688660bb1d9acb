// The 4-D domain of the ball system that parameterises unordered pairs of the torus:
// m ∈ [−π, π]², φ ∈ [0, π], r ∈ [−r0, π²/2] with x+ − x− = 2√r·u ∈ [−π, π]² (ALGORITHM.md
// §3), every side widened by a margin so that roots on a seam are interior to some box;
// roots found twice across a seam are merged afterwards.
#pragma once

#include "arith/box.hpp"

namespace thom {

struct BallDomain {
  static constexpr double kMargin = 0.02;  // radians, on m, φ and the pair difference
  static constexpr double kRMin = -0.02;   // r0: keeps the cusps (r = 0) interior

  static Box<4> box();
  /// Largest |x+ − x−| component kept: π + margin.
  static double max_difference();
};

}  // namespace thom
