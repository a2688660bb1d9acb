// Internal motion: the tip on joint axis 2, p_x(θ3) = p_y(θ3) = 0 (src/DESIGN.md §Internal motion).
// Each such θ3 is a whole line of joint space mapped to one workspace point; det Df and
// the cusp system vanish all along it.
//
// When p_y ≡ 0 (r3 = β3 = 0) det Df = p_x·σ factors and the searches use σ: they run
// through the lines, and a root found on a line is proved to lie on it (line_roots.hpp)
// or reported. Nothing is set aside: each band is its line's enclosure — provided p_x
// crosses zero at every line for every robot (`proved`) or the parameters are wide. Otherwise (a line is an
// accident of the parameters, or a double line, or missing for some robots) the bands
// are set aside unsearched and reported as undecided (Undecided::InternalMotion), so no
// count is claimed.
#pragma once

#include <cstdint>
#include <vector>

#include "model/kinematic_map.hpp"

namespace thom {

struct InternalMotion {
  std::vector<Interval> lines;  // θ3-enclosures of the lines (for every parameter)
  std::vector<Interval> bands;  // θ3-intervals of the bands around them
  bool set_aside = false;       // the bands are left out of the searches (and reported):
                                // det Df does not factor, or some line is not proved
  /// Per line: 1 when it is proved that every robot of the parameter box has a line in
  /// it (det Df factors and p_x changes sign strictly across the enclosure for every
  /// parameter: a zero by the intermediate value theorem, and p_y ≡ 0), else 0.
  std::vector<std::int8_t> proved;
  /// Every robot of the box has internal motion.
  bool everywhere() const {
    for (const std::int8_t p : proved)
      if (p) return true;
    return false;
  }
  /// Some robots of the box may have internal motion, not provably all: a sweep cell may
  /// straddle its onset (a boundary whatever its counts).
  bool may_straddle() const { return !lines.empty() && !everywhere(); }
};

/// Some robot of the box is at the onset of internal motion, exactly: r3 = β3 = 0 (so
/// p_y ≡ 0) and d3 = d4, where p_x = d4·(1 + cos θ3) only touches zero — the two lines
/// θ3 = ±arccos(−d3/d4) of d4 > d3 merge into one double line at θ3 = π, and robots with
/// d4 < d3 have none. A box that holds such a robot and others holds robots with 0, 1
/// and 2 lines, or 1 and 2: no class holds for all of it (src/DESIGN.md §Internal motion).
bool reaches_the_onset(const Parameters& p);

/// Lines with θ3 in `theta3`. When det Df factors, each band is its line; otherwise it
/// is the line widened to at least `band_width`, and set aside. With
/// `set_aside_unproved` a factoring manipulator with a line not proved (`proved`) has
/// its bands set aside too: for a point manipulator that is a double line (the onset),
/// which no search can run through. Over a box with wide parameters the continuation
/// runs through such lines instead and reports where a root may turn singular
/// (src/DESIGN.md §Internal motion).
InternalMotion find_internal_motion(const KinematicMap& map, const Interval& theta3,
                                    double band_width, bool set_aside_unproved = true);

}  // namespace thom
