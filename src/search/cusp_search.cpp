#include "search/cusp_search.hpp"

#include "newton/mean_value.hpp"
#include "search/deep_attack.hpp"
#include "search/line_roots.hpp"
#include "search/newton_branch.hpp"

namespace thom {

CuspProblem::CuspProblem(const CuspSystem& system, const JointDomain& domain,
                         const SearchSettings& settings)
    : sys_(system), domain_(domain), settings_(settings) {}

namespace {
// σ by its mean-value form about the midpoint c of x: ∇σ = (w2, −w1). Near a critical
// point of σ off the singular set (a spurious root of the cusp system, where w = 0) the
// natural extension of σ cannot exclude σ = 0 on boxes far wider than |σ| there; this
// form is quadratic in the width around such a point.
bool sigma_nonzero_by_mean_value(const CuspSystem& sys, const Box<2>& x, const IVector<2>& w) {
  const Point<2> c = midpoint<2>(x);
  const Interval at_c = sys.read(point_box<2>(c)).sigma;
  const Box<2> d(x(0) - Interval(c(0)), x(1) - Interval(c(1)));
  return !contains_zero(mean_value_form<2>(at_c, IVector<2>(w(1), -w(0)), d));
}
}  // namespace

void CuspProblem::step(const Box<2>& x, std::vector<Box<2>>& children, SearchStats& stats, bool deep) {
  const CuspSystem::Reading rd = sys_.read(x);
  if (!contains_zero(rd.sigma) || !contains_zero(rd.F(0)) || !contains_zero(rd.F(1)) ||
      sigma_nonzero_by_mean_value(sys_, x, rd.w)) {
    ++stats.excluded;
    return;
  }
  const double precision = settings_.cusp_precision, floor = settings_.floor_below(precision);
  newton_or_bisect<2>(sys_, x, sys_.jacobian(x), domain_.box(), settings_.newton, deep ? floor : precision, children,
                      stats, [&](const Box<2>& u) { certify(u, stats); },
                      [&](const Box<2>& y) { at_limit(*this, y, stats, deep, precision, floor); },
                      settings_.over_parameter_box ? &undecided : nullptr);
}

void CuspProblem::certify(const Box<2>& unique, SearchStats& stats) {
  const Box<2> tight = tighten<2>(sys_, unique, settings_.newton);
  const CuspSystem::Reading rd = sys_.read(tight);
  const bool w_nonzero = !contains_zero(rd.w(0)) || !contains_zero(rd.w(1));
  bool df_nonzero = false;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      if (!contains_zero(rd.df(i, j))) df_nonzero = true;
  if (w_nonzero && df_nonzero) {
    if (!off_lines(sys_, tight(1))) {
      // On an internal-motion line H = Df·w has roots that are no cusps.
      if (cusp_root_on_line(sys_, unique)) {
        ++stats.excluded;
        return;
      }
      ++stats.indeterminate;
      undecided.push_back({tight, Undecided::InternalMotion});
      return;
    }
    // Df·w = 0 with w ≠ 0 makes Df singular; off the lines that means σ = 0.
    if (domain_.locate_band(unique) != Where::Outside) {
      ++stats.indeterminate;
      undecided.push_back({tight, Undecided::Boundary});
      return;
    }
    ++stats.solutions;
    cusps.push_back({unique, tight, rd.image});
    return;
  }
  if (!w_nonzero && !contains_zero(rd.sigma)) return;  // a critical point of σ off S
  ++stats.indeterminate;
  undecided.push_back({tight, Undecided::Degenerate});
}

}  // namespace thom
