// Trigonometric polynomials in θ = (θ2, θ3):  Σ_k a_k cos(k·θ) + b_k sin(k·θ),
// whose coefficients depend on the manipulator parameters (ParamForm: first order plus
// a rigorous remainder), so one polynomial stands for every manipulator of a parameter
// box. Sums, products and derivatives are exact up to outward rounding; nothing is
// approximated by finite differences.
#pragma once

#include <memory>
#include <vector>

#include "arith/param_form.hpp"
#include "trig/wave.hpp"

namespace thom {

class TrigPoly {
 public:
  struct Term {
    Wave k;       // normalised
    ParamForm a;  // coefficient of cos(k·θ)
    ParamForm b;  // coefficient of sin(k·θ); zero for k = 0
  };

  TrigPoly() = default;
  /// `box` is the parameter box the coefficients refer to (null: constant coefficients).
  static TrigPoly constant(const ParamForm& c, std::shared_ptr<const ParamBox> box = nullptr);
  static TrigPoly cos_wave(Wave k, const ParamForm& coeff = Interval(1.0));
  static TrigPoly sin_wave(Wave k, const ParamForm& coeff = Interval(1.0));
  /// cos θ_var and sin θ_var (var 0 is θ2, 1 is θ3).
  static TrigPoly cos_of(int var);
  static TrigPoly sin_of(int var);

  TrigPoly& operator+=(const TrigPoly& o);
  TrigPoly& operator-=(const TrigPoly& o);
  TrigPoly& operator*=(const Interval& c);
  friend TrigPoly operator+(TrigPoly p, const TrigPoly& q) { return p += q; }
  friend TrigPoly operator-(TrigPoly p, const TrigPoly& q) { return p -= q; }
  friend TrigPoly operator*(TrigPoly p, const Interval& c) { return p *= c; }
  friend TrigPoly operator*(const Interval& c, TrigPoly p) { return p *= c; }
  friend TrigPoly operator-(TrigPoly p) { return p *= Interval(-1.0); }
  friend TrigPoly operator*(const TrigPoly& p, const TrigPoly& q);

  /// ∂/∂θ_var.
  TrigPoly derivative(int var) const;

  /// Terms sorted by wave, each wave once; terms that are exactly zero are dropped.
  const std::vector<Term>& terms() const { return terms_; }
  const ParamBox* param_box() const { return box_.get(); }
  bool is_zero() const { return terms_.empty(); }
  /// Largest |k_var| over the terms.
  int degree(int var) const;

  /// Encloses the value at one point for every parameter of the box (a reference
  /// evaluation: direct cos/sin per term).
  Interval at(double theta2, double theta3) const;

 private:
  void add_term(Wave k, const ParamForm& a, const ParamForm& b);
  void normalise();
  void adopt_box(const TrigPoly& o);
  std::vector<Term> terms_;
  std::shared_ptr<const ParamBox> box_;
};

}  // namespace thom
