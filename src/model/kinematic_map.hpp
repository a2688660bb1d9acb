// The kinematic map f = (ρ², z) of a 3R manipulator on (θ2, θ3), with the derivatives
// the searches need, all as exact trigonometric polynomials (src/DESIGN.md §Model,
// §Singular set).
#pragma once

#include <array>

#include <memory>

#include "model/parameters.hpp"
#include "trig/trig_poly.hpp"

namespace thom {

using TrigVec3 = std::array<TrigPoly, 3>;

class KinematicMap {
 public:
  explicit KinematicMap(const Parameters& p);

  const Parameters& parameters() const { return params_; }
  /// The parameter box as the polynomials' coefficients see it.
  const ParamBox& param_box() const { return *box_; }

  /// Tip position P(θ) with θ1 = 0.
  const TrigVec3& tip() const { return tip_; }
  /// f_i: f(0) = ρ² = x² + y², f(1) = z.
  const TrigPoly& f(int i) const { return f_[i]; }
  /// ∂f_i/∂θ_j (j = 0 for θ2, 1 for θ3).
  const TrigPoly& df(int i, int j) const { return df_[i][j]; }
  /// det Df.
  const TrigPoly& det() const { return det_; }

  /// The tip in the frame of joint 2 is (p_x(θ3), p_y(θ3), ·); the tip is on joint axis 2
  /// (internal motion) exactly where both vanish.
  const TrigPoly& axis2_offset(int i) const { return axis2_[i]; }

  /// When p_y ≡ 0 (r3 = β3 = 0) the determinant factors as det Df = p_x(θ3) · G(θ), and
  /// outside the internal-motion lines (p_x = 0) the singular set is {G = 0}.
  bool det_factors() const { return det_factors_; }

  /// σ, the function whose zero set is the singular set outside the internal-motion
  /// lines: G when the determinant factors, det Df otherwise.
  const TrigPoly& sigma() const { return sigma_; }
  /// ∂σ/∂θ_j.
  const TrigPoly& dsigma(int j) const { return dsigma_[j]; }

 private:
  Parameters params_;
  std::shared_ptr<const ParamBox> box_;
  TrigVec3 tip_;
  std::array<TrigPoly, 2> f_;
  std::array<std::array<TrigPoly, 2>, 2> df_;
  TrigPoly det_;
  std::array<TrigPoly, 2> axis2_;
  bool det_factors_ = false;
  TrigPoly sigma_;
  std::array<TrigPoly, 2> dsigma_;
};

}  // namespace thom
