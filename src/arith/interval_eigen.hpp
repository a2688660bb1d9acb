// Interval as an Eigen scalar: sums and products of interval matrices only. Eigen's
// decompositions pivot on comparisons that are undecidable for intervals, so thom never
// calls them on interval matrices (the preconditioner is inverted in double).
#pragma once

#include <Eigen/Core>

#include "arith/interval.hpp"

namespace Eigen {
template <>
struct NumTraits<thom::Interval> : GenericNumTraits<thom::Interval> {
  using Real = thom::Interval;
  using NonInteger = thom::Interval;
  using Nested = thom::Interval;
  using Literal = thom::Interval;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 4,
    MulCost = 8
  };
};
}  // namespace Eigen

namespace thom {

template <int N>
using IVector = Eigen::Matrix<Interval, N, 1>;
template <int N>
using IMatrix = Eigen::Matrix<Interval, N, N>;

/// Point matrix times interval vector, in interval arithmetic (every product rounded
/// outward, which Eigen's mixed-scalar product would not do).
template <int N>
IVector<N> mul(const Eigen::Matrix<double, N, N>& a, const IVector<N>& x) {
  IVector<N> y;
  for (int i = 0; i < N; ++i) {
    Interval s(0.0);
    for (int j = 0; j < N; ++j) s += Interval(a(i, j)) * x(j);
    y(i) = s;
  }
  return y;
}

template <int N>
IMatrix<N> mul(const Eigen::Matrix<double, N, N>& a, const IMatrix<N>& b) {
  IMatrix<N> c;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      Interval s(0.0);
      for (int k = 0; k < N; ++k) s += Interval(a(i, k)) * b(k, j);
      c(i, j) = s;
    }
  return c;
}

template <int N>
Eigen::Matrix<double, N, N> midpoint(const IMatrix<N>& m) {
  Eigen::Matrix<double, N, N> r;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) r(i, j) = mid(m(i, j));
  return r;
}

}  // namespace thom
