// The branching step the searches share once a box passed their cheap exclusion tests:
// one interval Newton step, with the mean-value form's exclusions (mean_value.hpp)
// (empty: excluded; unique: certify; a good contraction: keep the contracted box),
// ε-inflation near a root (the root often sits on the border), then bisection along the
// largest smear — or, for a box narrower than `limit_width`, `at_limit` (the attack
// below the precision, deep_attack.hpp, or the floor) (src/DESIGN.md §Branch and bound).
// Over a parameter box (`motion` set) a box narrower than the motion of its root is not
// cut either: it goes to `motion` as Undecided::RootMotion.
#pragma once

#include <vector>

#include "newton/interval_newton.hpp"
#include "search/records.hpp"
#include "search/smear_direction.hpp"
#include "search/stats.hpp"

namespace thom {

template <int N, class Certify, class AtLimit>
void newton_or_bisect(const SquareSystem<N>& sys, const Box<N>& x, const IMatrix<N>& jac, const Box<N>& limit,
                      NewtonOperator op, double limit_width, std::vector<Box<N>>& children, SearchStats& stats,
                      Certify certify, AtLimit at_limit, std::vector<UndecidedBox<N>>* motion = nullptr) {
  ++stats.newton_calls;
  const NewtonResult<N> nr = newton_step<N>(sys, x, jac, op);
  switch (nr.verdict) {
    case NewtonVerdict::Empty:
      ++stats.excluded;
      return;
    case NewtonVerdict::Unique:
      certify(nr.box);
      return;
    case NewtonVerdict::Contracted:
      if (max_width<N>(nr.box) < 0.5 * max_width<N>(x)) {
        children.push_back(nr.box);
        return;
      }
      break;
    case NewtonVerdict::Stalled:
      break;
  }
  const Box<N>& y = nr.box;
  if (max_width<N>(y) < 1e-2) {
    Box<N> u;
    ++stats.newton_calls;
    if (prove_by_inflation<N>(sys, y, limit, op, u)) {
      certify(u);  // u may reach beyond y: roots found twice are merged when resolved
      return;
    }
  }
  if (max_width<N>(y) < limit_width) {
    at_limit(y);
    return;
  }
  if (motion && nr.root_moves_more) {
    ++stats.indeterminate;
    motion->push_back({y, Undecided::RootMotion});
    return;
  }
  ++stats.bisections;
  const auto halves = bisect<N>(y, smear_direction<N>(jac, y));
  children.push_back(halves.first);
  children.push_back(halves.second);
}

}  // namespace thom
