// The proof behind a "no": the robot cannot change posture without a singularity or a
// collision when, for each sign s, no connected component of
//   F_s = {θ in the paving's domain : collision-free, s·det Df(θ) > 0}
// holds two points with one image f = (ρ², z) (in 3-D, with distinct (θ2, θ3)).
//
// F_s lies in O_s, the union of the boxes that are not colliding and whose det sign is s
// or unknown; each component of F_s lies in one component of O_s (boxes that touch, even
// at a corner; across ±π when a joint covers a whole turn). For every component K, every
// pair of its boxes (projected on (θ2, θ3)) whose image enclosures meet is excluded:
//   - the images of (sub-)boxes are disjoint, or s·det Df < 0 on one of them, or the
//     mean value theorem along a direction ℓ of the workspace separates them;
//   - on a box H containing both (a box of skewed coordinates θ = N y around them) the
//     interval matrix Df(H) is regular: f is one-to-one on H;
//   - or the fold test on H: with g1 = ℓ·f (ℓ: the left singular vector of Df at the
//     centre) and N turning ∇g1 to the diagonal, ∂g1/∂y_a ≠ 0 and ∂g1/∂y_b of one sign
//     make every level set {g1 = c} ∩ H one connected graph over y_b; along it
//     h = g2 has h'' = W / P³ with P = ∂g1/∂y_a and
//       W = P (P ∂_b D − D ∂_b P) − ∂_b g1 (P ∂_a D − D ∂_a P),  D = det Df;
//     W ≠ 0 makes h strictly convex or concave, so two points of H with one image have
//     det Df of strictly opposite signs: none is a pair of F_s. (Near a fold this holds,
//     near a cusp it does not: a collision-free cusp is a "yes".)
//   - otherwise the larger box is halved, up to a depth.
// Pairs left over, or more work than the budget, make the answer "undecided".
#pragma once

#include <string>

#include "collision/collision_report.hpp"
#include "trig/trig_bundle.hpp"

namespace thom {

struct InjectivityResult {
  bool proved = false;
  std::string detail;  // what was checked, or why it failed
};

InjectivityResult prove_injective_aspects(const CollisionAnalysis& a, const CollisionReport& report);

/// The local tests on a box H of (θ2, θ3) (any lift of the torus).
class LocalInjectivity {
 public:
  explicit LocalInjectivity(const KinematicMap& map);
  /// Df(H) is a regular interval matrix: f is one-to-one on H.
  bool regular(const Box<2>& h) const;
  /// The fold test: two points of H with one image have det Df of strictly opposite signs.
  bool fold_separates(const Box<2>& h) const;
  /// An enclosure of f(H).
  Box<2> image(const Box<2>& h) const;
  /// Disjoint boxes b1, b2 (b2 lifted next to b1): with ℓ = f(m2) − f(m1) at their
  /// centres, ℓ·(f(x2) − f(x1)) = ∫ ℓ·Df(x1 + t(x2 − x1))·(x2 − x1) dt, enclosed piece by
  /// piece along t, excludes 0: no point of b1 has the image of one of b2.
  bool separated(const Box<2>& b1, const Box<2>& b2) const;

 private:
  TrigBundle light_;   // f (2), Df (4)
  TrigBundle bundle_;  // f (2), Df (4), second derivatives of f (6), det Df and its gradient (3)
};

}  // namespace thom
