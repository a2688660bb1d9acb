#include "newton/interval_newton.hpp"

#include <Eigen/LU>
#include <stdexcept>

#include "newton/mean_value.hpp"

namespace thom {

template <int N>
bool preconditioner(const IMatrix<N>& jac, Eigen::Matrix<double, N, N>& y) {
  const Eigen::Matrix<double, N, N> m = midpoint<N>(jac);
  if (!m.allFinite()) return false;
  Eigen::FullPivLU<Eigen::Matrix<double, N, N>> lu(m);
  if (!lu.isInvertible()) return false;
  y = lu.inverse();
  return y.allFinite();
}
template bool preconditioner<2>(const IMatrix<2>&, Eigen::Matrix<double, 2, 2>&);
template bool preconditioner<4>(const IMatrix<4>&, Eigen::Matrix<double, 4, 4>&);

namespace {

// Y·F(c) is at least twice as wide as X in some coordinate while ‖I − Y·F'(X)‖∞ < 1 (the
// regime where the operators contract: Y·F(c) is then the offset of the root from c for
// each parameter, not an artefact of a poor Y on a wide, curved box; there ‖I − Y·F'(X)‖
// runs to thousands). Over a parameter box the width is the motion of the root, which
// cutting X does not reduce (‖I − Y·F'(X)‖ stays near the part the parameters give it).
template <int N>
bool root_moves_more(const IVector<N>& yf, const IMatrix<N>& a, const Box<N>& x) {
  bool wider = false;
  for (int i = 0; i < N; ++i)
    if (width(yf(i)) >= 2.0 * width(x(i))) wider = true;
  if (!wider) return false;
  for (int i = 0; i < N; ++i) {
    double row = 0.0;
    for (int j = 0; j < N; ++j) row += mag((i == j ? Interval(1.0) : Interval(0.0)) - a(i, j));
    if (!(row < 1.0)) return false;
  }
  return true;
}

// The image N(X) of the operator, and whether it lies in the interior of X.
template <int N>
bool image(const SquareSystem<N>& sys, const Box<N>& x, const IMatrix<N>& jac, NewtonOperator op,
           Box<N>& out, bool& interior, bool& empty, bool* moves_more = nullptr) {
  const Point<N> c = midpoint<N>(x);
  const IVector<N> fc = sys.value(point_box<N>(c));
  Box<N> d;  // X − c
  for (int i = 0; i < N; ++i) d(i) = x(i) - Interval(c(i));
  interior = false;
  empty = false;
  // The mean-value form, row by row: it needs no regular F'(X).
  if (mean_value_excludes<N>(fc, jac, d)) return empty = true;
  Eigen::Matrix<double, N, N> y;
  if (!preconditioner<N>(jac, y)) return false;
  const IVector<N> yf = mul<N>(y, fc);
  const IMatrix<N> a = mul<N>(y, jac);
  if (moves_more) *moves_more = root_moves_more<N>(yf, a, x);
  // And preconditioned: near a nearly singular root set, a row of Y is close to the
  // combination of the equations that the near-roots cannot satisfy; the operators below
  // divide by its diagonal, which then holds 0.
  if (mean_value_excludes<N>(yf, a, d)) return empty = true;
  interior = true;
  if (op == NewtonOperator::Krawczyk) {
    for (int i = 0; i < N; ++i) {
      Interval s = Interval(c(i)) - yf(i);
      for (int j = 0; j < N; ++j) {
        const Interval cij = (i == j ? Interval(1.0) : Interval(0.0)) - a(i, j);
        s += cij * d(j);
      }
      out(i) = s;
      if (!strict_subset(s, x(i))) interior = false;
      Interval meet;
      if (!intersect(s, x(i), meet)) empty = true;
    }
    return true;
  }
  // Hansen–Sengupta: Gauss–Seidel on A·(x − c) = −Y F(c), components updated in turn.
  for (int i = 0; i < N; ++i) {
    if (contains_zero(a(i, i))) {
      out(i) = x(i);
      interior = false;
      continue;
    }
    Interval num = -yf(i);
    for (int j = 0; j < N; ++j)
      if (j != i) num -= a(i, j) * d(j);
    const Interval xi = Interval(c(i)) + num / a(i, i);
    out(i) = xi;
    if (!strict_subset(xi, x(i))) interior = false;
    Interval meet;
    if (!intersect(xi, x(i), meet)) {
      empty = true;
      return true;
    }
    d(i) = meet - Interval(c(i));
  }
  return true;
}

template <int N>
bool contracted(const Box<N>& before, const Box<N>& after, double min_ratio) {
  for (int i = 0; i < N; ++i)
    if (width(after(i)) <= (1.0 - min_ratio) * width(before(i))) return true;
  return false;
}

}  // namespace

template <int N>
NewtonResult<N> newton_step(const SquareSystem<N>& sys, const Box<N>& x, const IMatrix<N>& jac,
                            NewtonOperator op) {
  Box<N> img;
  bool interior = false, empty = false, moves_more = false;
  if (!image<N>(sys, x, jac, op, img, interior, empty, &moves_more)) return {NewtonVerdict::Stalled, x};
  if (empty) return {NewtonVerdict::Empty, x};
  Box<N> meet;
  if (!box_intersect<N>(img, x, meet)) return {NewtonVerdict::Empty, x};
  if (interior) return {NewtonVerdict::Unique, meet};
  return {contracted<N>(x, meet, 0.0) ? NewtonVerdict::Contracted : NewtonVerdict::Stalled, meet, moves_more};
}

template <int N>
NewtonResult<N> newton_contract(const SquareSystem<N>& sys, const Box<N>& x, NewtonOperator op,
                                int max_iter, double min_ratio) {
  Box<N> cur = x;
  for (int it = 0; it < max_iter; ++it) {
    const NewtonResult<N> r = newton_step<N>(sys, cur, sys.jacobian(cur), op);
    if (r.verdict == NewtonVerdict::Unique || r.verdict == NewtonVerdict::Empty) return r;
    const bool progress = contracted<N>(cur, r.box, min_ratio);
    cur = r.box;
    if (!progress) return {it == 0 ? NewtonVerdict::Stalled : NewtonVerdict::Contracted, cur};
  }
  return {NewtonVerdict::Contracted, cur};
}

template <int N>
Box<N> tighten(const SquareSystem<N>& sys, const Box<N>& u, NewtonOperator op, int max_iter) {
  Box<N> cur = u;
  for (int it = 0; it < max_iter; ++it) {
    const NewtonResult<N> r = newton_step<N>(sys, cur, sys.jacobian(cur), op);
    if (r.verdict == NewtonVerdict::Empty)
      throw std::logic_error("interval Newton excluded a box proved to hold a root");
    if (!(max_width<N>(r.box) < max_width<N>(cur))) return r.box;
    cur = r.box;
  }
  return cur;
}

template <int N>
bool prove_by_inflation(const SquareSystem<N>& sys, const Box<N>& around, const Box<N>& limit,
                        NewtonOperator op, Box<N>& unique_box) {
  Box<N> x = around;
  for (int it = 0; it < 6; ++it) {
    Box<N> inflated;
    for (int i = 0; i < N; ++i) {
      const double c = mid(x(i));
      const double r = 1.1 * radius_about(x(i), c) + 1e-15 * (1.0 + std::abs(c));
      inflated(i) = Interval(c) + symmetric(r);
    }
    if (!box_intersect<N>(inflated, limit, x)) return false;
    Box<N> img;
    bool interior = false, empty = false;
    if (!image<N>(sys, x, sys.jacobian(x), op, img, interior, empty) || empty) return false;
    if (interior) {
      unique_box = x;
      return true;
    }
    x = img;
  }
  return false;
}

#define THOM_INSTANTIATE(N)                                                                   \
  template NewtonResult<N> newton_step<N>(const SquareSystem<N>&, const Box<N>&,              \
                                          const IMatrix<N>&, NewtonOperator);                 \
  template NewtonResult<N> newton_contract<N>(const SquareSystem<N>&, const Box<N>&,          \
                                              NewtonOperator, int, double);                   \
  template Box<N> tighten<N>(const SquareSystem<N>&, const Box<N>&, NewtonOperator, int);     \
  template bool prove_by_inflation<N>(const SquareSystem<N>&, const Box<N>&, const Box<N>&,   \
                                      NewtonOperator, Box<N>&);
THOM_INSTANTIATE(2)
THOM_INSTANTIATE(4)
#undef THOM_INSTANTIATE

}  // namespace thom
