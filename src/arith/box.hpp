// Boxes: vectors of intervals, with the set operations the solvers use.
#pragma once

#include <Eigen/Core>

#include "arith/interval_eigen.hpp"

namespace thom {

template <int N>
using Box = IVector<N>;
template <int N>
using Point = Eigen::Matrix<double, N, 1>;

template <int N>
Point<N> midpoint(const Box<N>& x) {
  Point<N> m;
  for (int i = 0; i < N; ++i) m(i) = mid(x(i));
  return m;
}

template <int N>
Box<N> point_box(const Point<N>& p) {
  Box<N> b;
  for (int i = 0; i < N; ++i) b(i) = Interval(p(i));
  return b;
}

template <int N>
double max_width(const Box<N>& x) {
  double w = 0.0;
  for (int i = 0; i < N; ++i) w = std::max(w, width(x(i)));
  return w;
}

template <int N>
bool box_intersect(const Box<N>& a, const Box<N>& b, Box<N>& out) {
  for (int i = 0; i < N; ++i)
    if (!intersect(a(i), b(i), out(i))) return false;
  return true;
}

template <int N>
bool box_subset(const Box<N>& a, const Box<N>& b) {
  for (int i = 0; i < N; ++i)
    if (!subset(a(i), b(i))) return false;
  return true;
}

/// a lies in the interior of b.
template <int N>
bool box_strict_subset(const Box<N>& a, const Box<N>& b) {
  for (int i = 0; i < N; ++i)
    if (!strict_subset(a(i), b(i))) return false;
  return true;
}

template <int N>
bool box_overlaps(const Box<N>& a, const Box<N>& b) {
  for (int i = 0; i < N; ++i)
    if (!overlaps(a(i), b(i))) return false;
  return true;
}

template <int N>
Box<N> box_hull(const Box<N>& a, const Box<N>& b) {
  Box<N> h;
  for (int i = 0; i < N; ++i) h(i) = hull(a(i), b(i));
  return h;
}

template <int N>
bool box_contains_zero(const Box<N>& x) {
  for (int i = 0; i < N; ++i)
    if (!contains_zero(x(i))) return false;
  return true;
}

/// The two halves of x cut at the midpoint of coordinate i.
template <int N>
std::pair<Box<N>, Box<N>> bisect(const Box<N>& x, int i) {
  const double m = mid(x(i));
  Box<N> a = x, b = x;
  a(i) = Interval(lo(x(i)), m, true);
  b(i) = Interval(m, hi(x(i)), true);
  return {a, b};
}

}  // namespace thom
