// Internal motion: the tip on joint axis 2, p_x(θ3) = p_y(θ3) = 0 (ALGORITHM.md §2).
// Each such θ3 is a whole line of joint space mapped to one workspace point; no square
// system has isolated roots there, so the line is enclosed in one thin band and the
// searches run outside it.
#pragma once

#include <vector>

#include "model/kinematic_map.hpp"

namespace thom {

struct InternalMotion {
  std::vector<Interval> lines;  // θ3-enclosures of the lines (for every parameter)
  std::vector<Interval> bands;  // θ3-intervals of the bands around them
};

/// Lines with θ3 in `theta3`; each band is its line widened to at least `band_width`.
InternalMotion find_internal_motion(const KinematicMap& map, const Interval& theta3,
                                    double band_width);

}  // namespace thom
