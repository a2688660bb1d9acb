// Cusp boxes that hold for every robot of a parameter box, where continuation has proved
// the count but its boxes are those of the centre robot (src/DESIGN.md §Continuation,
// "Boxes for every robot"). Each centre cusp is inflated (interval Newton over the whole
// parameter box, ε-inflation) into a box U that holds exactly one root of the cusp system
// for every robot; that root is a cusp of every robot when U passes the checks of
// CuspProblem::certify (w ≠ 0, Df ≠ 0, off the lines and the bands). With the U pairwise
// disjoint and inside J, every robot has a cusp in each U, so at least as many as the
// centre; continuation says exactly as many: the U hold all of them, one each.
#pragma once

#include <optional>
#include <vector>

#include "search/joint_domain.hpp"
#include "search/records.hpp"
#include "search/settings.hpp"
#include "systems/cusp_system.hpp"

namespace thom {

/// `box_system`: the cusp system over the whole parameter box; `centre`: the centre's
/// cusps. The boxes for every robot, or nothing when one of the centre's cusps cannot be
/// so enclosed.
std::optional<std::vector<CuspRecord>> cusps_for_every_robot(const CuspSystem& box_system, const JointDomain& domain,
                                                             const SearchSettings& settings,
                                                             const std::vector<CuspRecord>& centre);

}  // namespace thom
