// The systems every search of one parameter box reads, built once per case or cell.
#pragma once

#include "model/kinematic_map.hpp"
#include "search/singular_cover.hpp"
#include "systems/ball_system.hpp"
#include "systems/cusp_system.hpp"
#include "systems/map_readings.hpp"
#include "systems/pair_system.hpp"

namespace thom {

/// The systems of one parameter box that every search reads; alone, they are the
/// systems of a continuation box's parameter sub-box (sub_cell.hpp).
struct ParameterSystems {
  explicit ParameterSystems(const Parameters& params);
  ParameterSystems(const ParameterSystems&) = delete;  // the systems refer to `map`
  ParameterSystems& operator=(const ParameterSystems&) = delete;

  KinematicMap map;
  CuspSystem cusp;
  BallSystem ball;
  MapReadings readings;
};

/// Everything the searches read for one parameter box, built once.
struct CaseSystems : ParameterSystems {
  CaseSystems(const Parameters& params, int cover_depth);

  PairSystem pair;
  SingularCover cover;  // of {σ = 0}, for the node searches (empty when they do not run)
};

}  // namespace thom
