#include "search/continuation_branch.hpp"

#include "arith/interval_eigen.hpp"

namespace thom {
namespace {

Interval det2(const IMatrix<2>& a) { return a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0); }

}  // namespace

template <int N>
bool regular(const IMatrix<N>& a) {
  if constexpr (N == 2)
    if (!contains_zero(det2(a))) return true;
  Eigen::Matrix<double, N, N> y;
  if (!preconditioner<N>(a, y)) return false;
  const IMatrix<N> m = mul<N>(y, a);
  if constexpr (N == 2)
    if (!contains_zero(det2(m))) return true;
  // ‖I − M‖∞ < 1 for every M of the enclosure: then M, and a, are nonsingular.
  for (int i = 0; i < N; ++i) {
    Interval row(0.0);
    for (int j = 0; j < N; ++j) row += Interval(mag((i == j ? Interval(1.0) : Interval(0.0)) - m(i, j)));
    if (!(hi(row) < 1.0)) return false;
  }
  return true;
}
template bool regular<2>(const IMatrix<2>&);
template bool regular<4>(const IMatrix<4>&);

}  // namespace thom
