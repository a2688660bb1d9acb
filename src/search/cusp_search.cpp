#include "search/cusp_search.hpp"

namespace thom {

template <int N>
int smear_direction(const IMatrix<N>& jac, const Box<N>& x) {
  double score[N] = {};
  for (int i = 0; i < N; ++i) {
    double row[N], total = 0.0;
    for (int j = 0; j < N; ++j) {
      row[j] = mag(jac(i, j)) * width(x(j));
      total += row[j];
    }
    if (total > 0.0 && std::isfinite(total))
      for (int j = 0; j < N; ++j) score[j] += row[j] / total;
  }
  int best = 0;
  double best_score = -1.0;
  for (int j = 0; j < N; ++j) {
    // Coordinates already at zero width cannot be cut.
    if (!(width(x(j)) > 0.0)) continue;
    if (score[j] > best_score) best = j, best_score = score[j];
  }
  return best_score > 0.0 ? best : [&] {
    int w = 0;
    for (int j = 1; j < N; ++j)
      if (width(x(j)) > width(x(w))) w = j;
    return w;
  }();
}
template int smear_direction<2>(const IMatrix<2>&, const Box<2>&);
template int smear_direction<4>(const IMatrix<4>&, const Box<4>&);

CuspProblem::CuspProblem(const CuspSystem& system, const JointDomain& domain,
                         const SearchSettings& settings)
    : sys_(system), domain_(domain), settings_(settings) {}

void CuspProblem::process(const Box<2>& x, std::vector<Box<2>>& children, SearchStats& stats) {
  const CuspSystem::Reading rd = sys_.read(x);
  if (!contains_zero(rd.sigma) || !contains_zero(rd.F(0)) || !contains_zero(rd.F(1))) {
    ++stats.excluded;
    return;
  }
  const IMatrix<2> jac = sys_.jacobian(x);
  ++stats.newton_calls;
  const NewtonResult<2> nr = newton_step<2>(sys_, x, jac, settings_.newton);
  switch (nr.verdict) {
    case NewtonVerdict::Empty:
      ++stats.excluded;
      return;
    case NewtonVerdict::Unique:
      certify(nr.box, stats);
      return;
    case NewtonVerdict::Contracted:
      if (max_width<2>(nr.box) < 0.5 * max_width<2>(x)) {
        children.push_back(nr.box);
        return;
      }
      break;
    case NewtonVerdict::Stalled:
      break;
  }
  const Box<2>& y = nr.box;
  // Near a root, a slightly inflated box often proves it where the box itself cannot
  // (the root sits near its border): epsilon-inflation.
  if (max_width<2>(y) < 1e-2) {
    Box<2> u;
    ++stats.newton_calls;
    if (prove_by_inflation<2>(sys_, y, domain_.box(), settings_.newton, u)) {
      certify(u, stats);
      // The inflated box may reach beyond y; roots found twice are merged later.
      return;
    }
  }
  if (max_width<2>(y) < settings_.cusp_precision) {
    ++stats.indeterminate;
    undecided.push_back({y, Undecided::AtPrecision});
    return;
  }
  ++stats.bisections;
  const auto halves = bisect<2>(y, smear_direction<2>(jac, y));
  children.push_back(halves.first);
  children.push_back(halves.second);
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
    // Df·w = 0 with w ≠ 0 makes Df singular; outside the bands that means σ = 0.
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
