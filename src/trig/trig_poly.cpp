#include "trig/trig_poly.hpp"

#include <algorithm>
#include <cstdlib>

#include "arith/trig.hpp"

namespace thom {
namespace {

bool exactly_zero(const Interval& x) { return lo(x) == 0.0 && hi(x) == 0.0; }
const Interval kHalf(0.5);

}  // namespace

TrigPoly TrigPoly::constant(const Interval& c) {
  TrigPoly p;
  p.add_term({0, 0}, c, Interval(0.0));
  p.normalise();
  return p;
}

TrigPoly TrigPoly::cos_wave(Wave k, const Interval& coeff) {
  TrigPoly p;
  p.add_term(k, coeff, Interval(0.0));
  p.normalise();
  return p;
}

TrigPoly TrigPoly::sin_wave(Wave k, const Interval& coeff) {
  TrigPoly p;
  p.add_term(k, Interval(0.0), coeff);
  p.normalise();
  return p;
}

TrigPoly TrigPoly::cos_of(int var) { return cos_wave(var == 0 ? Wave{1, 0} : Wave{0, 1}); }
TrigPoly TrigPoly::sin_of(int var) { return sin_wave(var == 0 ? Wave{1, 0} : Wave{0, 1}); }

// cos(−K) = cos K and sin(−K) = −sin K bring any wave to its normal form.
void TrigPoly::add_term(Wave k, const Interval& a, const Interval& b) {
  if (!k.is_normal()) {
    terms_.push_back({-k, a, -b});
  } else {
    terms_.push_back({k, a, b});
  }
  if (k.is_zero()) terms_.back().b = Interval(0.0);
}

void TrigPoly::normalise() {
  std::sort(terms_.begin(), terms_.end(),
            [](const Term& x, const Term& y) { return x.k < y.k; });
  std::vector<Term> merged;
  for (const Term& t : terms_) {
    if (!merged.empty() && merged.back().k == t.k) {
      merged.back().a += t.a;
      merged.back().b += t.b;
    } else {
      merged.push_back(t);
    }
  }
  std::erase_if(merged, [](const Term& t) { return exactly_zero(t.a) && exactly_zero(t.b); });
  terms_ = std::move(merged);
}

TrigPoly& TrigPoly::operator+=(const TrigPoly& o) {
  for (const Term& t : o.terms_) add_term(t.k, t.a, t.b);
  normalise();
  return *this;
}

TrigPoly& TrigPoly::operator-=(const TrigPoly& o) {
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
  for (const TrigPoly::Term& s : p.terms_) {
    for (const TrigPoly::Term& t : q.terms_) {
      const Interval ac = s.a * t.a, bd = s.b * t.b, ad = s.a * t.b, bc = s.b * t.a;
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
  Interval sum(0.0);
  for (const Term& t : terms_) {
    const Interval arg = Interval(static_cast<double>(t.k.k2)) * Interval(theta2) +
                         Interval(static_cast<double>(t.k.k3)) * Interval(theta3);
    const SinCos sc = sincos(arg);
    sum += t.a * sc.cos + t.b * sc.sin;
  }
  return sum;
}

}  // namespace thom
