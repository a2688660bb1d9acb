#include "arith/sincos.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "arith/constants.hpp"
#include "arith/rounding.hpp"

namespace thom {
namespace {

constexpr int kTerms = 10;  // sin to y^19, cos to y^18; remainders below 1e-20 for |y| ≤ 0.8

struct TaylorTables {
  std::array<Interval, kTerms> sin_coeff;  // (−1)^n / (2n+1)!
  std::array<Interval, kTerms> cos_coeff;  // (−1)^n / (2n)!
  Interval sin_rest;                       // 1 / (2·kTerms+1)!
  Interval cos_rest;                       // 1 / (2·kTerms)!
};

// n! is exact in double up to 22!, so each 1/n! is one outward-rounded division.
const TaylorTables& tables() {
  static const TaylorTables t = [] {
    UpwardRounding up;
    TaylorTables r;
    double f = 1.0;  // running n!
    std::array<double, 2 * kTerms + 2> fact{};
    for (int n = 0; n < 2 * kTerms + 2; ++n) {
      if (n > 0) f *= n;
      fact[n] = f;
    }
    for (int n = 0; n < kTerms; ++n) {
      const double sign = (n % 2 == 0) ? 1.0 : -1.0;
      r.cos_coeff[n] = Interval(sign) / Interval(fact[2 * n]);
      r.sin_coeff[n] = Interval(sign) / Interval(fact[2 * n + 1]);
    }
    r.cos_rest = Interval(1.0) / Interval(fact[2 * kTerms]);
    r.sin_rest = Interval(1.0) / Interval(fact[2 * kTerms + 1]);
    return r;
  }();
  return t;
}

// x = k·π/2 + y with y an enclosure of the reduced argument.
struct Reduced {
  double k;  // integer-valued
  Interval y;
};

Reduced reduce(double x) {
  const double k = std::round(x * 0x1.45f306dc9c883p-1);  // any k near x·2/π will do; round() ignores the mode
  const Interval kk(k);
  Interval y = Interval(x) - kk * Interval(kHalfPiChunk1);
  y -= kk * Interval(kHalfPiChunk2);
  y -= kk * half_pi_chunk3();
  return {k, y};
}

// sin and cos of every point of y, y small.
SinCos taylor(const Interval& y) {
  const TaylorTables& t = tables();
  const Interval z = sqr(y);
  Interval s = t.sin_coeff[kTerms - 1];
  Interval c = t.cos_coeff[kTerms - 1];
  for (int n = kTerms - 2; n >= 0; --n) {
    s = s * z + t.sin_coeff[n];
    c = c * z + t.cos_coeff[n];
  }
  s *= y;
  // Lagrange remainders: every derivative of sin and cos is bounded by 1.
  const Interval a = Interval(mag(y));
  const Interval a2k = boost::numeric::pow(a, 2 * kTerms);
  s += symmetric(hi(a2k * a * t.sin_rest));
  c += symmetric(hi(a2k * t.cos_rest));
  return {s, c};
}

int quadrant(double k) {
  const double q = std::fmod(k, 4.0);
  return static_cast<int>(q < 0 ? q + 4.0 : q);
}

const Interval kUnit(-1.0, 1.0);

Interval clamp_unit(const Interval& v) {
  Interval out;
  return intersect(v, kUnit, out) ? out : kUnit;
}

// sin(n·π/2) and cos(n·π/2) for an integer n, as used to bound interior extrema.
double sin_quarter(long long n) {
  const int q = static_cast<int>(((n % 4) + 4) % 4);
  return q == 1 ? 1.0 : (q == 3 ? -1.0 : 0.0);
}
double cos_quarter(long long n) { return sin_quarter(n + 1); }

constexpr double kMaxReduced = 0.8;  // a little above π/4

// The enclosure at a point, computed. sincos_point below keeps the last few: the searches
// ask again and again for the same centres (a box's value and Jacobian, its midpoint,
// siblings cut along the other variable).
SinCos sincos_computed(double x) {
  const Reduced r = reduce(x);
  if (mag(r.y) > kMaxReduced) return {kUnit, kUnit};
  const SinCos t = taylor(r.y);
  SinCos out;
  switch (quadrant(r.k)) {
    case 0: out = {t.sin, t.cos}; break;
    case 1: out = {t.cos, -t.sin}; break;
    case 2: out = {-t.sin, -t.cos}; break;
    default: out = {-t.cos, t.sin}; break;
  }
  return {clamp_unit(out.sin), clamp_unit(out.cos)};
}

}  // namespace

SinCos sincos_point(double x) {
  if (!std::isfinite(x)) return {kUnit, kUnit};
  // Keyed by the bits of x (0 and −0 apart), so a kept result is exactly the one
  // computing would give: results never depend on what was asked before. Only in the
  // upward mode every Interval computation needs: a call made outside it (a bug) is
  // neither served nor kept, so it cannot spread to correct callers.
  if (!rounding_is_upward()) return sincos_computed(x);
  constexpr int kKept = 4;
  thread_local std::uint64_t key[kKept] = {};
  thread_local SinCos kept[kKept];
  thread_local bool valid[kKept] = {};
  thread_local int next = 0;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  for (int i = 0; i < kKept; ++i)
    if (valid[i] && key[i] == bits) return kept[i];
  const SinCos out = sincos_computed(x);
  key[next] = bits, kept[next] = out, valid[next] = true;
  next = (next + 1) % kKept;
  return out;
}

SinCos sincos(const Interval& x) {
  const double a = lo(x), b = hi(x);
  if (!(b - a < 6.0)) return {kUnit, kUnit};  // also catches NaN and infinities
  if (a == b) return sincos_point(a);
  const Reduced ra = reduce(a), rb = reduce(b);
  if (mag(ra.y) > kMaxReduced || mag(rb.y) > kMaxReduced) return {kUnit, kUnit};
  const SinCos ea = sincos_point(a), eb = sincos_point(b);
  SinCos out{hull(ea.sin, eb.sin), hull(ea.cos, eb.cos)};
  // Extrema lie at multiples n·π/2 inside [a, b]; when the reduced end point straddles
  // 0 we cannot tell which side the multiple is on, so it is counted as inside.
  const long long first = static_cast<long long>(ra.k) + (lo(ra.y) > 0.0 ? 1 : 0);
  const long long last = static_cast<long long>(rb.k) - (hi(rb.y) < 0.0 ? 1 : 0);
  for (long long n = first; n <= last; ++n) {
    out.sin = hull(out.sin, Interval(sin_quarter(n)));
    out.cos = hull(out.cos, Interval(cos_quarter(n)));
  }
  return {clamp_unit(out.sin), clamp_unit(out.cos)};
}

Interval sin(const Interval& x) { return sincos(x).sin; }
Interval cos(const Interval& x) { return sincos(x).cos; }

}  // namespace thom
