#include "trig/trig_poly.hpp"

#include <algorithm>
#include <cstdlib>

#include "arith/sincos.hpp"

namespace thom {
namespace {
const Interval kHalf(0.5);
}  // namespace

TrigPoly TrigPoly::constant(const ParamForm& c, std::shared_ptr<const ParamBox> box) {
  TrigPoly p;
  p.box_ = std::move(box);
  p.add_term({0, 0}, c, ParamForm());
  p.normalise();
  return p;
}

TrigPoly TrigPoly::cos_wave(Wave k, const ParamForm& coeff) {
  TrigPoly p;
  p.add_term(k, coeff, ParamForm());
  p.normalise();
  return p;
}

TrigPoly TrigPoly::sin_wave(Wave k, const ParamForm& coeff) {
  TrigPoly p;
  p.add_term(k, ParamForm(), coeff);
  p.normalise();
  return p;
}

TrigPoly TrigPoly::cos_of(int var) { return cos_wave(var == 0 ? Wave{1, 0} : Wave{0, 1}); }
TrigPoly TrigPoly::sin_of(int var) { return sin_wave(var == 0 ? Wave{1, 0} : Wave{0, 1}); }

void TrigPoly::adopt_box(const TrigPoly& o) {
  if (!box_) box_ = o.box_;
}

// cos(−K) = cos K and sin(−K) = −sin K bring any wave to its normal form.
void TrigPoly::add_term(Wave k, const ParamForm& a, const ParamForm& b) {
  if (!k.is_normal()) {
    terms_.push_back({-k, a, -b});
  } else {
    terms_.push_back({k, a, b});
  }
  if (k.is_zero()) terms_.back().b = ParamForm();
}

void TrigPoly::normalise() {
  std::sort(terms_.begin(), terms_.end(),
            [](const Term& x, const Term& y) { return x.k < y.k; });
  // Equal waves merged in place, summed in the sorted order (no second vector: terms are
  // large and polynomial building is mostly this).
  std::size_t kept = 0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    if (kept > 0 && terms_[kept - 1].k == terms_[i].k) {
      terms_[kept - 1].a += terms_[i].a;
      terms_[kept - 1].b += terms_[i].b;
    } else {
      if (kept != i) terms_[kept] = terms_[i];
      ++kept;
    }
  }
  terms_.resize(kept);
  std::erase_if(terms_, [](const Term& t) { return t.a.is_zero() && t.b.is_zero(); });
}

TrigPoly& TrigPoly::operator+=(const TrigPoly& o) {
  adopt_box(o);
  terms_.reserve(terms_.size() + o.terms_.size());
  for (const Term& t : o.terms_) add_term(t.k, t.a, t.b);
  normalise();
  return *this;
}

TrigPoly& TrigPoly::operator-=(const TrigPoly& o) {
  adopt_box(o);
  terms_.reserve(terms_.size() + o.terms_.size());
  for (const Term& t : o.terms_) add_term(t.k, -t.a, -t.b);
  normalise();
  return *this;
}

TrigPoly& TrigPoly::operator*=(const Interval& c) {
  for (Term& t : terms_) {
    t.a *= c;
    t.b *= c;
  }
  normalise();
  return *this;
}

// (a cos K + b sin K)(c cos L + d sin L)
//   = ½(ac − bd) cos(K+L) + ½(ad + bc) sin(K+L) + ½(ac + bd) cos(K−L) + ½(bc − ad) sin(K−L)
TrigPoly operator*(const TrigPoly& p, const TrigPoly& q) {
  TrigPoly r;
  r.box_ = p.box_ ? p.box_ : q.box_;
  const ParamBox* box = r.box_.get();
  r.terms_.reserve(2 * p.terms_.size() * q.terms_.size());
  for (const TrigPoly::Term& s : p.terms_) {
    for (const TrigPoly::Term& t : q.terms_) {
      const ParamForm ac = multiply(s.a, t.a, box), bd = multiply(s.b, t.b, box);
      const ParamForm ad = multiply(s.a, t.b, box), bc = multiply(s.b, t.a, box);
      r.add_term(s.k + t.k, kHalf * (ac - bd), kHalf * (ad + bc));
      r.add_term(s.k - t.k, kHalf * (ac + bd), kHalf * (bc - ad));
    }
  }
  r.normalise();
  return r;
}

// d/dθ [a cos(k·θ) + b sin(k·θ)] = k_var (b cos(k·θ) − a sin(k·θ))
TrigPoly TrigPoly::derivative(int var) const {
  TrigPoly r;
  r.box_ = box_;
  r.terms_.reserve(terms_.size());
  for (const Term& t : terms_) {
    const Interval kv(static_cast<double>(t.k[var]));
    r.add_term(t.k, kv * t.b, -(kv * t.a));
  }
  r.normalise();
  return r;
}

int TrigPoly::degree(int var) const {
  int d = 0;
  for (const Term& t : terms_) d = std::max(d, std::abs(t.k[var]));
  return d;
}

Interval TrigPoly::at(double theta2, double theta3) const {
  // Grouped by parameter, Σ_k (a0 + Σ_i a_i δ_i + e) cos(k·θ) = S0 + Σ_i δ_i S_i + Se,
  // which keeps the first-order dependence on each parameter.
  Interval s0(0.0), se(0.0);
  std::array<Interval, kParamCount> si;
  si.fill(Interval(0.0));
  for (const Term& t : terms_) {
    const Interval arg = Interval(static_cast<double>(t.k.k2)) * Interval(theta2) +
                         Interval(static_cast<double>(t.k.k3)) * Interval(theta3);
    const SinCos sc = sincos(arg);
    s0 += t.a.c0 * sc.cos + t.b.c0 * sc.sin;
    se += t.a.e * sc.cos + t.b.e * sc.sin;
    for (int i = 0; i < kParamCount; ++i) si[i] += t.a.d[i] * sc.cos + t.b.d[i] * sc.sin;
  }
  Interval v = s0 + se;
  if (box_)
    for (int i = 0; i < kParamCount; ++i)
      if (box_->active[i]) v += box_->deviation[i] * si[i];
  return v;
}

}  // namespace thom
