#include "search/node_continuation.hpp"

#include "search/ball_domain.hpp"
#include "search/continuation_branch.hpp"
#include "search/line_roots.hpp"
#include "search/node_search.hpp"
#include "search/pair_search.hpp"
#include "systems/pair_system.hpp"

namespace thom {

Box<6> with_parameters(const Box<4>& x, const Parameters& cell, std::array<int, 2> swept) {
  Box<6> b;
  b.head<4>() = x;
  b(4) = cell[swept[0]];
  b(5) = swept[1] >= 0 ? cell[swept[1]] : Interval(0.0);
  return b;
}

BallContinuationProblem::BallContinuationProblem(SubCellSystems& cell, const Parameters& params,
                                                 std::array<int, 2> swept, double precision)
    : cell_(cell), params_(params), swept_(swept), precision_(precision) {}

Box<6> BallContinuationProblem::whole(const Box<4>& ball_domain, const Parameters& cell, std::array<int, 2> swept) {
  return with_parameters(ball_domain, cell, swept);
}

void BallContinuationProblem::process(const Box<6>& b, std::vector<Box<6>>& children, SearchStats& stats) {
  const Parameters p = parameters_at(params_, swept_, b);
  const CellSystems cell = cell_.at(p);
  const Deviations dev = cell.readings.deviations(p);
  const Box<4> x = variables_of<4>(b);
  if (ball_box_excluded(x, cell.domain, cell.cover, cell.readings, &dev)) {
    ++stats.excluded;
    return;
  }
  const BallSystem::OnSubBox sys(cell.ball, p);
  IVector<4> v;
  IMatrix<4> jac;
  sys.evaluate(x, &v, &jac);
  if (!box_contains_zero<4>(v)) {
    ++stats.excluded;
    return;
  }
  Box<2> plus, minus;
  pair_points(x, plus, minus);
  const CuspSystem::OnSubBox lines(cell.cusp, p);
  if (regular<4>(jac) && line_pairs_stay(lines, plus, minus)) {
    ++stats.excluded;  // settled: every root here is regular, for every parameter
    return;
  }
  contract_or_bisect<4>(sys, b, jac, precision_, children, undecided, stats);
}

PairContinuationProblem::PairContinuationProblem(SubCellSystems& cell, const Parameters& params,
                                                 std::array<int, 2> swept, double precision)
    : cell_(cell), params_(params), swept_(swept), precision_(precision) {}

void PairContinuationProblem::process(const Box<6>& b, std::vector<Box<6>>& children, SearchStats& stats) {
  const Parameters p = parameters_at(params_, swept_, b);
  const CellSystems cell = cell_.at(p);
  const Deviations dev = cell.readings.deviations(p);
  const Box<4> x = variables_of<4>(b);
  // Pairs within kBallCoverage have a lift in the ball search's domain: its part.
  if (pair_box_excluded(x, cell.domain, cell.cover, cell.readings, &dev, kBallCoverage)) {
    ++stats.excluded;
    return;
  }
  const PairSystem sys(cell.readings, dev);
  IVector<4> v;
  IMatrix<4> jac;
  sys.evaluate(x, &v, &jac);
  if (!box_contains_zero<4>(v)) {
    ++stats.excluded;
    return;
  }
  const CuspSystem::OnSubBox lines(cell.cusp, p);
  if (regular<4>(jac) && line_pairs_stay(lines, Box<2>(x(0), x(1)), Box<2>(x(2), x(3)))) {
    ++stats.excluded;
    return;
  }
  contract_or_bisect<4>(sys, b, jac, precision_, children, undecided, stats);
}

}  // namespace thom
