#include "search/cusp_continuation.hpp"

#include <cmath>

#include "arith/constants.hpp"
#include "arith/interval_eigen.hpp"
#include "newton/interval_newton.hpp"
#include "search/continuation_branch.hpp"
#include "search/line_roots.hpp"

namespace thom {
namespace {

bool may_vanish(const IVector<2>& f) { return contains_zero(f(0)) && contains_zero(f(1)); }

// {σ = 0} never touches a line tangentially in the box (σ = w2 = 0 on it): w2 ≠ 0, or
// σ ≠ 0 where the box meets the line.
bool never_tangent(const CuspSystem::OnSubBox& sys, const Box<2>& x, const CuspSystem::Reading& rd) {
  return !contains_zero(rd.w(1)) || sigma_off_lines(sys, x);
}

// Where a box meets an internal-motion line (det Df = p_x·σ), the roots of H = Df·w on
// the line stay on it: there H = (∂f/∂θ3)·w2, so with ∂f/∂θ3 ≠ 0 they are the zeros of
// w2 = ∂σ/∂θ2 along the line — none when w2 ≠ 0, else regular roots of the system
// (w2, p_x), whose Jacobian is triangular: ∂w2/∂θ2 ≠ 0 and ∂p_x/∂θ3 ≠ 0. With
// `tangency_free` (node counts) the curve {σ = 0} must also never touch the line
// tangentially (never_tangent).
bool line_roots_stay(const CuspSystem::OnSubBox& sys, const Box<2>& x, const CuspSystem::Reading& rd,
                     const CuspSystem::LineReading& lines, bool tangency_free) {
  const bool col2_nonzero = !contains_zero(rd.df(0, 1)) || !contains_zero(rd.df(1, 1));
  if (!col2_nonzero) return false;
  if (!contains_zero(rd.w(1))) return true;
  if (contains_zero(lines.dw2) || contains_zero(lines.dpx)) return false;
  return !tangency_free || never_tangent(sys, x, rd);
}

// The box's LineReading, read once, when a test first needs it (det Df factors).
class LazyLines {
 public:
  LazyLines(const CuspSystem::OnSubBox& sys, const Box<2>& x) : sys_(sys), x_(x) {}
  const CuspSystem::LineReading& get() {
    if (!read_) lines_ = sys_.read_lines(x_), read_ = true;
    return lines_;
  }

 private:
  const CuspSystem::OnSubBox& sys_;
  const Box<2>& x_;
  CuspSystem::LineReading lines_;
  bool read_ = false;
};

// Off the lines, or the roots on them stay on them (above).
bool lines_settled(const CuspSystem::OnSubBox& sys, const Box<2>& x, const CuspSystem::Reading& rd,
                   LazyLines& lines, bool tangency_free) {
  if (!sys.det_factors()) return true;
  return !contains_zero(lines.get().px) || line_roots_stay(sys, x, rd, lines.get(), tangency_free);
}

// (c') The cusps of the box as the roots of (σ, g), g = ℓ·F for a fixed vector ℓ with
// ℓ·∂f/∂θ3 ≠ 0 on the box. Where σ = 0 off the lines Df has rank one and range
// span(∂f/∂θ3), so F = α·∂f/∂θ3 and g = α·ℓ·∂f/∂θ3 vanishes exactly with F. On a line
// F = w2·∂f/∂θ3 has a root where w2 = 0 (line_roots.hpp) that sits close to a cusp
// about to meet the line, and F is ill-conditioned between the two; (σ, g) has no root
// there unless σ = 0 too, a tangency of {σ = 0} with the line, which w2 ≠ 0 or σ ≠ 0
// on the line excludes. With (σ, g) regular on the box, every point of it has ∇σ ≠ 0
// (w ≠ 0: {σ = 0} smooth) and its cusps are regular roots of (σ, g): near each, for
// every parameter, the cusps are exactly the roots of (σ, g), a graph over the
// parameters. src/DESIGN.md §Continuation.
bool cusps_regular_on_sigma(const CuspSystem::OnSubBox& sys, const Box<2>& x, const CuspSystem::Reading& rd,
                            const IMatrix<2>& jac, LazyLines& lines) {
  const double a = mid(rd.df(0, 1)), b = mid(rd.df(1, 1));
  if (!std::isfinite(a) || !std::isfinite(b)) return false;  // ℓ must be a vector
  const Interval l0(a), l1(b);
  if (contains_zero(l0 * rd.df(0, 1) + l1 * rd.df(1, 1))) return false;
  if (!contains_zero(l0 * rd.F(0) + l1 * rd.F(1))) return true;  // F ≠ 0: no cusp
  IMatrix<2> m;  // ∂(σ, g)/∂(θ2, θ3); ∇σ = (w2, −w1)
  m << rd.w(1), -rd.w(0), l0 * jac(0, 0) + l1 * jac(1, 0), l0 * jac(0, 1) + l1 * jac(1, 1);
  if (!regular<2>(m)) return false;
  if (!sys.det_factors() || !contains_zero(lines.get().px)) return true;
  return never_tangent(sys, x, rd);
}

}  // namespace

CuspContinuationProblem::CuspContinuationProblem(SubCellSystems& cell_systems, const Parameters& cell,
                                                 const Swept& swept, double precision, bool smooth_singular_set)
    : sys_(cell_systems), cell_(cell), swept_(swept), precision_(precision), smooth_(smooth_singular_set) {}

CuspContinuationProblem::BoxType CuspContinuationProblem::whole(const Box<2>& joint, const Parameters& cell,
                                                                const Swept& swept) {
  return with_parameters<2>(joint, cell, swept);
}

void CuspContinuationProblem::process(const BoxType& b, std::vector<BoxType>& children, SearchStats& stats) {
  const Parameters p = parameters_at(cell_, swept_, b);
  const CellSystems cell = sys_.at(p);
  const CuspSystem::OnSubBox sys(cell.cusp(), p);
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
  // On the border of J only (a) and (b) settle a box: a cusp there may leave J.
  if (cell.domain.meets_border(x)) {
    contract_or_bisect<2>(sys, b, jac, precision_, children, undecided, stats);
    return;
  }
  bool df_nonzero = false;
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) df_nonzero = df_nonzero || !contains_zero(rd.df(i, k));
  const bool w_nonzero = !contains_zero(rd.w(0)) || !contains_zero(rd.w(1));
  LazyLines lines(sys, x);
  if (df_nonzero && (!smooth_ || w_nonzero) && regular<2>(jac) && lines_settled(sys, x, rd, lines, smooth_)) {
    ++stats.excluded;  // settled: nothing here can change the count
    return;
  }
  if (cusps_regular_on_sigma(sys, x, rd, jac, lines)) {
    ++stats.excluded;  // (c'), settled the same way
    return;
  }
  contract_or_bisect<2>(sys, b, jac, precision_, children, undecided, stats);
}

}  // namespace thom
