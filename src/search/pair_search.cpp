#include "search/pair_search.hpp"

#include <cmath>

#include "arith/constants.hpp"
#include "search/deep_attack.hpp"
#include "search/newton_branch.hpp"
#include "search/pair_test.hpp"

namespace thom {

double torus_gap_sup(const Interval& d) {
  const double pi_hi = hi(pi_interval());
  if (!(width(d) < kTwoPi)) return pi_hi;
  // d − 2πk for the k that centres it; the gap to 2πZ of t ∈ [−π, π] is |t|.
  const double k = std::round(mid(d) / kTwoPi);
  const Interval t = d - Interval(k) * two_pi_interval();
  if (lo(t) <= -pi_hi || hi(t) >= pi_hi) return pi_hi;
  return std::min(mag(t), pi_hi);
}

PairProblem::PairProblem(const PairSystem& system, const MapReadings& map, const SingularCover& cover,
                         const JointDomain& domain, const SearchSettings& settings)
    : sys_(system), map_(map), cover_(cover), domain_(domain), settings_(settings) {
  const Box<2> j = domain.box();
  limit_ = Box<4>(j(0), j(1), j(0), j(1));
}

bool pair_box_excluded(const Box<4>& x, const JointDomain& domain, const SingularCover& cover,
                       const MapReadings& map, const Deviations* deviation, double near) {
  const Box<2> a(x(0), x(1)), b(x(2), x(3));
  // Unordered pairs: keep θ2(a) ≤ θ2(b) (the pairs on θ2(a) = θ2(b) may come twice).
  if (lo(a(0)) > hi(b(0))) return true;
  // Entirely near the diagonal: the ball system's part.
  if (torus_gap_sup(b(0) - a(0)) < near && torus_gap_sup(b(1) - a(1)) < near) return true;
  if (domain.locate_band(a) == Where::Inside || domain.locate_band(b) == Where::Inside) return true;
  return pair_excluded(cover, map, a, b, deviation);
}

void PairProblem::step(const Box<4>& x, std::vector<Box<4>>& children, SearchStats& stats, bool deep) {
  if (pair_box_excluded(x, domain_, cover_, map_)) {
    ++stats.excluded;
    return;
  }
  IVector<4> v;
  IMatrix<4> jac;
  sys_.evaluate(x, &v, &jac);
  if (!box_contains_zero<4>(v)) {
    ++stats.excluded;
    return;
  }
  const double precision = settings_.node_precision, floor = settings_.floor_below(precision);
  newton_or_bisect<4>(sys_, x, jac, limit_, settings_.newton, deep ? floor : precision, children, stats,
                      [&](const Box<4>& u) { certify(u, stats); },
                      [&](const Box<4>& y) { at_limit(*this, y, stats, deep, precision, floor); },
                      settings_.over_parameter_box ? &undecided : nullptr);
}

void PairProblem::certify(const Box<4>& unique, SearchStats& stats) {
  const Box<4> tight = tighten<4>(sys_, unique, settings_.newton);
  ++stats.solutions;
  roots.push_back({unique, tight});
}

}  // namespace thom
