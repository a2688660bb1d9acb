// cos(k·θ) and sin(k·θ) for every wave of a set, over a box of (θ2, θ3): the values at
// the centre come from one guaranteed sincos per variable and exact complex powers;
// the box is then covered by rotating them by the radius |k2| ρ2 + |k3| ρ3.
#pragma once

#include <vector>

#include "arith/interval.hpp"
#include "trig/rotation.hpp"
#include "trig/trig_poly.hpp"
#include "trig/wave.hpp"

namespace thom {

class WaveSet {
 public:
  WaveSet() = default;
  /// The union of the waves of the given polynomials (always including k = 0).
  explicit WaveSet(const std::vector<const TrigPoly*>& polys);

  const std::vector<Wave>& waves() const { return waves_; }
  int size() const { return static_cast<int>(waves_.size()); }
  /// Index of a normalised wave of the set.
  int index_of(Wave k) const;
  int max_k2() const { return max_k2_; }
  int max_k3() const { return max_k3_; }

 private:
  std::vector<Wave> waves_;  // sorted
  int max_k2_ = 0;
  int max_k3_ = 0;
};

struct Harmonics {
  std::vector<UnitPair> at;  // at[i] = (cos, sin) of waves()[i]·θ
};

/// Fills h for the box theta2 × theta3.
void evaluate_harmonics(const WaveSet& set, const Interval& theta2, const Interval& theta3,
                        Harmonics& h);

}  // namespace thom
