// The cheap test both node searches apply to the two joint boxes of a candidate pair:
// each must meet the singular set, and their singular parts must have overlapping
// images. The covering answers for large boxes; small boxes are evaluated directly.
// src/DESIGN.md §Singular-set cover.
#pragma once

#include "arith/box.hpp"
#include "search/singular_cover.hpp"
#include "systems/map_readings.hpp"

namespace thom {

/// True when no node pair (a, b) with a ∈ A, b ∈ B can exist (for the parameters of a
/// sub-box only, with its `deviation`; the cover is the whole box's).
bool pair_excluded(const SingularCover& cover, const MapReadings& map, const Box<2>& a, const Box<2>& b,
                   const Deviations* deviation = nullptr);

}  // namespace thom
