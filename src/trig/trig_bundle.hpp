// Several trigonometric polynomials compiled over one wave set, so that a box costs one
// harmonic table however many polynomials are read from it. Each polynomial is stored in
// layers by parameter: value = S_0 + Σ_i δ_i S_i + S_e, every S a sum over the waves with
// interval coefficients (one layer only for a point manipulator).
//
// Compiling also folds negligible terms: harmonics that cancel exactly in the algebra
// survive outward rounding as coefficients like [−1e-16, 1e-16]; such a term is bounded
// by |a| + |b| everywhere, so it becomes part of a constant error and its wave is not
// evaluated. This makes the compiled polynomial an enclosure of the exact one (its
// derivatives must be taken before compiling, which is how thom builds every system).
#pragma once

#include <vector>

#include "arith/interval.hpp"
#include "trig/harmonics.hpp"
#include "trig/trig_poly.hpp"

namespace thom {

/// A sub-box of the parameters as its deviations from the centre of the box the
/// polynomials were built on (the factors of their deviation layers).
using Deviations = std::array<Interval, kParamCount>;
/// The deviations of `sub` (inside `box`) from the centre of `box`.
Deviations deviations_of(const ParamBox& box, const std::array<Interval, kParamCount>& sub);

class TrigBundle {
 public:
  struct Entry {
    int wave;    // index into waves()
    Interval a;  // coefficient of cos
    Interval b;  // coefficient of sin
  };
  struct Layer {
    Interval factor;  // 1, or the deviation range δ_i of parameter i
    int parameter = -1;  // i for a deviation layer
    std::vector<Entry> entries;
  };

  TrigBundle() = default;
  explicit TrigBundle(const std::vector<TrigPoly>& polys);

  int size() const { return static_cast<int>(layers_.size()); }
  const WaveSet& waves() const { return waves_; }
  const std::vector<Layer>& layers(int poly) const { return layers_[poly]; }

  /// Value of polynomial `poly` from a harmonic table of waves().
  Interval value(int poly, const Harmonics& h) const;
  /// The same over a sub-box of the parameters, given by its deviations from the centre
  /// (no rebuild: the deviation layers are linear in δ; the remainder layer, bounded
  /// over the whole box, still holds).
  Interval value(int poly, const Harmonics& h, const Deviations& deviation) const;
  /// The factor of a layer: its own (the whole box), or the sub-box's deviation.
  static Interval factor(const Layer& l, const Deviations* deviation) {
    return deviation && l.parameter >= 0 ? (*deviation)[l.parameter] : l.factor;
  }

 private:
  WaveSet waves_;
  std::vector<std::vector<Layer>> layers_;
};

}  // namespace thom
