#include "arith/root_trig.hpp"

#include <array>
#include <limits>

#include "arith/sincos.hpp"

namespace thom {
namespace {

constexpr int kMaxTerms = 16;      // enough for |t| ≤ 4 to below 1e-22
constexpr double kSeriesMin = -4.0;
constexpr double kSeriesMax = 1.0;  // C, S decrease and S' increases on (−∞, 1]

// With u = −t:  C = Σ u^n/(2n)!,  S = Σ u^n/(2n+1)!,  S' = −Σ (n+1) u^n/(2n+3)!.
struct SeriesTables {
  std::array<Interval, kMaxTerms + 2> c, s, d;  // one past the last term, for the tail
};

const SeriesTables& tables() {
  static const SeriesTables t = [] {
    UpwardRounding up;
    SeriesTables r;
    Interval inv_fact(1.0);  // 1/m!, m running over 0, 1, 2, ...
    std::array<Interval, 2 * kMaxTerms + 6> f;
    for (int m = 0; m < static_cast<int>(f.size()); ++m) {
      if (m > 0) inv_fact /= Interval(static_cast<double>(m));
      f[m] = inv_fact;
    }
    for (int n = 0; n <= kMaxTerms + 1; ++n) {
      r.c[n] = f[2 * n];
      r.s[n] = f[2 * n + 1];
      r.d[n] = Interval(static_cast<double>(n + 1)) * f[2 * n + 3];
    }
    return r;
  }();
  return t;
}

const Interval kWhole(-std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity());

int terms_for(double abs_u) {
  // Smallest n with |u|^n/(2n)! below 2^-70 (the d and s tails are smaller still).
  double term = 1.0;
  int n = 1;
  for (; n < kMaxTerms; ++n) {
    term *= abs_u / ((2.0 * n - 1.0) * (2.0 * n));
    if (term < 0x1p-70) break;
  }
  return n + 1;
}

// The three series at one double t, in one pass: Horner sums of coeff[0..n) at u = −t,
// each plus a bound on its tail. Bounds are kept as doubles, not Intervals: u is a
// point, so each step is [l, h]·u + [cl, ch] with the sign of u fixed, two products and
// two sums, each rounded upward (the mode every Interval computation runs in), lower
// bounds as −((−l)·u − cl). For |u| ≤ 4 successive terms shrink by a factor
// ≤ 4/((2n+1)(2n+2)) < 1/2 once n ≥ 1, so a tail is at most twice its first term,
// 2·|u|^n·coeff[n], whatever the sign of u.
RootTrig series_point(double t) {
  const SeriesTables& tb = tables();
  const double abs_u = std::abs(t);
  const int n = terms_for(abs_u);
  const double u = -t;
  const std::array<Interval, kMaxTerms + 2>* coeff[3] = {&tb.c, &tb.s, &tb.d};
  double l[3], h[3];
  for (int k = 0; k < 3; ++k) l[k] = lo((*coeff[k])[n - 1]), h[k] = hi((*coeff[k])[n - 1]);
  for (int i = n - 2; i >= 0; --i)
    for (int k = 0; k < 3; ++k) {
      const double cl = lo((*coeff[k])[i]), ch = hi((*coeff[k])[i]);
      const double pl = u >= 0.0 ? l[k] : h[k], ph = u >= 0.0 ? h[k] : l[k];
      h[k] = ph * u + ch;
      l[k] = -((-pl) * u - cl);
    }
  double power = 1.0;  // ≥ |u|^n: every factor ≥ 0, every product rounded upward
  for (int i = 0; i < n; ++i) power *= abs_u;
  Interval out[3];
  for (int k = 0; k < 3; ++k) {
    const double tail = 2.0 * power * hi((*coeff[k])[n]);
    out[k] = Interval(-(tail - l[k]), h[k] + tail, true);
  }
  return {out[0], out[1], -out[2]};
}

// Monotone on [a, b] ⊂ [−4, 1]: C and S from their values at the ends, S' likewise.
RootTrig series_range(double a, double b) {
  if (a == b) return series_point(a);
  const RootTrig ea = series_point(a), eb = series_point(b);
  return {Interval(lo(eb.c), hi(ea.c), true), Interval(lo(eb.s), hi(ea.s), true),
          Interval(lo(ea.ds), hi(eb.ds), true)};
}

// t ≥ 1: C = cos q, S = sin q / q, S' = (C − S)/(2t) with q = √t ≥ 1.
RootTrig closed_range(const Interval& t) {
  const Interval q = sqrt_nonneg(t);
  const SinCos sc = sincos(q);
  RootTrig r;
  r.c = sc.cos;
  r.s = sc.sin / q;
  r.ds = (r.c - r.s) / (Interval(2.0) * t);
  return r;
}

RootTrig hull(const RootTrig& a, const RootTrig& b) {
  return {thom::hull(a.c, b.c), thom::hull(a.s, b.s), thom::hull(a.ds, b.ds)};
}

}  // namespace

RootTrig root_trig(const Interval& t) {
  const double a = lo(t), b = hi(t);
  if (!(a >= kSeriesMin) || !(b < std::numeric_limits<double>::infinity()))
    return {kWhole, kWhole, kWhole};
  if (b <= kSeriesMax) return series_range(a, b);
  if (a >= kSeriesMax) return closed_range(t);
  return hull(series_range(a, kSeriesMax), closed_range(Interval(kSeriesMax, b, true)));
}

}  // namespace thom
