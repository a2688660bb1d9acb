// Minibex export (the input language of Ibex's ibexsolve) of the two square systems thom
// solves, so that a user can cross-check thom with Ibex:
//   - the cusp system (src/DESIGN.md §Cusp system, paper eq. 2): Df·w = 0,
//     w = (−∂σ/∂θ3, ∂σ/∂θ2), over the joint box J of the config;
//   - the ball system (src/DESIGN.md §Ball system): (Δf1, Δf2, Σσ, Δσ) = 0 in
//     (m2, m3, r, φ) over BallDomain.
// The expressions follow the kinematic chain of model/kinematic_map.cpp, with the
// manipulator parameters as Minibex constants (intervals when they are not doubles).
#pragma once

#include <string>
#include <vector>

#include "io/job_config.hpp"

namespace thom {

std::string minibex_cusp_system(const JobConfig& config);
std::string minibex_ball_system(const JobConfig& config);

/// Writes DIR/<config stem>_cusp.mbx and DIR/<config stem>_ball.mbx (DIR is created)
/// and returns their paths. Throws FileError when they cannot be written.
std::vector<std::string> export_minibex(const JobConfig& config, const std::string& dir);

}  // namespace thom
