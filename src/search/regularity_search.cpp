#include "search/regularity_search.hpp"

#include "arith/constants.hpp"
#include "arith/interval_eigen.hpp"
#include "newton/interval_newton.hpp"

namespace thom {
namespace {

// Parameter widths count this much against joint widths (radians) when choosing the
// coordinate to bisect and at the precision. Measured on 0.1 × 0.1 cells of the (d3, d4)
// chart at r2 = 0.5: 0.4 proves the same cells as 1 with 2-5× fewer boxes; 0.2 and 0.1
// prove fewer, 3 costs 3-4× more.
constexpr double kParameterWeight = 0.4;

bool may_vanish(const IVector<2>& f) { return contains_zero(f(0)) && contains_zero(f(1)); }

Interval det(const IMatrix<2>& a) { return a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0); }

// Every matrix of `a` is nonsingular: det a ∌ 0, or det(Y·a) ∌ 0 with Y the Newton
// preconditioner (Y·a is near the identity, so its enclosure is far tighter; any
// nonsingular Y would do: Y·a regular ⇒ a regular).
bool regular(const IMatrix<2>& a) {
  if (!contains_zero(det(a))) return true;
  Eigen::Matrix2d y;
  return preconditioner<2>(a, y) && !contains_zero(det(mul<2>(y, a)));
}

// Where a box meets an internal-motion line (det Df = p_x·σ), the roots of H = Df·w on
// the line stay on it: there H = (∂f/∂θ3)·w2, so with ∂f/∂θ3 ≠ 0 they are the zeros of
// w2 = ∂σ/∂θ2 along the line — none when w2 ≠ 0, else regular roots of the system
// (w2, p_x), whose Jacobian is triangular: ∂w2/∂θ2 ≠ 0 and ∂p_x/∂θ3 ≠ 0.
bool line_roots_stay(const CuspSystem::Reading& rd) {
  const bool col2_nonzero = !contains_zero(rd.df(0, 1)) || !contains_zero(rd.df(1, 1));
  return col2_nonzero && (!contains_zero(rd.w(1)) || (!contains_zero(rd.dw2) && !contains_zero(rd.dpx)));
}

}  // namespace

bool covers_circle(const Interval& theta) {
  UpwardRounding up;
  return lo(Interval(hi(theta)) - Interval(lo(theta))) >= hi(two_pi_interval());
}

std::optional<std::array<int, 2>> interval_parameters(const Parameters& p) {
  std::array<int, 2> q{-1, -1};
  int n = 0;
  for (int i = 0; i < static_cast<int>(Parameters::kNames.size()); ++i) {
    if (!wide_parameter(p[i])) continue;
    if (n == 2) return std::nullopt;
    q[n++] = i;
  }
  if (n == 0) return std::nullopt;
  return q;
}

bool wide_parameter(const Interval& x) { return width(x) > kThinParameter * std::max(1.0, mag(x)); }

RegularityProblem::RegularityProblem(const CuspSystem& cell_system, const Parameters& cell,
                                     std::array<int, 2> swept, double precision)
    : sys_(cell_system), cell_(cell), swept_(swept), precision_(precision) {}

Box<4> RegularityProblem::whole(const Box<2>& joint, const Parameters& cell, std::array<int, 2> swept) {
  return Box<4>(joint(0), joint(1), cell[swept[0]], swept[1] >= 0 ? cell[swept[1]] : Interval(0.0));
}

void RegularityProblem::process(const Box<4>& b, std::vector<Box<4>>& children, SearchStats& stats) {
  Parameters p = cell_;
  p[swept_[0]] = b(2);
  if (swept_[1] >= 0) p[swept_[1]] = b(3);
  const CuspSystem::OnSubBox sys(sys_, p);
  const Box<2> x(b(0), b(1));
  const CuspSystem::Reading rd = sys.read(x);
  if (!may_vanish(rd.F)) {
    ++stats.excluded;
    return;
  }
  // Settled (the header's cases, for every parameter of the box): (b) σ ≠ 0, no cusp
  // here; (c) every root is regular with Df ≠ 0, and off the lines or, where the box
  // meets a line, the roots on it stay on it.
  if (!contains_zero(rd.sigma)) {
    ++stats.excluded;
    return;
  }
  const IMatrix<2> jac = sys.jacobian(x);
  bool df_nonzero = false;
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) df_nonzero = df_nonzero || !contains_zero(rd.df(i, k));
  if (df_nonzero && regular(jac) && (!sys_.det_factors() || !contains_zero(rd.px) || line_roots_stay(rd))) {
    ++stats.excluded;  // settled: nothing here can change the count
    return;
  }
  // Interval Newton over the parameter sub-box: no root for any of its parameters
  // outside N(x), so the box shrinks to x ∩ N(x) (or goes).
  ++stats.newton_calls;
  const NewtonResult<2> nr = newton_step<2>(sys, x, jac, NewtonOperator::HansenSengupta);
  if (nr.verdict == NewtonVerdict::Empty) {
    ++stats.excluded;
    return;
  }
  Box<4> y = b;
  y(0) = nr.box(0), y(1) = nr.box(1);
  if (max_width<2>(nr.box) < 0.5 * max_width<2>(x)) {
    children.push_back(y);
    return;
  }
  int cut = 0;
  double widest = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double w = width(y(i)) * (i < 2 ? 1.0 : kParameterWeight);
    if (w > widest) cut = i, widest = w;
  }
  if (widest < precision_) {
    ++stats.indeterminate;
    undecided.push_back({nr.box, Undecided::Bifurcation});
    return;
  }
  ++stats.bisections;
  const auto halves = bisect<4>(y, cut);
  children.push_back(halves.first);
  children.push_back(halves.second);
}

}  // namespace thom
