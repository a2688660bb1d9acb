#include "search/cusp_continuation.hpp"

#include "arith/constants.hpp"
#include "arith/interval_eigen.hpp"
#include "newton/interval_newton.hpp"
#include "search/continuation_branch.hpp"
#include "search/line_roots.hpp"

namespace thom {
namespace {

bool may_vanish(const IVector<2>& f) { return contains_zero(f(0)) && contains_zero(f(1)); }

// Where a box meets an internal-motion line (det Df = p_x·σ), the roots of H = Df·w on
// the line stay on it: there H = (∂f/∂θ3)·w2, so with ∂f/∂θ3 ≠ 0 they are the zeros of
// w2 = ∂σ/∂θ2 along the line — none when w2 ≠ 0, else regular roots of the system
// (w2, p_x), whose Jacobian is triangular: ∂w2/∂θ2 ≠ 0 and ∂p_x/∂θ3 ≠ 0. With
// `tangency_free` (node counts) the curve {σ = 0} must also never touch the line
// tangentially (σ = w2 = 0 on it): w2 ≠ 0, or σ ≠ 0 where the box meets the line.
bool line_roots_stay(const CuspSystem::OnSubBox& sys, const Box<2>& x, const CuspSystem::Reading& rd,
                     const CuspSystem::LineReading& lines, bool tangency_free) {
  const bool col2_nonzero = !contains_zero(rd.df(0, 1)) || !contains_zero(rd.df(1, 1));
  if (!col2_nonzero) return false;
  if (!contains_zero(rd.w(1))) return true;
  if (contains_zero(lines.dw2) || contains_zero(lines.dpx)) return false;
  return !tangency_free || sigma_off_lines(sys, x);
}

// Off the lines, or the roots on them stay on them (above).
bool lines_settled(const CuspSystem::OnSubBox& sys, const Box<2>& x, const CuspSystem::Reading& rd,
                   bool tangency_free) {
  if (!sys.det_factors()) return true;
  const CuspSystem::LineReading lines = sys.read_lines(x);
  return !contains_zero(lines.px) || line_roots_stay(sys, x, rd, lines, tangency_free);
}

}  // namespace

bool covers_circle(const Interval& theta) {
  UpwardRounding up;
  return lo(Interval(hi(theta)) - Interval(lo(theta))) >= hi(two_pi_interval());
}

CuspContinuationProblem::CuspContinuationProblem(SubCellSystems& cell_systems, const Parameters& cell,
                                                 const Swept& swept, double precision, bool smooth_singular_set)
    : sys_(cell_systems), cell_(cell), swept_(swept), precision_(precision), smooth_(smooth_singular_set) {}

CuspContinuationProblem::BoxType CuspContinuationProblem::whole(const Box<2>& joint, const Parameters& cell,
                                                                const Swept& swept) {
  return with_parameters<2>(joint, cell, swept);
}

void CuspContinuationProblem::process(const BoxType& b, std::vector<BoxType>& children, SearchStats& stats) {
  const Parameters p = parameters_at(cell_, swept_, b);
  const CuspSystem::OnSubBox sys(sys_.at(p).cusp(), p);
  const Box<2> x = variables_of<2>(b);
  const CuspSystem::Reading rd = sys.read(x);
  if (!may_vanish(rd.F)) {
    ++stats.excluded;
    return;
  }
  // Settled (the header's cases, for every parameter of the box): (b) σ ≠ 0, no cusp
  // here; (c) every root is regular with Df ≠ 0 (and w ≠ 0 for node counts: {σ = 0} is
  // smooth), and off the lines or, where the box meets a line, the roots on it stay on it.
  if (!contains_zero(rd.sigma)) {
    ++stats.excluded;
    return;
  }
  const IMatrix<2> jac = sys.jacobian(x);
  bool df_nonzero = false;
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) df_nonzero = df_nonzero || !contains_zero(rd.df(i, k));
  const bool w_nonzero = !contains_zero(rd.w(0)) || !contains_zero(rd.w(1));
  if (df_nonzero && (!smooth_ || w_nonzero) && regular<2>(jac) && lines_settled(sys, x, rd, smooth_)) {
    ++stats.excluded;  // settled: nothing here can change the count
    return;
  }
  contract_or_bisect<2>(sys, b, jac, precision_, children, undecided, stats);
}

}  // namespace thom
