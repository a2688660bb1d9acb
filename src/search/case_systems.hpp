// The systems every search of one parameter box reads, built once per case or cell.
#pragma once

#include <memory>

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
  BallSystem ball;
  MapReadings readings;
  /// Built on first use: the costliest of the systems to build (its polynomials hold
  /// second derivatives), and of a sub-box whose boxes all belong to the node searches it
  /// is read only once one of them is regular (the line tests). Values do not depend on
  /// when it is built.
  const CuspSystem& cusp() const;

 private:
  mutable std::unique_ptr<CuspSystem> cusp_;
};

/// Everything the searches read for one parameter box, built once.
struct CaseSystems : ParameterSystems {
  CaseSystems(const Parameters& params, int cover_depth);

  PairSystem pair;
  SingularCover cover;  // of {σ = 0}, for the node searches (empty when they do not run)
};

}  // namespace thom
