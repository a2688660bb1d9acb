// The interval type of thom and the few helpers the solver needs on it.
// All operations assume the rounding mode is upward (see rounding.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/numeric/interval.hpp>

#include "arith/rounding.hpp"

namespace thom {

namespace ivl = boost::numeric::interval_lib;

/// Boost's rounding control for double, minus the volatile store it does after every
/// operation: that store exists to drop x87 excess precision, and x86-64 computes doubles
/// in SSE registers, which have none. -frounding-math keeps the compiler from folding or
/// reordering across the dynamic rounding mode (e.g. −((−a)·b) into a·b).
struct SseRoundingControl : ivl::rounding_control<double> {
  static double force_rounding(double r) { return r; }
  template <class T>
  static double to_int(const T& r) { return ivl::rounding_control<double>::to_int(r); }
};
static_assert(sizeof(double) == 8 && std::numeric_limits<double>::is_iec559);
#if !defined(__x86_64__) && !defined(__aarch64__)
#error "thom's interval rounding assumes a platform without excess precision"
#endif

using Interval = boost::numeric::interval<
    double, ivl::policies<ivl::save_state_nothing<ivl::rounded_arith_opp<double, SseRoundingControl>>,
                          ivl::checking_base<double>>>;

inline double lo(const Interval& x) { return x.lower(); }
inline double hi(const Interval& x) { return x.upper(); }

/// A point of x, close to its centre (any rounding is fine: it only has to lie in x).
inline double mid(const Interval& x) {
  const double m = 0.5 * x.lower() + 0.5 * x.upper();
  return std::clamp(m, x.lower(), x.upper());
}

/// Upper bound of hi - lo.
inline double width(const Interval& x) { return boost::numeric::width(x); }

/// Upper bound of max |x - c| over x, for a point c of x.
inline double radius_about(const Interval& x, double c) {
  return std::max(c - x.lower(), x.upper() - c);  // rounded upward
}

inline Interval hull(const Interval& a, const Interval& b) {
  return Interval(std::min(a.lower(), b.lower()), std::max(a.upper(), b.upper()), true);
}

/// a ∩ b into out; false when they are disjoint.
inline bool intersect(const Interval& a, const Interval& b, Interval& out) {
  const double l = std::max(a.lower(), b.lower());
  const double h = std::min(a.upper(), b.upper());
  if (l > h) return false;
  out = Interval(l, h, true);
  return true;
}

/// Two enclosures of one real range combined: their intersection (the first if rounding
/// made them disjoint, which exact arithmetic excludes).
inline Interval narrower(const Interval& a, const Interval& b) {
  Interval r;
  return intersect(a, b, r) ? r : a;
}

inline bool contains(const Interval& x, double v) { return x.lower() <= v && v <= x.upper(); }
inline bool contains_zero(const Interval& x) { return x.lower() <= 0.0 && 0.0 <= x.upper(); }
inline bool subset(const Interval& a, const Interval& b) {
  return b.lower() <= a.lower() && a.upper() <= b.upper();
}
/// a lies in the interior of b.
inline bool strict_subset(const Interval& a, const Interval& b) {
  return b.lower() < a.lower() && a.upper() < b.upper();
}
inline bool overlaps(const Interval& a, const Interval& b) {
  return a.lower() <= b.upper() && b.lower() <= a.upper();
}
inline bool certainly_positive(const Interval& x) { return x.lower() > 0.0; }
inline bool certainly_negative(const Interval& x) { return x.upper() < 0.0; }

/// Largest |v| over x.
inline double mag(const Interval& x) { return std::max(-x.lower(), x.upper()); }
/// Smallest |v| over x.
inline double mig(const Interval& x) {
  if (x.lower() > 0.0) return x.lower();
  if (x.upper() < 0.0) return -x.upper();
  return 0.0;
}

inline Interval sqr(const Interval& x) { return boost::numeric::square(x); }

/// √x over x ∩ [0, ∞) without switching the rounding mode: the upward square root of
/// the lower bound, moved one ulp down, is a lower bound of the exact root.
inline Interval sqrt_nonneg(const Interval& x) {
  const double l = x.lower() <= 0.0 ? 0.0 : std::nextafter(std::sqrt(x.lower()), 0.0);
  const double h = x.upper() <= 0.0 ? 0.0 : std::sqrt(x.upper());
  return Interval(l, h, true);
}

/// [-r, r].
inline Interval symmetric(double r) { return Interval(-r, r, true); }

}  // namespace thom
