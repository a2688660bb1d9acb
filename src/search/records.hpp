// What the searches report. Every certified root carries two boxes: `unique`, in which
// interval Newton proved exactly one root (for every parameter of the box), and `tight`,
// a much smaller box inside it that still contains the root. The reasons a box is left
// undecided: src/DESIGN.md §Undecided boxes.
#pragma once

#include <vector>

#include "arith/box.hpp"

namespace thom {

/// A cusp in joint space (θ2, θ3) and its image (ρ², z).
struct CuspRecord {
  Box<2> unique;
  Box<2> tight;
  Box<2> workspace;
};

/// A certified root of the ball system, in ball coordinates (m2, m3, r, φ). With r > 0
/// it is a node pair; with r ∋ 0 it is resolved against the certified cusps.
struct BallRoot {
  Box<4> unique;
  Box<4> tight;
};

/// A node: two joint points with one singular image, in canonical order (first has the
/// smaller θ2), reduced to [−π, π).
struct NodeRecord {
  Box<2> first;
  Box<2> second;
  Box<2> workspace;
  Box<4> ball;  // the tight box it was proved in: ball coordinates (m2, m3, r, φ), or
                // pair coordinates (θ2, θ3 of both points) when proved_by_pair
  bool proved_by_pair = false;  // far from the diagonal, by system (3)
};

enum class Undecided : int {
  AtPrecision = 0,   // narrower than the precision without a conclusion, and the attack
                     // below it gave up: the undecided part grew as it was cut, or passed
                     // its budget (deep_attack.hpp; the continuation searches: Bifurcation)
  Degenerate = 1,    // a root was certified but its nature (cusp? node?) is undecided
  Boundary = 2,      // a certified root on the border of J or of a band
  Bifurcation = 3,   // for some parameter of the box a root may be singular or on the
                     // border of J here: the count may change (cusp_continuation.hpp)
  InternalMotion = 4,  // a root on or near an internal-motion line that is not proved to
                       // lie on it, or a band around a possible line that was set aside
                       // unsearched (internal_motion.hpp)
  AtFloor = 5,       // reached the floor ([search] floor) without a conclusion: a root the
                     // arithmetic cannot isolate (singular, or roots closer than the floor)
  RootMotion = 6,    // over a parameter box, narrower than the motion of a root as the
                     // parameters vary: no box this small holds it for every robot
                     // (newton_branch.hpp)
};

template <int N>
struct UndecidedBox {
  Box<N> box;
  Undecided why = Undecided::AtPrecision;
};

}  // namespace thom
