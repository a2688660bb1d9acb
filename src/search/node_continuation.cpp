#include "search/node_continuation.hpp"

#include "search/ball_domain.hpp"
#include "search/continuation_branch.hpp"
#include "search/line_roots.hpp"
#include "search/node_search.hpp"
#include "search/pair_search.hpp"
#include "systems/pair_system.hpp"

namespace thom {
namespace {

// Either point of the pair may lie on the border of J.
bool meets_border(const JointDomain& domain, const Box<2>& a, const Box<2>& b) {
  return domain.meets_border(a) || domain.meets_border(b);
}

}  // namespace

BallContinuationProblem::BallContinuationProblem(SubCellSystems& cell, const Parameters& params,
                                                 const Swept& swept, double precision)
    : cell_(cell), params_(params), swept_(swept), precision_(precision) {}

BallContinuationProblem::BoxType BallContinuationProblem::whole(const Box<4>& ball_domain, const Parameters& cell,
                                                                const Swept& swept) {
  return with_parameters<4>(ball_domain, cell, swept);
}

void BallContinuationProblem::process(const BoxType& b, std::vector<BoxType>& children, SearchStats& stats) {
  const Parameters p = parameters_at(params_, swept_, b);
  const CellSystems cell = cell_.at(p);
  const Deviations dev = cell.systems.readings.deviations(p);
  const Box<4> x = variables_of<4>(b);
  if (ball_box_excluded(x, cell.domain, cell.cover, cell.systems.readings, &dev)) {
    ++stats.excluded;
    return;
  }
  const BallSystem::OnSubBox sys(cell.systems.ball, p);
  IVector<4> v;
  IMatrix<4> jac;
  sys.evaluate(x, &v, &jac);
  if (!box_contains_zero<4>(v)) {
    ++stats.excluded;
    return;
  }
  Box<2> plus, minus;
  pair_points(x, plus, minus);
  // The line tests read the cusp system, built for the sub-box only when first needed.
  // A pair with a point on the border of J is settled only without a root: it may leave J.
  if (!meets_border(cell.domain, plus, minus) && regular<4>(jac) &&
      line_pairs_stay(CuspSystem::OnSubBox(cell.cusp(), p), plus, minus)) {
    ++stats.excluded;  // settled: every root here is regular, for every parameter
    return;
  }
  contract_or_bisect<4>(sys, b, jac, precision_, children, undecided, stats);
}

PairContinuationProblem::PairContinuationProblem(SubCellSystems& cell, const Parameters& params,
                                                 const Swept& swept, double precision, bool mirror)
    : cell_(cell), params_(params), swept_(swept), precision_(precision), mirror_(mirror) {}

void PairContinuationProblem::process(const BoxType& b, std::vector<BoxType>& children, SearchStats& stats) {
  if (mirror_ && mirror_half_excluded(b(0), b(2))) {
    ++stats.excluded;  // the mirror images of pairs searched elsewhere
    return;
  }
  const Parameters p = parameters_at(params_, swept_, b);
  const CellSystems cell = cell_.at(p);
  const Deviations dev = cell.systems.readings.deviations(p);
  const Box<4> x = variables_of<4>(b);
  // Pairs within kBallCoverage have a lift in the ball search's domain: its part.
  if (pair_box_excluded(x, cell.domain, cell.cover, cell.systems.readings, &dev, kBallCoverage)) {
    ++stats.excluded;
    return;
  }
  const PairSystem sys(cell.systems.readings, dev);
  IVector<4> v;
  IMatrix<4> jac;
  sys.evaluate(x, &v, &jac);
  if (!box_contains_zero<4>(v)) {
    ++stats.excluded;
    return;
  }
  const Box<2> a(x(0), x(1)), b2(x(2), x(3));
  if (!meets_border(cell.domain, a, b2) && regular<4>(jac) &&
      line_pairs_stay(CuspSystem::OnSubBox(cell.cusp(), p), a, b2)) {
    ++stats.excluded;
    return;
  }
  contract_or_bisect<4>(sys, b, jac, precision_, children, undecided, stats);
}

}  // namespace thom
