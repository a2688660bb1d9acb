#include "root_trig_reference.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace thom_test {
namespace {

constexpr double kMonotoneTop = 1.0;  // no critical point of C, S, S' on [−4, 1]
constexpr double kTop = 400.0;
constexpr long kBracketExp = -150;    // brackets are narrower than 2^-150
constexpr mpfr_prec_t kSearchPrec = kRefPrec + 64;

enum Fn { kC = 0, kS = 1, kDS = 2 };

// C, S and their derivatives up to S''' at t > 0 (t may be an interval).
struct Closed {
  MpI c, s, s1, s2, s3;
};

Closed closed_positive(const MpI& t, bool higher) {
  const MpI q = sqrt(t);
  Closed d;
  d.c = cos(q);
  d.s = sin(q) / q;
  d.s1 = (d.c - d.s) / (2.0 * t);
  if (higher) {
    d.s2 = -(d.s + 6.0 * d.s1) / (4.0 * t);
    d.s3 = -(d.s1 + 10.0 * d.s2) / (4.0 * t);
  }
  return d;
}

const MpI& value(const Closed& d, Fn f) { return f == kC ? d.c : f == kS ? d.s : d.s1; }
MpI derivative(const Closed& d, Fn f) { return f == kC ? -0.5 * d.s : f == kS ? d.s1 : d.s2; }
MpI second_derivative(const Closed& d, Fn f) {
  return f == kC ? -0.5 * d.s1 : f == kS ? d.s2 : d.s3;
}

int derivative_sign_at(const Mp& t, Fn f) {
  return sign(derivative(closed_positive(MpI::point(t), true), f));
}

bool narrower_than_bracket(const MpI& x) {
  Mp w(x.prec());
  mpfr_sub(w.get(), x.hi.get(), x.lo.get(), MPFR_RNDU);
  return mpfr_cmp_ui_2exp(w.get(), 1, kBracketExp) < 0;
}

void isolate(const MpI& x, Fn f, std::vector<MpI>& brackets) {
  const Closed d = closed_positive(x, true);
  if (!contains_zero(derivative(d, f))) return;  // f strictly monotone on x
  if (narrower_than_bracket(x)) {
    brackets.push_back(x);
    return;
  }
  if (!contains_zero(second_derivative(d, f))) {  // f' monotone: a zero needs a sign change
    const int sl = derivative_sign_at(x.lo, f), sh = derivative_sign_at(x.hi, f);
    if (sl != 0 && sl == sh) return;
  }
  Mp m(x.prec());
  mpfr_add(m.get(), x.lo.get(), x.hi.get(), MPFR_RNDN);
  mpfr_div_2ui(m.get(), m.get(), 1, MPFR_RNDN);
  isolate(MpI(x.lo, m), f, brackets);
  isolate(MpI(m, x.hi), f, brackets);
}

const std::array<std::vector<MpI>, 3>& all_critical_brackets() {
  static const std::array<std::vector<MpI>, 3> all = [] {
    std::array<std::vector<MpI>, 3> b;
    const MpI domain(Mp(kMonotoneTop, kSearchPrec), Mp(kTop, kSearchPrec));
    for (Fn f : {kC, kS, kDS}) isolate(domain, f, b[f]);
    return b;
  }();
  return all;
}

// x = max(x, d) and x = min(x, d).
void make_at_least(Mp& x, double d) {
  if (mpfr_cmp_d(x.get(), d) < 0) mpfr_set_d(x.get(), d, MPFR_RNDN);
}
void make_at_most(Mp& x, double d) {
  if (mpfr_cmp_d(x.get(), d) > 0) mpfr_set_d(x.get(), d, MPFR_RNDN);
}

// Enough bits that C − S ≈ −t/3 keeps 256 of them for tiny |t|.
mpfr_prec_t precision_for(double t) {
  const int e = t == 0.0 ? 0 : std::ilogb(t);
  return kSearchPrec + (e < 0 ? -e : 0);
}

}  // namespace

RootTrigRef root_trig_at(double t) {
  if (!(t >= -4.0 && t <= kTop)) throw std::domain_error("root_trig_at outside [-4, 400]");
  const mpfr_prec_t p = precision_for(t);
  const MpI x = MpI::point(t, p);
  if (t == 0.0) return {MpI::point(1.0, p), MpI::point(1.0, p), MpI::point(-1.0, p) / MpI::point(6.0, p)};
  if (t > 0.0) {
    const Closed d = closed_positive(x, false);
    return {d.c, d.s, d.s1};
  }
  const MpI r = sqrt(-x);
  RootTrigRef out;
  out.c = cosh_nonneg(r);
  out.s = sinh_nonneg(r) / r;
  out.ds = (out.c - out.s) / (2.0 * x);
  return out;
}

RootTrigRef root_trig_range(double a, double b) {
  const RootTrigRef ea = root_trig_at(a), eb = root_trig_at(b);
  RootTrigRef r{hull(ea.c, eb.c), hull(ea.s, eb.s), hull(ea.ds, eb.ds)};
  MpI* out[3] = {&r.c, &r.s, &r.ds};
  const Mp ma(a, kSearchPrec), mb(b, kSearchPrec);
  for (Fn f : {kC, kS, kDS})
    for (const MpI& x : all_critical_brackets()[f]) {
      if (mpfr_less_p(x.hi.get(), ma.get()) || mpfr_greater_p(x.lo.get(), mb.get())) continue;
      MpI y = x;  // y = x ∩ [a, b]
      mpfr_max(y.lo.get(), x.lo.get(), ma.get(), MPFR_RNDN);
      mpfr_min(y.hi.get(), x.hi.get(), mb.get(), MPFR_RNDN);
      const MpI y0 = MpI::point(y.lo);
      MpI v = value(closed_positive(y0, false), f) +
              derivative(closed_positive(y, true), f) * (y - y0);
      // The extrema of C = cos √t are ±1 exactly; the mean-value slack must not push
      // the reference past them (a thom bound of exactly ±1 is right).
      if (f == kC) {
        make_at_least(v.lo, -1.0);
        make_at_most(v.hi, 1.0);
      }
      *out[f] = hull(*out[f], v);
    }
  return r;
}

const std::vector<MpI>& critical_brackets(RootTrigFn f) {
  return all_critical_brackets()[static_cast<int>(f)];
}

}  // namespace thom_test
