// What a search is asked to do: the joint box, precisions and solver choices.
#pragma once

#include <cstdint>
#include <memory>

#include "arith/interval.hpp"
#include "newton/interval_newton.hpp"

namespace thom {

struct CollisionSpec;

struct SearchSettings {
  Interval theta2{-3.1415, 3.1415};  // the joint box J
  Interval theta3{-3.1415, 3.1415};
  double cusp_precision = 1e-4;   // boxes narrower than this may be left undecided: they
  double node_precision = 2.5e-10;  // are attacked alone down to the floor (deep_attack.hpp)
  double floor = 1e-12;           // below this (or a search's precision, if smaller) no box
                                  // is cut further
  double band_width = 0.0;        // width of each internal-motion band; 0: cusp_precision
  NewtonOperator newton = NewtonOperator::HansenSengupta;
  int cusp_split = 4;             // work items per axis of each cusp domain box
  int node_split_m = 8;           // work items per m axis of the ball domain
  int node_split_r = 1;
  int node_split_phi = 2;
  int pair_split = 4;
  int cover_depth = 9;            // singular-set covering with leaves of side 2π/2^depth
  bool search_cusps = true;
  bool search_nodes = true;
  // Set: the continuation searches of a box whose robots all have the θ2 mirror
  // (model/mirror.hpp) search half of their domains (src/DESIGN.md §Continuation).
  bool mirror = true;
  std::shared_ptr<const CollisionSpec> collision;  // set: also pave joint space for collisions
  // A cell of a sweep whose robots may have internal motion, not all provably, is never
  // proved (it may straddle the onset: a boundary); set: its searches are not run.
  bool skip_straddling = false;
  // A sweep cell is proved only if no box is left undecided; set: its search stops at
  // the first undecided box, and the cell is reported given up (nothing of it is kept:
  // which box came first depends on how the work was cut). src/DESIGN.md §Work items.
  bool give_up_unproved = false;
  // A single parameter box (no sweep to refine it): each continuation item stops at its
  // first undecided box, and the report holds one undecided box (reason 3, over the
  // item's whole domain) in place of all of them, the same for any cut of the work. Where
  // a count may change, the full list grows as (width / precision)^k and took minutes at
  // cusp precision 1e-4; it is not what a user reads. src/DESIGN.md §Continuation.
  bool give_up_continuation = false;
  // > 0: a sweep cell whose searches need more boxes than this is given up too (a bound
  // on the cost of a hard cell, which refinement then splits). Whether the searches of a
  // cell need more is fixed by the cell alone (the box count of a full search does not
  // depend on how the work was cut), so the verdict is the same for any number of ranks.
  std::uint64_t give_up_after_boxes = 0;
  // Set (CaseAnalysis): the systems are over a wide parameter box and searched as such (no
  // continuation): a box narrower than its root's motion is left undecided, not cut
  // (Undecided::RootMotion): cut down to the precision, it would only multiply.
  bool over_parameter_box = false;

  double band() const { return band_width > 0.0 ? band_width : cusp_precision; }
  /// The floor of a search of this precision.
  double floor_below(double precision) const { return floor < precision ? floor : precision; }
};

}  // namespace thom
