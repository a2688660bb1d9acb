// System (3) of the paper on a pair of joint points (a, b):
//   f(a) − f(b) = 0,  σ(a) = 0,  σ(b) = 0.
// Singular on the diagonal a = b but regular at a node pair: thom searches the pairs far
// from the diagonal with it (the ball system takes the pairs near it), and uses it to
// prove that two certified node boxes (from different lifts of the torus) are one node.
// src/DESIGN.md §Pair system.
#pragma once

#include <optional>

#include "newton/square_system.hpp"
#include "systems/map_readings.hpp"

namespace thom {

class PairSystem final : public SquareSystem<4> {
 public:
  explicit PairSystem(const MapReadings& map) : map_(map) {}
  /// The same system for a sub-box of the parameters (the map's deviations of it).
  PairSystem(const MapReadings& map, const Deviations& deviation) : map_(map), deviation_(deviation) {}
  IVector<4> value(const Box<4>& box) const override;
  IMatrix<4> jacobian(const Box<4>& box) const override;
  /// Value and Jacobian from one reading of each point box (either may be null).
  void evaluate(const Box<4>& box, IVector<4>* value, IMatrix<4>* jac) const;

  static Box<4> join(const Box<2>& a, const Box<2>& b) { return Box<4>(a(0), a(1), b(0), b(1)); }

 private:
  const MapReadings& map_;
  std::optional<Deviations> deviation_;
};

}  // namespace thom
