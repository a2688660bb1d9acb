// f = (ρ², z), Df, σ and ∇σ of a kinematic map over a joint box, from one harmonic table.
#pragma once

#include "arith/box.hpp"
#include "model/kinematic_map.hpp"
#include "trig/trig_bundle.hpp"

namespace thom {

class MapReadings {
 public:
  explicit MapReadings(const KinematicMap& map);

  struct Reading {
    IVector<2> f;
    IMatrix<2> df;
    Interval sigma;
    IVector<2> dsigma;
  };
  /// All quantities over the joint box θ; with `deviation`, for the parameters of a
  /// sub-box of the map's box only.
  Reading read(const Box<2>& theta, const Deviations* deviation = nullptr) const;
  /// Only σ, and f where it is needed: when σ may vanish on θ, or always with
  /// `always_image` (the cheap pruning tests of the node search and the singular-set
  /// cover). Otherwise f is left as it was.
  void sigma_and_image(const Box<2>& theta, Interval& sigma, IVector<2>& f,
                       const Deviations* deviation = nullptr, bool always_image = false) const;
  /// The deviations of a sub-box of the map's parameter box.
  Deviations deviations(const Parameters& sub) const { return deviations_of(params_, sub.values()); }
  /// θ may meet an internal-motion line, where det Df = p_x·σ vanishes and σ need not.
  bool may_meet_line(const Box<2>& theta) const;

 private:
  enum Poly { kRho2, kZ, kDf11, kDf12, kDf21, kDf22, kSigma, kDs2, kDs3 };
  TrigBundle all_;
  TrigBundle cheap_;  // σ, ρ², z, Df
  TrigBundle axis_offset_;  // p_x, when det Df = p_x·σ
  bool sigma_is_det_;  // σ = det Df (else σ = G, det Df = p_x·G)
  ParamBox params_;
  /// σ, narrowed by det Df from the entries of Df when σ = det Df (`df(i)` gives
  /// Df11, Df12, Df21, Df22 for i = 0..3; only then are they read).
  template <class Df>
  Interval narrowed_sigma(const Interval& sigma, Df df) const;
};

}  // namespace thom
