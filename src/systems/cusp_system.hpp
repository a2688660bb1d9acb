// The cusp system (paper eq. 2): Df(θ)·w(θ) = 0 with w = (−∂σ/∂θ3, ∂σ/∂θ2), i.e. the
// kernel of Df is tangent to the singular set {σ = 0}. Its roots with w ≠ 0 and
// Df ≠ 0 are exactly the cusps (in joint space); where w = 0 it has other roots.
// src/DESIGN.md §Cusp system.
#pragma once

#include "model/kinematic_map.hpp"
#include "newton/square_system.hpp"
#include "trig/trig_bundle.hpp"

namespace thom {

class CuspSystem final : public SquareSystem<2> {
 public:
  explicit CuspSystem(const KinematicMap& map);

  IVector<2> value(const Box<2>& box) const override;
  IMatrix<2> jacobian(const Box<2>& box) const override;

  /// Everything the cusp search reads on one box, from one harmonic table.
  struct Reading {
    IVector<2> F;      // Df·w
    Interval sigma;    // σ
    IVector<2> w;      // (−σ_θ3, σ_θ2)
    IMatrix<2> df;     // Df
    IVector<2> image;  // f = (ρ², z)
  };
  Reading read(const Box<2>& box) const;

  /// What places roots relative to the internal-motion lines (line_roots.hpp), only
  /// when det Df = p_x·σ factors (else zero): read apart, it is rarely needed.
  struct LineReading {
    Interval px;   // p_x(θ3): the internal-motion lines are its zeros
    Interval dpx;  // ∂p_x/∂θ3
    Interval dw2;  // ∂w2/∂θ2 = ∂²σ/∂θ2²
  };
  LineReading read_lines(const Box<2>& box) const;

  /// f = (ρ², z) over a box.
  IVector<2> image(const Box<2>& box) const;

  /// det Df = p_x(θ3)·σ: the Reading's px, dpx, dw2 are meaningful.
  bool det_factors() const { return !sigma_is_det_; }

  /// The same system for the parameters of a sub-box of the map's box only (tighter,
  /// and without rebuilding the polynomials). Valid while this system lives.
  class OnSubBox final : public SquareSystem<2> {
   public:
    OnSubBox(const CuspSystem& whole, const Parameters& sub);
    bool det_factors() const { return whole_.det_factors(); }
    IVector<2> value(const Box<2>& box) const override;
    IMatrix<2> jacobian(const Box<2>& box) const override;
    Reading read(const Box<2>& box) const;
    LineReading read_lines(const Box<2>& box) const;

   private:
    const CuspSystem& whole_;
    Deviations deviation_;
  };

 private:
  // Every reading goes through `at(poly, harmonics)`: the whole box or a sub-box.
  template <class At>
  Reading read_with(const Box<2>& box, At at) const;
  template <class At>
  IMatrix<2> jacobian_with(const Box<2>& box, At at) const;
  template <class At>
  LineReading lines_with(const Box<2>& box, At at) const;

  enum Poly { kF1, kF2, kJ11, kJ12, kJ21, kJ22, kSigma, kW1, kW2, kDf11, kDf12, kDf21, kDf22,
              kRho2, kZ, kCount };
  enum LinePoly { kPx, kDpx, kDw2 };
  TrigBundle bundle_;
  TrigBundle lines_;  // p_x, ∂p_x/∂θ3, ∂w2/∂θ2 (empty when det Df does not factor)
  ParamBox params_;
  bool sigma_is_det_;  // σ = det Df (else σ = G, det Df = p_x·G)
};

}  // namespace thom
