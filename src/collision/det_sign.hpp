// The sign of det Df over a joint box (θ2, θ3): +1 or −1 when it is proved constant on
// the whole box, 0 when the box may meet the singular set {det Df = 0} (internal-motion
// lines included: when det Df = p_x·σ factors, both factors are read).
#pragma once

#include "arith/box.hpp"
#include "model/kinematic_map.hpp"
#include "trig/trig_bundle.hpp"

namespace thom {

class DetSign {
 public:
  explicit DetSign(const KinematicMap& map);
  /// An enclosure of det Df over the box, for every parameter of the map's box.
  Interval det(const Box<2>& theta) const;
  int sign(const Box<2>& theta) const {
    const Interval d = det(theta);
    return certainly_positive(d) ? 1 : certainly_negative(d) ? -1 : 0;
  }

 private:
  TrigBundle bundle_;  // σ, Df (4), and p_x when det Df = p_x·σ
  bool factors_;
};

}  // namespace thom
