// What the continuation searches (cusp_continuation.hpp, node_continuation.hpp) share.
// Their boxes are (x, q): x the N variables of a square system, q the wide parameters of
// the cell swept as coordinates (swept.hpp). A box that no test settles is
// contracted by interval Newton over its parameter sub-box (no root for any of its
// parameters outside N(x)), or bisected — parameters weighted against the variables —
// and reported at the precision: there, for some parameter, a root may be singular and
// the count may change (Undecided::Bifurcation). src/DESIGN.md §Continuation.
#pragma once

#include <vector>

#include "model/parameters.hpp"
#include "newton/interval_newton.hpp"
#include "search/records.hpp"
#include "search/stats.hpp"
#include "search/swept.hpp"

namespace thom {

/// Parameter widths count this much against variable widths when choosing the
/// coordinate to bisect and at the precision. A tuning constant: it changes how many
/// boxes a proof takes and which cells are proved at a given precision, never what a
/// proof shows. Below 1 the variables are cut first; much lower, and parameter boxes
/// reach the precision while still too wide to be proved. Cutting parameters pays since
/// their sub-boxes get systems of their own (sub_cell.hpp).
constexpr double kParameterWeight = 0.8;

/// Every matrix of `a` is nonsingular: with Y the Newton preconditioner (any nonsingular
/// Y would do: Y·a regular ⇒ a regular), ‖I − Y·a‖∞ < 1 — or, in 2-D, det a ∌ 0 or
/// det(Y·a) ∌ 0.
template <int N>
bool regular(const IMatrix<N>& a);

/// The tail of every continuation search's step, on a box that none of its tests
/// settled: `sys` is the system on the box's parameter sub-box, `jac` its Jacobian.
template <int N>
void contract_or_bisect(const SquareSystem<N>& sys, const Box<N + kSwept>& b, const IMatrix<N>& jac, double precision,
                        std::vector<Box<N + kSwept>>& children, std::vector<UndecidedBox<N>>& undecided, SearchStats& stats) {
  const Box<N> x = variables_of<N>(b);
  ++stats.newton_calls;
  const NewtonResult<N> nr = newton_step<N>(sys, x, jac, NewtonOperator::HansenSengupta);
  if (nr.verdict == NewtonVerdict::Empty) {
    ++stats.excluded;
    return;
  }
  Box<N + kSwept> y = b;
  y.template head<N>() = nr.box;
  if (max_width<N>(nr.box) < 0.5 * max_width<N>(x)) {
    children.push_back(y);
    return;
  }
  int cut = 0;
  double widest = 0.0;
  for (int i = 0; i < N + kSwept; ++i) {
    const double w = width(y(i)) * (i < N ? 1.0 : kParameterWeight);
    if (w > widest) cut = i, widest = w;
  }
  if (widest < precision) {
    ++stats.indeterminate;
    undecided.push_back({nr.box, Undecided::Bifurcation});
    return;
  }
  ++stats.bisections;
  const auto halves = bisect<N + kSwept>(y, cut);
  children.push_back(halves.first);
  children.push_back(halves.second);
}

}  // namespace thom
