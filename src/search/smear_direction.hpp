// The bisection direction of the point searches' shared step (newton_branch.hpp): the
// cusp, node and pair searches all cut a box where the system varies most across it
// (src/DESIGN.md §Branch and bound).
#pragma once

#include "arith/box.hpp"

namespace thom {

/// Index of the coordinate to bisect: the largest smear |J_ij|·w_j summed over rows,
/// relative to each row's total (Ibex's "smearsumrel"). Coordinates of zero width are
/// never chosen; when no row has a finite positive total, the widest coordinate.
template <int N>
int smear_direction(const IMatrix<N>& jac, const Box<N>& x);

}  // namespace thom
