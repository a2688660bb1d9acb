// The oracle's independent count of the cusps and nodes of one point manipulator in a
// joint box J, by a method unrelated to interval analysis:
//  1. trace the singular curves S (singular_curves.hpp);
//  2. cusps: along S the image tangent Df·w reverses exactly at a cusp (Df·w = (n·w)·g
//     on S, with n·w changing sign), so every segment whose ends have
//     (Df·w)(a)·(Df·w)(b) < 0 is a candidate, polished by MPFR Newton on Df·w = 0 and
//     kept when w ≠ 0 and Df ≠ 0 there;
//  3. nodes: the chords f(a)f(b) of the image curves f(S) are intersected pairwise
//     (bucketed), skipping pairs that are neighbours on S, and every crossing is
//     polished by MPFR Newton on system (3) and kept when its two points are distinct;
//  4. internal motion (the tip on joint axis 2: a whole line θ3 = const maps to one
//     point) is found from the joint-2 frame and its lines are left out, as in the paper.
//     When r3 = β3 = 0 (the generic way to have internal motion) det Df = p_x·G with the
//     lines {p_x = 0} as a factor, and steps 1–3 run on {G = 0} instead of S: the curves
//     (with the lines taken out exactly, not by a margin), the reversals of Df·w_G along
//     them (Df·w = p_x·Df·w_G on G = 0: w_G does not reverse where a curve crosses a
//     line), the reduced cusp and node systems (newton.hpp). Only the polished roots ON
//     a line (closer than 1e-20; those are the lines' own points, polished to ~1e-70)
//     are left out — cusps on a line, and node pairs of two points of one line — so
//     cusps and nodes arbitrarily close to a line are counted. Lines
//     of any other design (r3 or β3 ≠ 0, non-generic) keep the old treatment: segments
//     of S within 3 grid steps of a line, and roots within 1e-6 of one, are left out.
// Roots are deduplicated on the torus and restricted to J (both points, for a node).
// Limits: a reversal is seen per segment, so two cusps on one segment (closer than a
// grid step along the curve) cancel; near a line they are found down to ~1e-11 from it
// when a grid line parts them (the pairs that meet on a line do so at θ2 ∈ {0, π},
// grid lines for even grids). At d3 = ±d4 exactly (a line where p_x only touches 0) the
// curves' images are tangent at the line's image and those chord crossings stay
// unresolved node candidates (counted as such); the cusps are unaffected.
#pragma once

#include <string>
#include <vector>

#include "design.hpp"
#include "newton.hpp"

namespace reference {

struct JointBox {
  std::string lo2 = "-3.1415", hi2 = "3.1415", lo3 = "-3.1415", hi3 = "3.1415";
  bool contains(const JointPoint& t) const;  // t reduced to [−π, π)
};

struct CensusOptions {
  int grid = 512;
  JointBox joints;
};

struct CuspRoot {
  JointPoint theta;   // reduced to [−π, π)
  Vec2<Real> image;   // (ρ², z)
};

struct NodeRoot {
  JointPoint first, second;  // reduced; first has the smaller θ2
  Vec2<Real> image;
};

struct Census {
  std::vector<Real> internal_motion;  // θ3 of the lines, in [−π, π)
  bool factored = false;              // internal motion with det = p_x·G: {G = 0} traced
  std::vector<CuspRoot> cusps;        // sorted by θ2, then θ3
  std::vector<NodeRoot> nodes;        // sorted by the first point
  int cusp_candidates = 0;            // segments where Df·w (Df·w_G) reverses
  int critical_points = 0;            // candidates that polished to w (w_G) = 0 or Df = 0
  int unresolved_cusp_candidates = 0; // Newton did not converge near the candidate (or,
                                      // factored, converged onto a line)
  int node_candidates = 0;            // chord crossings
  int diagonal_candidates = 0;        // polished to (or towards) a = b: no node
  int unresolved_node_candidates = 0;
};

Census take_census(const Design& design, const CensusOptions& options = {});

/// θ3 of the internal-motion lines: p_x(θ3) = p_y(θ3) = 0 in the joint-2 frame (where
/// p_x changes sign, and where it touches 0, as at d3 = d4 for r3 = β3 = 0).
std::vector<Real> internal_motion_lines(const DesignValues<Real>& p);

/// The cusp and node of the oracle nearest (torus max-norm) to a given point or pair.
double distance(const JointPoint& a, const JointPoint& b);
double pair_distance(const NodeRoot& n, const JointPoint& a, const JointPoint& b);

}  // namespace reference
