// Adaptive depth: a search's precision is where it may start to give up, not where it
// must. A box narrower than the precision that no test settled is attacked further,
// alone, by the same steps, down to the floor ([search] floor): ill-conditioned roots
// (interval Newton contracts only on boxes far narrower than the precision), roots close
// together and the spurious roots near them are decided there.
//
// The attack is a breadth-first search inside the box, so the box's fate depends on the
// box alone, never on where the work is cut or who runs it. It gives up when the
// undecided part keeps growing as it is cut — a curve or surface of near-roots (a
// degenerate design or one very near it), which deeper boxes only multiply — or passes
// a budget of boxes: the hull of what is left is then reported at the precision
// (Undecided::AtPrecision). What reaches the floor is reported there (AtFloor).
#pragma once

#include <cstddef>
#include <vector>

#include "search/records.hpp"
#include "search/stats.hpp"

namespace thom {

/// Boxes one attack may process.
constexpr std::size_t kAttackBudget = 4096;
/// Live boxes (one generation of the breadth-first search) beyond which an attack gives
/// up: an isolated root, however ill-conditioned, keeps far fewer.
constexpr std::size_t kAttackWidth = 256;

/// `Problem` has `void step(const BoxType&, std::vector<BoxType>& children, SearchStats&,
/// bool deep)` (deep: down to the floor, reporting AtFloor there) and its `undecided`.
template <class Problem>
void attack_below_precision(Problem& p, const typename Problem::BoxType& x, SearchStats& stats) {
  using B = typename Problem::BoxType;
  constexpr int N = B::RowsAtCompileTime;
  std::vector<B> live = {x}, next;
  std::size_t spent = 0;
  while (!live.empty()) {
    if (spent + live.size() > kAttackBudget || live.size() > kAttackWidth) {
      B hull = live.front();
      for (const B& b : live) hull = box_hull<N>(hull, b);
      ++stats.indeterminate;
      p.undecided.push_back({hull, Undecided::AtPrecision});
      return;
    }
    next.clear();
    for (const B& b : live) {
      p.step(b, next, stats, true);
      ++stats.boxes;
    }
    spent += live.size();
    live.swap(next);
  }
}

/// What a problem's step does with a box narrower than its limit: at the precision (not
/// `deep`) the attack, unless the floor is no finer than the precision (then, as at the
/// floor, the box is undecided).
template <class Problem>
void at_limit(Problem& p, const typename Problem::BoxType& y, SearchStats& stats, bool deep, double precision,
              double floor) {
  if (!deep && floor < precision) {
    attack_below_precision(p, y, stats);
    return;
  }
  ++stats.indeterminate;
  p.undecided.push_back({y, deep ? Undecided::AtFloor : Undecided::AtPrecision});
}

}  // namespace thom
