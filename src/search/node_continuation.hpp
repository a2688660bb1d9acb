// Node counts over a parameter box by continuation (continues cusp_continuation.hpp;
// src/DESIGN.md §Continuation).
//
// Let J be the whole torus (a border: see the end) and P a box of parameters with no
// band set aside. The nodes
// of p are the unordered pairs {a ≠ b} of points of {σ = 0} with f(a) = f(b), except the
// pairs of two points of one internal-motion line (line_roots.hpp). Suppose
//  (i)   the cusp count is proved by continuation (cusp_continuation.hpp), with
//        {σ = 0} smooth (∇σ ≠ 0 on it) and never tangent to a line, for every p of P;
//  (ii)  this search covers D × P (D the ball domain: pairs near the diagonal, r ≥ 0)
//        with boxes each of which holds no root of the ball system B for any p, or has
//        ∂B/∂(m, r, φ) nonsingular;
//  (iii) the same for system (3) over the far pairs × P;
//  (iv)  wherever the two points of a box may lie on one line, the roots there whose two
//        points are on the line stay on it (σ_θ2 ≠ 0 at both, ∂p_x/∂θ3 ≠ 0).
// Then the set N of pairs (node, p) is closed. A limit of nodes {a*, b*} with a* ≠ b* is a
// root of (3) — a node, or two points of one line, but near such a root every root is
// one (iv). With a* = b* the nodes collapse onto the diagonal: in ball coordinates they
// tend to a root (m*, 0, φ*) of B, and by (i) m* is a cusp of p*, u(φ*) its kernel (σ = 0,
// ∇σ ≠ 0, Df·u = 0, ∇σ·u = 0; not on a line, where {σ = 0} is never tangent). The cusp
// continues, c(p) with its kernel direction, so (c(p), 0, φ(p)) is a root of B for p near
// p*; B is regular there (ii): near (m*, 0, φ*) every root has r = 0 and no node can come
// close. Every node is a regular root (ii, iii), so N is locally the graph of a
// continuous node(p). N → P is a covering: every p of P has as many nodes as the centre,
// whose nodes a point search proves. Regularity at one lift (m + 2πk, φ + π) of a pair is
// regularity at all, so the domains' seams and the near/far overlap change nothing.
// Boxes are (ball or pair coordinates, q1, q2, q3), as in the cusp search. With the θ2
// mirror (model/mirror.hpp) (ii)–(iv) hold at a pair exactly when at its mirror image, so
// half of each domain is searched (mirror_half_excluded; src/DESIGN.md §Continuation).
// J with a border: the nodes are the pairs with both points in J. A box one of whose two
// points may lie on ∂J is settled only by holding no root (one with a point outside J
// holds no such pair); with the cusps kept off ∂J (cusp_continuation.hpp), a limit of
// nodes of J has both points off ∂J, and the argument above applies inside J.
#pragma once

#include <array>
#include <vector>

#include "model/parameters.hpp"
#include "search/joint_domain.hpp"
#include "search/records.hpp"
#include "search/singular_cover.hpp"
#include "search/sub_cell.hpp"
#include "search/swept.hpp"
#include "search/stats.hpp"
#include "systems/ball_system.hpp"
#include "systems/cusp_system.hpp"
#include "systems/map_readings.hpp"

namespace thom {

/// The continuation searches give the ball system every pair within this max-norm
/// distance (the point searches: BallDomain::kCovered): near the diagonal, pairs on
/// either side of a fold of the image are far better conditioned in ball coordinates.
constexpr double kBallCoverage = 1.0;

/// (ii) and (iv) on (m2, m3, r, φ, q1, q2, q3), over BallDomain::box_covering(kBallCoverage).
class BallContinuationProblem {
 public:
  using BoxType = Box<4 + kSwept>;
  BallContinuationProblem(SubCellSystems& cell, const Parameters& params, const Swept& swept,
                          double precision);
  static BoxType whole(const Box<4>& ball_domain, const Parameters& cell, const Swept& swept);
  void process(const BoxType& b, std::vector<BoxType>& children, SearchStats& stats);
  std::vector<UndecidedBox<4>> undecided;  // ball boxes

 private:
  SubCellSystems& cell_;
  const Parameters params_;
  const Swept swept_;
  const double precision_;
};

/// With the θ2 mirror (model/mirror.hpp), the pairs (a, b) with θ2(a) + θ2(b) < 0 (lifts in
/// [−π, π]) need no search: a pair with θ2(a) ≤ θ2(b) there is the mirror image, swapped,
/// of (S b, S a), which has θ2(a) ≤ θ2(b) and a sum > 0 (src/DESIGN.md §Continuation).
/// True when every pair of the box is such a pair (any rounding: fl(x + y) < 0 ⇒ x + y < 0).
inline bool mirror_half_excluded(const Interval& theta2_a, const Interval& theta2_b) {
  return hi(theta2_a) + hi(theta2_b) < 0.0;
}

/// (iii) and (iv) on (θ2, θ3 of a, θ2, θ3 of b, q1, q2, q3); with `mirror`, over the
/// pairs with θ2(a) + θ2(b) ≥ 0 only.
class PairContinuationProblem {
 public:
  using BoxType = Box<4 + kSwept>;
  PairContinuationProblem(SubCellSystems& cell, const Parameters& params, const Swept& swept,
                          double precision, bool mirror = false);
  void process(const BoxType& b, std::vector<BoxType>& children, SearchStats& stats);
  std::vector<UndecidedBox<4>> undecided;  // pair boxes

 private:
  SubCellSystems& cell_;
  const Parameters params_;
  const Swept swept_;
  const double precision_;
  const bool mirror_;
};

}  // namespace thom
