// The independent reference of the arith tests: intervals of MPFR numbers whose every
// operation rounds the lower bound down and the upper bound up, so an MpI always encloses
// the exact real (or set of reals) it stands for. sin and cos give the exact range of an
// interval (endpoint values plus the ±1 of every extremum inside, decided against a
// bracket of π), so they can judge thom's ranges, not only its point values.
// Nothing here uses the FPU: MPFR rounds in software, whatever the FPU mode.
#pragma once

#include <mpfr.h>

#include <string>

#include "arith/interval.hpp"

namespace thom_test {

inline constexpr mpfr_prec_t kRefPrec = 256;

/// An mpfr_t that cleans up after itself.
class Mp {
 public:
  explicit Mp(mpfr_prec_t prec = kRefPrec) { mpfr_init2(v_, prec); }
  /// Exact: a double fits in any precision ≥ 53.
  Mp(double d, mpfr_prec_t prec);
  Mp(const Mp& o);
  Mp& operator=(const Mp& o);
  ~Mp() { mpfr_clear(v_); }

  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  mpfr_prec_t prec() const { return mpfr_get_prec(v_); }

 private:
  mpfr_t v_;
};

/// A closed interval [lo, hi] of MPFR numbers. Results take the largest operand precision.
struct MpI {
  Mp lo, hi;

  explicit MpI(mpfr_prec_t prec = kRefPrec) : lo(prec), hi(prec) {}
  MpI(const Mp& l, const Mp& h);
  static MpI point(double d, mpfr_prec_t prec = kRefPrec);
  static MpI point(const Mp& v) { return MpI(v, v); }
  mpfr_prec_t prec() const { return lo.prec(); }
};

MpI operator+(const MpI& a, const MpI& b);
MpI operator-(const MpI& a, const MpI& b);
MpI operator-(const MpI& a);
MpI operator*(const MpI& a, const MpI& b);
MpI operator*(double k, const MpI& a);
/// Throws std::domain_error when b contains 0.
MpI operator/(const MpI& a, const MpI& b);

MpI hull(const MpI& a, const MpI& b);
/// √ of a ∩ [0, ∞); throws when a < 0 entirely.
MpI sqrt(const MpI& a);
/// Exact ranges {sin x : x ∈ a}, {cos x : x ∈ a}, rounded outward.
MpI sin(const MpI& a);
MpI cos(const MpI& a);
/// cosh and sinh on a ⊂ [0, ∞), where both increase.
MpI cosh_nonneg(const MpI& a);
MpI sinh_nonneg(const MpI& a);

/// +1 when a > 0, −1 when a < 0, 0 when a contains 0.
int sign(const MpI& a);
bool contains_zero(const MpI& a);

/// Number of times sin/cos could not decide from the π bracket whether an extremum lies in
/// the argument; it was then counted as inside (which only demands more of thom).
long long& undecided_extrema();

/// Every real of r lies in x (exact comparisons; NaN bounds never enclose).
bool encloses(const thom::Interval& x, const MpI& r);

std::string str(const MpI& r);
std::string str(const thom::Interval& x);

/// The rounding of the exact value v to double in the given direction.
double to_double(const Mp& v, mpfr_rnd_t rnd);

}  // namespace thom_test
