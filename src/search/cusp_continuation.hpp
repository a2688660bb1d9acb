// Cusp counts over a parameter box by continuation (src/DESIGN.md §Continuation).
//
// Let J be the whole torus (for a J with a border, see the end) and P a box of parameters,
// with no band set aside
// for internal motion. The cusps of p are the roots of the cusp system F(θ, p) = Df·w
// with w ≠ 0, Df ≠ 0 and off the internal-motion lines {p_x = 0} (only when
// det Df = p_x·σ factors; line_roots.hpp). This search covers J × P with boxes each of
// which is proved either (a) free of roots of F, (b) to have σ ≠ 0 (no cusp: cusps lie on
// σ = 0), or (c) to have ∂F/∂θ nonsingular and Df ≠ 0 (every root there is regular), and
// either p_x ≠ 0 or the roots of F on the line stay on it (∂f/∂θ3 ≠ 0 and ∂σ/∂θ2 ≠ 0, or
// the system (∂σ/∂θ2, p_x) regular: then near a root on the line every root of F is on
// the line), or (c') for a fixed vector ℓ with ℓ·∂f/∂θ3 ≠ 0 on the box, the system
// (σ, g = ℓ·F) regular and without root on a line (∂σ/∂θ2 ≠ 0 or σ ≠ 0 where the box
// meets one): on σ = 0 off the lines Df has rank one and range span(∂f/∂θ3), so the
// cusps of the box are exactly its roots of (σ, g), and its Jacobian's row ∇σ ≠ 0 rules
// out w = 0. Then the set C of pairs (cusp, p) is closed: a limit of cusps lies in a (c)
// box, is a regular root of F, off the lines (near a root on a line all roots are on
// it), and w cannot vanish there (at a regular root with w = 0 the root set near it is
// the path of a critical point of σ, w = 0 all along) — or in a (c') box, a root of
// (σ, g) there, so a cusp. By the implicit function theorem (for F, or for (σ, g), whose
// roots near a cusp of a (c') box are the cusps: ℓ·∂f/∂θ3 ≠ 0 and p_x ≠ 0 nearby)
// C is, near each point, the graph of a continuous θ(p); C compact, P connected: C → P
// is a covering, so every p of P has the same number of cusps. The count at the centre
// of P, proved by a point search, holds for the whole box. Boxes are (θ2, θ3, q1, q2,
// q3), q the (at most three) wide parameters (swept.hpp); where neither holds at the
// precision the box is reported: there the count may change. With the θ2 mirror
// (model/mirror.hpp) (a)–(c) hold at θ exactly when at (−θ2, θ3), (c') with ℓ
// reflected: J × P is covered by
// searching θ2 ≥ 0 (CaseAnalysis::mirrored, src/DESIGN.md §Continuation).
// J with a border: the counts are of the cusps in J. The search covers J × P, and a box
// that may hold a point of ∂J (JointDomain::meets_border) is settled by (a) or (b) only.
// A limit (θ*, p*) of cusps in J then has θ* ∉ ∂J (every box holding θ* meets ∂J and holds
// no cusp), so the set of (cusp in J, p) is closed, locally a graph in the open J by the
// argument above: a covering again.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "model/parameters.hpp"
#include "search/records.hpp"
#include "search/stats.hpp"
#include "search/sub_cell.hpp"
#include "search/swept.hpp"
#include "systems/cusp_system.hpp"

namespace thom {

class CuspContinuationProblem {
 public:
  using BoxType = Box<2 + kSwept>;  // (θ2, θ3, q1, q2, q3); an unused q is [0, 0]

  /// `cell_systems` reads the cusp system on sub-boxes of the parameter box `cell`. With
  /// `smooth_singular_set` (node counts by continuation, node_continuation.hpp) it also
  /// proves {σ = 0} smooth (no root of F with w = 0 on it) and never tangent to a line.
  CuspContinuationProblem(SubCellSystems& cell_systems, const Parameters& cell, const Swept& swept,
                          double precision, bool smooth_singular_set = false);

  /// The box J × P the search starts from.
  static BoxType whole(const Box<2>& joint, const Parameters& cell, const Swept& swept);

  void process(const BoxType& b, std::vector<BoxType>& children, SearchStats& stats);

  /// Joint boxes (θ2, θ3) where a singular root may be, for some parameter of the box.
  std::vector<UndecidedBox<2>> undecided;

 private:
  SubCellSystems& sys_;
  const Parameters cell_;
  const Swept swept_;
  const double precision_;
  const bool smooth_;
};

}  // namespace thom
