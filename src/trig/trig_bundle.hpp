// Several trigonometric polynomials compiled over one wave set, so that a box costs one
// harmonic table however many polynomials are read from it.
#pragma once

#include <vector>

#include "arith/interval.hpp"
#include "trig/harmonics.hpp"
#include "trig/trig_poly.hpp"

namespace thom {

class TrigBundle {
 public:
  struct Entry {
    int wave;    // index into waves()
    Interval a;  // coefficient of cos
    Interval b;  // coefficient of sin
  };

  TrigBundle() = default;
  explicit TrigBundle(const std::vector<TrigPoly>& polys);

  int size() const { return static_cast<int>(entries_.size()); }
  const WaveSet& waves() const { return waves_; }
  const std::vector<Entry>& entries(int poly) const { return entries_[poly]; }

  /// Value of polynomial `poly` from a harmonic table of waves().
  Interval value(int poly, const Harmonics& h) const;

 private:
  WaveSet waves_;
  std::vector<std::vector<Entry>> entries_;
};

}  // namespace thom
