// The mean-value form re-centred on each box: F(X) ⊂ F(c) + F'(X)·(X − c), c ∈ X. On
// small boxes it is far tighter than the natural extension of a trigonometric
// polynomial, whose terms' ranges add up however much they cancel (near-internal motion
// and near-degenerate designs: large coefficients, tiny values). Unlike the Newton
// operators it divides by nothing, so it also excludes boxes where F' is singular or
// nearly so: near a singular or non-isolated set of near-roots.
#pragma once

#include "arith/box.hpp"

namespace thom {

/// The mean-value form of one function g about c: g(c) + ∇g(X)·(X − c), with `at_c` an
/// enclosure of g(c), `grad` of ∇g over X and `d` = X − c.
template <int N, class Row>
Interval mean_value_form(const Interval& at_c, const Row& grad, const Box<N>& d) {
  Interval s = at_c;
  for (int j = 0; j < N; ++j) s += grad(j) * d(j);
  return s;
}

/// Some row i of the form excludes 0: 0 ∉ at_c(i) + slope(i, ·)·d. At a root x of X,
/// 0 = F(c) + M·(x − c) with each row of M a gradient at some point of X (the mean value
/// theorem, row by row), so these rows, or any fixed combination of them (a
/// preconditioner's rows: at_c = Y·F(c), slope = Y·F'(X)), hold 0.
template <int N>
bool mean_value_excludes(const IVector<N>& at_c, const IMatrix<N>& slope, const Box<N>& d) {
  for (int i = 0; i < N; ++i)
    if (!contains_zero(mean_value_form<N>(at_c(i), slope.row(i), d))) return true;
  return false;
}

}  // namespace thom
