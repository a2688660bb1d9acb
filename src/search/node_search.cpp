#include "search/node_search.hpp"

#include "search/ball_domain.hpp"
#include "search/deep_attack.hpp"
#include "search/newton_branch.hpp"
#include "search/pair_test.hpp"

namespace thom {

NodeProblem::NodeProblem(const BallSystem& ball, const MapReadings& map, const SingularCover& cover,
                         const JointDomain& domain, const SearchSettings& settings)
    : ball_(ball), map_(map), cover_(cover), domain_(domain), settings_(settings), limit_(BallDomain::box()) {}

bool ball_box_excluded(const Box<4>& x, const JointDomain& domain, const SingularCover& cover,
                       const MapReadings& map, const Deviations* deviation) {
  Box<2> plus, minus;
  if (!pair_points(x, plus, minus)) return true;  // only r < 0: complex pairs
  // x+ − x− = 2√r u must stay in the square of lifts (other lifts are the same pairs).
  const double dmax = BallDomain::max_difference();
  for (int i = 0; i < 2; ++i)
    if (mig(plus(i) - minus(i)) > dmax) return true;
  if (domain.locate(plus) == Where::Outside || domain.locate(minus) == Where::Outside) return true;
  if (domain.locate_band(plus) == Where::Inside || domain.locate_band(minus) == Where::Inside) return true;
  return pair_excluded(cover, map, plus, minus, deviation);
}

void NodeProblem::step(const Box<4>& x, std::vector<Box<4>>& children, SearchStats& stats, bool deep) {
  if (ball_box_excluded(x, domain_, cover_, map_)) {
    ++stats.excluded;
    return;
  }
  IVector<4> v;
  IMatrix<4> jac;
  ball_.evaluate(x, &v, &jac);
  for (int i = 0; i < 4; ++i)
    if (!contains_zero(v(i))) {
      ++stats.excluded;
      return;
    }
  const double precision = settings_.node_precision, floor = settings_.floor_below(precision);
  newton_or_bisect<4>(ball_, x, jac, limit_, settings_.newton, deep ? floor : precision, children, stats,
                      [&](const Box<4>& u) { certify(u, stats); },
                      [&](const Box<4>& y) { at_limit(*this, y, stats, deep, precision, floor); },
                      settings_.over_parameter_box ? &undecided : nullptr);
}

void NodeProblem::certify(const Box<4>& unique, SearchStats& stats) {
  const Box<4> tight = tighten<4>(ball_, unique, settings_.newton);
  if (hi(tight(kR)) < 0.0) return;  // a complex-conjugate pair: no real node
  ++stats.solutions;
  roots.push_back({unique, tight});
}

}  // namespace thom
