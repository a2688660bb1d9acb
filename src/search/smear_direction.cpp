#include "search/smear_direction.hpp"

#include <cmath>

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

}  // namespace thom
