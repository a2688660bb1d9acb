// Quantities that depend on the manipulator parameters, to first order and with a
// rigorous remainder (affine arithmetic over the parameter box):
//     q(p) = c0 + Σ_i d_i (p_i − p̃_i) + e,   for every p of the box,
// with p̃ the box centre and e an interval enclosing every higher-order term. Plain
// intervals would forget that d4·d4 − d4·d4 = 0; this keeps the correlations, so a
// quantity over a parameter box of width w is as wide as its true variation, plus O(w²).
// src/DESIGN.md §Arithmetic, §Parameter boxes.
#pragma once

#include <array>

#include "arith/interval.hpp"

namespace thom {

constexpr int kParamCount = 7;

/// The parameter box as centre and deviations. Parameters narrower than a few ulps are
/// treated as constants (their interval goes into c0).
struct ParamBox {
  std::array<Interval, kParamCount> value;      // the parameter intervals
  std::array<Interval, kParamCount> centre;     // p̃ (thin), or the value of a constant
  std::array<Interval, kParamCount> deviation;  // p − p̃ over the box (0 for constants)
  std::array<bool, kParamCount> active{};

  explicit ParamBox(const std::array<Interval, kParamCount>& params);
  int active_count() const;
};

struct ParamForm {
  Interval c0{0.0};
  std::array<Interval, kParamCount> d{};
  Interval e{0.0};

  ParamForm() { d.fill(Interval(0.0)); }
  ParamForm(const Interval& c) : ParamForm() { c0 = c; }  // NOLINT: constants convert

  /// Parameter i itself.
  static ParamForm parameter(int i, const ParamBox& box);
  /// sin and cos of parameter i (Taylor to first order, remainder |δ|²/2).
  static ParamForm sin_of(int i, const ParamBox& box);
  static ParamForm cos_of(int i, const ParamBox& box);

  bool is_zero() const;
  /// Encloses q(p) for every p of the box.
  Interval range(const ParamBox& box) const;

  ParamForm& operator+=(const ParamForm& o);
  ParamForm& operator-=(const ParamForm& o);
  ParamForm& operator*=(const Interval& c);
  friend ParamForm operator+(ParamForm a, const ParamForm& b) { return a += b; }
  friend ParamForm operator-(ParamForm a, const ParamForm& b) { return a -= b; }
  friend ParamForm operator-(ParamForm a) { return a *= Interval(-1.0); }
  friend ParamForm operator*(ParamForm a, const Interval& c) { return a *= c; }
  friend ParamForm operator*(const Interval& c, ParamForm a) { return a *= c; }
};

/// a·b over the box: the linear parts multiply out, everything quadratic goes to e.
ParamForm multiply(const ParamForm& a, const ParamForm& b, const ParamBox* box);

}  // namespace thom
