// The joint box J the user asks about, with its internal-motion bands, and where a
// box of the torus (any lift, angles modulo 2π) lies with respect to them.
#pragma once

#include <vector>

#include "arith/box.hpp"

namespace thom {

enum class Where { Inside, Outside, Straddles };

class JointDomain {
 public:
  /// bands: θ3-intervals of the internal-motion bands (each spans every θ2).
  JointDomain(const Interval& theta2, const Interval& theta3, std::vector<Interval> bands);

  const Interval& theta(int i) const { return i == 0 ? theta2_ : theta3_; }
  Box<2> box() const { return Box<2>(theta2_, theta3_); }
  const std::vector<Interval>& bands() const { return bands_; }

  /// Every point of b is in J (Inside), none is (Outside), or undecided.
  Where locate(const Box<2>& b) const;
  /// Every point of b is in one band, none is in any band, or undecided.
  Where locate_band(const Box<2>& b) const;
  /// b may hold a point of the border of J (angles modulo 2π; an angle that covers the
  /// circle has no border). A continuation settles such a box only by proving it holds
  /// no root: a root there may leave J (src/DESIGN.md §Continuation, "J with a border").
  bool meets_border(const Box<2>& b) const;

  /// J minus the bands, as boxes (the cusp search domain).
  std::vector<Box<2>> outside_bands() const;

  /// b translated by multiples of 2π so that its midpoint lies in [−π, π).
  static Box<2> reduce(const Box<2>& b);

 private:
  Interval theta2_, theta3_;
  std::vector<Interval> bands_;
  bool border_[2];  // θ2, θ3 do not cover the circle (decided once: every continuation box asks)
};

/// Where the points of x lie relative to the set a + 2πZ.
Where locate_mod_2pi(const Interval& x, const Interval& a);

/// θ covers the whole circle: J has no border in this angle.
bool covers_circle(const Interval& theta);

}  // namespace thom
