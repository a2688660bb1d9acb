// The systems every search of one parameter box reads, built once per case or cell.
#pragma once

#include "model/kinematic_map.hpp"
#include "search/singular_cover.hpp"
#include "systems/ball_system.hpp"
#include "systems/cusp_system.hpp"
#include "systems/map_readings.hpp"
#include "systems/pair_system.hpp"

namespace thom {

/// Everything the searches read for one parameter box, built once.
struct CaseSystems {
  CaseSystems(const Parameters& params, int cover_depth);
  CaseSystems(const CaseSystems&) = delete;
  CaseSystems& operator=(const CaseSystems&) = delete;

  KinematicMap map;
  CuspSystem cusp;
  BallSystem ball;
  MapReadings readings;
  PairSystem pair;
  SingularCover cover;  // of {σ = 0}, for the node searches (empty when they do not run)
};

}  // namespace thom
