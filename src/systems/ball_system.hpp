// The ball system (src/DESIGN.md §Ball system). A pair of joint points is written
//   x± = m ± √r·u,  u = (cos φ, sin φ),
// and Σg = (g(x+) + g(x−))/2, Δg = (g(x+) − g(x−))/(2√r). Then
//   B(m, r, φ) = (Δf1, Δf2, Σσ, Δσ) = 0
// has the nodes as roots with r > 0 and the cusps as roots with r = 0; it is analytic in
// r (also for r < 0, where pairs are complex) and regular at both.
#pragma once

#include "model/kinematic_map.hpp"
#include "newton/square_system.hpp"
#include "trig/trig_bundle.hpp"

namespace thom {

/// Ball coordinates, in this order.
enum BallVar { kM2 = 0, kM3 = 1, kR = 2, kPhi = 3 };

class BallSystem final : public SquareSystem<4> {
 public:
  explicit BallSystem(const KinematicMap& map);

  IVector<4> value(const Box<4>& box) const override;
  IMatrix<4> jacobian(const Box<4>& box) const override;
  /// Either output may be null. With `deviation`, for the parameters of a sub-box of the
  /// map's box only (see CuspSystem::OnSubBox).
  void evaluate(const Box<4>& box, IVector<4>* value, IMatrix<4>* jac, const Deviations* deviation = nullptr) const;

  /// The same system for a sub-box of the parameters. Valid while this system lives.
  class OnSubBox final : public SquareSystem<4> {
   public:
    OnSubBox(const BallSystem& whole, const Parameters& sub)
        : whole_(whole), deviation_(deviations_of(whole.params_, sub.values())) {}
    IVector<4> value(const Box<4>& box) const override;
    IMatrix<4> jacobian(const Box<4>& box) const override;
    void evaluate(const Box<4>& box, IVector<4>* value, IMatrix<4>* jac) const {
      whole_.evaluate(box, value, jac, &deviation_);
    }

   private:
    const BallSystem& whole_;
    Deviations deviation_;
  };

 private:
  TrigBundle bundle_;  // f1, f2, σ
  ParamBox params_;
};

/// The two joint boxes x+ and x− of all real pairs (r ≥ 0) of a ball box; false when
/// the box has no r ≥ 0.
bool pair_points(const Box<4>& ball, Box<2>& plus, Box<2>& minus);

}  // namespace thom
