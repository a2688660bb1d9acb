#include "mpfr_interval.hpp"

#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace thom_test {

Mp::Mp(double d, mpfr_prec_t prec) {
  mpfr_init2(v_, std::max<mpfr_prec_t>(prec, 53));
  mpfr_set_d(v_, d, MPFR_RNDN);
}

Mp::Mp(const Mp& o) {
  mpfr_init2(v_, o.prec());
  mpfr_set(v_, o.v_, MPFR_RNDN);
}

Mp& Mp::operator=(const Mp& o) {
  if (this != &o) {
    mpfr_set_prec(v_, o.prec());
    mpfr_set(v_, o.v_, MPFR_RNDN);
  }
  return *this;
}

MpI::MpI(const Mp& l, const Mp& h) : lo(l), hi(h) {}

MpI MpI::point(double d, mpfr_prec_t prec) {
  const Mp v(d, prec);
  return MpI(v, v);
}

namespace {

mpfr_prec_t prec_of(const MpI& a, const MpI& b) { return std::max(a.prec(), b.prec()); }

// f(x) rounded to nearest, widened by one ulp on the side MPFR reports as inexact:
// correct rounding makes this a rigorous (and usually exact) bracket.
template <class F>
MpI bracket(mpfr_prec_t p, F f) {
  Mp v(p);
  const int ternary = f(v.get());
  MpI r(v, v);
  if (ternary > 0) mpfr_nextbelow(r.lo.get());
  if (ternary < 0) mpfr_nextabove(r.hi.get());
  return r;
}

using Binary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

// Smallest and largest of x op y over the four end-point pairs (op monotone in each
// argument on the relevant domain, as · and / are on sign-definite pieces).
MpI corners(const MpI& a, const MpI& b, Binary op) {
  const mpfr_prec_t p = prec_of(a, b);
  MpI r(p);
  Mp t(p);
  bool first = true;
  for (const Mp* x : {&a.lo, &a.hi})
    for (const Mp* y : {&b.lo, &b.hi}) {
      op(t.get(), x->get(), y->get(), MPFR_RNDD);
      if (first || mpfr_less_p(t.get(), r.lo.get())) mpfr_set(r.lo.get(), t.get(), MPFR_RNDN);
      op(t.get(), x->get(), y->get(), MPFR_RNDU);
      if (first || mpfr_greater_p(t.get(), r.hi.get())) mpfr_set(r.hi.get(), t.get(), MPFR_RNDN);
      first = false;
    }
  return r;
}

// The bracket [lo, hi] of π/2 at precision p.
void half_pi(mpfr_prec_t p, Mp& lo, Mp& hi) {
  lo = Mp(p);
  hi = Mp(p);
  mpfr_const_pi(lo.get(), MPFR_RNDD);
  mpfr_const_pi(hi.get(), MPFR_RNDU);
  mpfr_div_2ui(lo.get(), lo.get(), 1, MPFR_RNDN);  // exact
  mpfr_div_2ui(hi.get(), hi.get(), 1, MPFR_RNDN);
}

// Lower and upper bounds of x / (π/2), at a precision that keeps the integer part and
// 64 more bits whatever |x|.
void quarter_turns(const Mp& x, Mp& lo, Mp& hi) {
  const long e = mpfr_zero_p(x.get()) ? 0 : std::max<long>(0, mpfr_get_exp(x.get()));
  const mpfr_prec_t p = x.prec() + e + 64;
  Mp hl(p), hh(p);
  half_pi(p, hl, hh);
  lo = Mp(p);
  hi = Mp(p);
  const bool neg = mpfr_sgn(x.get()) < 0;
  mpfr_div(lo.get(), x.get(), neg ? hl.get() : hh.get(), MPFR_RNDD);
  mpfr_div(hi.get(), x.get(), neg ? hh.get() : hl.get(), MPFR_RNDU);
}

// sin(n·π/2) for the residue n mod 4.
int sin_quarter(unsigned long r) { return r == 1 ? 1 : (r == 3 ? -1 : 0); }

// Exact range of sin (or cos) over a: the end-point values, and the value at every
// multiple n·π/2 inside a (where all extrema lie). A multiple the bracket of π cannot
// place is counted as inside.
MpI trig_range(const MpI& a, bool cosine) {
  const mpfr_prec_t p = a.prec();
  auto at = [&](const Mp& x) {
    return bracket(p, [&](mpfr_ptr v) {
      return cosine ? mpfr_cos(v, x.get(), MPFR_RNDN) : mpfr_sin(v, x.get(), MPFR_RNDN);
    });
  };
  MpI out = hull(at(a.lo), at(a.hi));

  Mp q1l, q1h, q2l, q2h;
  quarter_turns(a.lo, q1l, q1h);
  quarter_turns(a.hi, q2l, q2h);
  Mp first(q1l.prec()), first_alt(q1l.prec()), last(q2l.prec()), last_alt(q2l.prec());
  mpfr_ceil(first.get(), q1l.get());
  mpfr_ceil(first_alt.get(), q1h.get());
  mpfr_floor(last.get(), q2h.get());
  mpfr_floor(last_alt.get(), q2l.get());
  if (!mpfr_equal_p(first.get(), first_alt.get())) ++undecided_extrema();
  if (!mpfr_equal_p(last.get(), last_alt.get())) ++undecided_extrema();

  mpz_t n, end;
  mpz_init(n);
  mpz_init(end);
  mpfr_get_z(n, first.get(), MPFR_RNDN);  // integers: exact
  mpfr_get_z(end, last.get(), MPFR_RNDN);
  mpz_t count;
  mpz_init(count);
  mpz_sub(count, end, n);
  if (mpz_cmp_si(count, 3) >= 0) {
    out = hull(MpI::point(-1.0, p), MpI::point(1.0, p));  // all four quarter values
  } else {
    for (; mpz_cmp(n, end) <= 0; mpz_add_ui(n, n, 1)) {
      const unsigned long r = mpz_fdiv_ui(n, 4);
      const int v = cosine ? sin_quarter((r + 1) % 4) : sin_quarter(r);
      out = hull(out, MpI::point(static_cast<double>(v), p));
    }
  }
  mpz_clear(n);
  mpz_clear(end);
  mpz_clear(count);
  return out;
}

}  // namespace

MpI operator+(const MpI& a, const MpI& b) {
  MpI r(prec_of(a, b));
  mpfr_add(r.lo.get(), a.lo.get(), b.lo.get(), MPFR_RNDD);
  mpfr_add(r.hi.get(), a.hi.get(), b.hi.get(), MPFR_RNDU);
  return r;
}

MpI operator-(const MpI& a, const MpI& b) {
  MpI r(prec_of(a, b));
  mpfr_sub(r.lo.get(), a.lo.get(), b.hi.get(), MPFR_RNDD);
  mpfr_sub(r.hi.get(), a.hi.get(), b.lo.get(), MPFR_RNDU);
  return r;
}

MpI operator-(const MpI& a) {
  MpI r(a.prec());
  mpfr_neg(r.lo.get(), a.hi.get(), MPFR_RNDN);  // exact
  mpfr_neg(r.hi.get(), a.lo.get(), MPFR_RNDN);
  return r;
}

MpI operator*(const MpI& a, const MpI& b) { return corners(a, b, mpfr_mul); }

MpI operator*(double k, const MpI& a) { return MpI::point(k, a.prec()) * a; }

MpI operator/(const MpI& a, const MpI& b) {
  if (contains_zero(b)) throw std::domain_error("MpI division by an interval containing 0");
  return corners(a, b, mpfr_div);
}

MpI hull(const MpI& a, const MpI& b) {
  MpI r(prec_of(a, b));
  mpfr_min(r.lo.get(), a.lo.get(), b.lo.get(), MPFR_RNDD);
  mpfr_max(r.hi.get(), a.hi.get(), b.hi.get(), MPFR_RNDU);
  return r;
}

MpI sqrt(const MpI& a) {
  if (mpfr_sgn(a.hi.get()) < 0) throw std::domain_error("MpI sqrt of a negative interval");
  MpI r(a.prec());
  if (mpfr_sgn(a.lo.get()) <= 0)
    mpfr_set_zero(r.lo.get(), 1);
  else
    mpfr_sqrt(r.lo.get(), a.lo.get(), MPFR_RNDD);
  mpfr_sqrt(r.hi.get(), a.hi.get(), MPFR_RNDU);
  return r;
}

MpI sin(const MpI& a) { return trig_range(a, false); }
MpI cos(const MpI& a) { return trig_range(a, true); }

MpI cosh_nonneg(const MpI& a) {
  if (mpfr_sgn(a.lo.get()) < 0) throw std::domain_error("cosh_nonneg of a negative argument");
  MpI r(a.prec());
  mpfr_cosh(r.lo.get(), a.lo.get(), MPFR_RNDD);
  mpfr_cosh(r.hi.get(), a.hi.get(), MPFR_RNDU);
  return r;
}

MpI sinh_nonneg(const MpI& a) {
  if (mpfr_sgn(a.lo.get()) < 0) throw std::domain_error("sinh_nonneg of a negative argument");
  MpI r(a.prec());
  mpfr_sinh(r.lo.get(), a.lo.get(), MPFR_RNDD);
  mpfr_sinh(r.hi.get(), a.hi.get(), MPFR_RNDU);
  return r;
}

int sign(const MpI& a) {
  if (mpfr_sgn(a.lo.get()) > 0) return 1;
  if (mpfr_sgn(a.hi.get()) < 0) return -1;
  return 0;
}

bool contains_zero(const MpI& a) { return sign(a) == 0; }

long long& undecided_extrema() {
  static long long n = 0;
  return n;
}

bool encloses(const thom::Interval& x, const MpI& r) {
  const double l = thom::lo(x), h = thom::hi(x);
  if (std::isnan(l) || std::isnan(h) || mpfr_nan_p(r.lo.get()) || mpfr_nan_p(r.hi.get()))
    return false;
  return mpfr_cmp_d(r.lo.get(), l) >= 0 && mpfr_cmp_d(r.hi.get(), h) <= 0;
}

std::string str(const MpI& r) {
  char* s = nullptr;
  mpfr_asprintf(&s, "[%.25Rg, %.25Rg]", r.lo.get(), r.hi.get());
  std::string out(s);
  mpfr_free_str(s);
  return out;
}

std::string str(const thom::Interval& x) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "[%a, %a] = [%.17g, %.17g]", thom::lo(x), thom::hi(x),
                thom::lo(x), thom::hi(x));
  return buf;
}

double to_double(const Mp& v, mpfr_rnd_t rnd) { return mpfr_get_d(v.get(), rnd); }

}  // namespace thom_test
