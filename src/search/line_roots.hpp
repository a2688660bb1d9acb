// Roots that lie on an internal-motion line. When det Df = p_x(θ3)·σ factors, the
// searches run through the lines {p_x = 0} (internal_motion.hpp), and two kinds of
// certified roots may sit on a line without being cusps or nodes:
//  - the cusp system H = Df·w (w = ∇σ rotated): on a line the column ∂f/∂θ2 = p_x·v
//    vanishes, so H = (∂f/∂θ3)·∂σ/∂θ2 there, and H has isolated roots where ∂σ/∂θ2 = 0;
//  - the ball and pair systems: two points of one line where σ = 0 (the curve {σ = 0}
//    crosses the line twice) have one image, the line's single workspace point.
// Each proof below shows, for every parameter of the box, a root of that kind inside a
// box where the system's root is unique — so the unique root is that one: on the line.
// A cusp root is then proved off the lines (p_x ≠ 0 on its box), proved on one, or
// reported (Undecided::InternalMotion); a pair root is a node unless its two points may
// lie on one line, and then it is proved so or reported. (A node may have one point on
// a line, where the line crosses {σ = 0}: its points are distinct singular points with
// one image; only the pairs inside one line are degenerate.) src/DESIGN.md
// §Internal motion.
#pragma once

#include <optional>

#include "arith/box.hpp"
#include "systems/cusp_system.hpp"

namespace thom {

// Each function takes the cusp system of a parameter box, or of a sub-box of it
// (CuspSystem::OnSubBox): both read p_x, σ and their derivatives over joint boxes.

/// p_x ≠ 0 on θ3 for every parameter (always true when det Df does not factor).
template <class System>
bool off_lines(const System& sys, const Interval& theta3);

/// The points of a and b may lie on one line: both boxes meet a line, at θ3 values that
/// may coincide (modulo 2π).
template <class System>
bool may_share_a_line(const System& sys, const Box<2>& a, const Box<2>& b);

/// An enclosure of the single line in θ3 (one zero of p_x there, for every parameter),
/// proved by interval Newton; nothing when not proved.
template <class System>
std::optional<Interval> line_in(const System& sys, const Interval& theta3);

/// σ ≠ 0 at every point of the box on a line (for every parameter): {σ = 0} does not
/// meet the lines there.
template <class System>
bool sigma_off_lines(const System& sys, const Box<2>& x);

/// The cusp system's root in `unique` (a box where it is unique) lies on a line.
template <class System>
bool cusp_root_on_line(const System& sys, const Box<2>& unique);

/// Two points of one line with σ = 0: (a2, line) ∈ a and (b2, line) ∈ b.
struct LinePair {
  Interval line, a2, b2;
};
/// Proves, for every parameter, a pair of points of one line in a × b where σ = 0.
template <class System>
std::optional<LinePair> pair_on_line(const System& sys, const Box<2>& a, const Box<2>& b);

/// The root of system (3) in `unique` (pair coordinates: θ2, θ3 of a, then of b), or of
/// the ball system in `unique` (ball coordinates), is such a pair of one line.
template <class System>
bool pair_root_on_line(const System& sys, const Box<4>& unique);
template <class System>
bool ball_root_on_line(const System& sys, const Box<4>& unique);

/// Where a and b may share a line, the roots there whose two points lie on it stay on
/// it (for node counts by continuation): σ_θ2 ≠ 0 at both points (the two zeros of σ
/// along the line persist) and ∂p_x/∂θ3 ≠ 0 (so does the line).
template <class System>
bool line_pairs_stay(const System& sys, const Box<2>& a, const Box<2>& b);

}  // namespace thom
