#include "arith/param_form.hpp"

#include <stdexcept>

#include "arith/sincos.hpp"

namespace thom {
namespace {

bool exactly_zero(const Interval& x) { return lo(x) == 0.0 && hi(x) == 0.0; }

// Treated as a constant when narrower than this relative width (1-ulp decimals such as
// [0.7] are constants).
bool is_constant(const Interval& x) {
  return !(width(x) > 1e-13 * std::max(1.0, mag(x)));
}

}  // namespace

ParamBox::ParamBox(const std::array<Interval, kParamCount>& params) : value(params) {
  UpwardRounding up;
  for (int i = 0; i < kParamCount; ++i) {
    active[i] = !is_constant(params[i]);
    if (active[i]) {
      centre[i] = Interval(mid(params[i]));
      deviation[i] = params[i] - centre[i];
    } else {
      centre[i] = params[i];
      deviation[i] = Interval(0.0);
    }
  }
}

int ParamBox::active_count() const {
  int n = 0;
  for (bool a : active) n += a ? 1 : 0;
  return n;
}

ParamForm ParamForm::parameter(int i, const ParamBox& box) {
  ParamForm f(box.centre[i]);
  if (box.active[i]) f.d[i] = Interval(1.0);
  return f;
}

// sin(p̃ + δ) = sin p̃ + cos p̃ · δ + R,  |R| ≤ δ²/2 (likewise for cos).
ParamForm ParamForm::sin_of(int i, const ParamBox& box) {
  if (!box.active[i]) return ParamForm(sincos(box.value[i]).sin);
  const SinCos sc = sincos(box.centre[i]);
  ParamForm f(sc.sin);
  f.d[i] = sc.cos;
  f.e = symmetric(hi(Interval(0.5) * sqr(box.deviation[i])));
  return f;
}

ParamForm ParamForm::cos_of(int i, const ParamBox& box) {
  if (!box.active[i]) return ParamForm(sincos(box.value[i]).cos);
  const SinCos sc = sincos(box.centre[i]);
  ParamForm f(sc.cos);
  f.d[i] = -sc.sin;
  f.e = symmetric(hi(Interval(0.5) * sqr(box.deviation[i])));
  return f;
}

bool ParamForm::is_zero() const {
  if (!exactly_zero(c0) || !exactly_zero(e)) return false;
  for (const Interval& x : d)
    if (!exactly_zero(x)) return false;
  return true;
}

Interval ParamForm::range(const ParamBox& box) const {
  Interval r = c0 + e;
  for (int i = 0; i < kParamCount; ++i)
    if (box.active[i]) r += d[i] * box.deviation[i];
  return r;
}

ParamForm& ParamForm::operator+=(const ParamForm& o) {
  c0 += o.c0;
  for (int i = 0; i < kParamCount; ++i) d[i] += o.d[i];
  e += o.e;
  return *this;
}

ParamForm& ParamForm::operator-=(const ParamForm& o) {
  c0 -= o.c0;
  for (int i = 0; i < kParamCount; ++i) d[i] -= o.d[i];
  e -= o.e;
  return *this;
}

ParamForm& ParamForm::operator*=(const Interval& c) {
  c0 *= c;
  for (Interval& x : d) x *= c;
  e *= c;
  return *this;
}

// (a0 + A + ea)(b0 + B + eb) = a0 b0 + (a0 B + b0 A) + [A B + ea (b0 + B + eb) + eb (a0 + A)],
// with A = Σ a_i δ_i, B = Σ b_i δ_i ranging over the box.
ParamForm multiply(const ParamForm& a, const ParamForm& b, const ParamBox* box) {
  ParamForm r(a.c0 * b.c0);
  Interval A(0.0), B(0.0);
  for (int i = 0; i < kParamCount; ++i) {
    const bool used = !exactly_zero(a.d[i]) || !exactly_zero(b.d[i]);
    if (!used) continue;
    if (!box) throw std::logic_error("parameter form without its parameter box");
    r.d[i] = a.c0 * b.d[i] + b.c0 * a.d[i];
    A += a.d[i] * box->deviation[i];
    B += b.d[i] * box->deviation[i];
  }
  r.e = A * B + a.e * (b.c0 + B + b.e) + b.e * (a.c0 + A);
  return r;
}

}  // namespace thom
