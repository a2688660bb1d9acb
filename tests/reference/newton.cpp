#include "newton.hpp"

#include <utility>

namespace reference {

template <int Size>
bool solve_linear(std::array<std::array<Real, Size>, Size> a, std::array<Real, Size> b,
                  std::array<Real, Size>& x) {
  for (int col = 0; col < Size; ++col) {
    int pivot = col;
    for (int r = col + 1; r < Size; ++r)
      if (abs(a[r][col]) > abs(a[pivot][col])) pivot = r;
    if (a[pivot][col] == 0) return false;
    std::swap(a[pivot], a[col]);
    std::swap(b[pivot], b[col]);
    for (int r = col + 1; r < Size; ++r) {
      const Real m = a[r][col] / a[col][col];
      for (int c = col; c < Size; ++c) a[r][c] -= m * a[col][c];
      b[r] -= m * b[col];
    }
  }
  for (int r = Size - 1; r >= 0; --r) {
    Real s = b[r];
    for (int c = r + 1; c < Size; ++c) s -= a[r][c] * x[c];
    x[r] = s / a[r][r];
  }
  return true;
}

template bool solve_linear<2>(std::array<std::array<Real, 2>, 2>, std::array<Real, 2>,
                              std::array<Real, 2>&);
template bool solve_linear<4>(std::array<std::array<Real, 4>, 4>, std::array<Real, 4>,
                              std::array<Real, 4>&);

namespace {

template <std::size_t Size>
Real max_norm(const std::array<Real, Size>& v) {
  Real m = 0;
  for (const Real& e : v) m = std::max(m, Real(abs(e)));
  return m;
}

// Generic Newton loop: `system(x, value, jacobian)` fills F(x) and F'(x).
template <int Size, class System>
std::optional<std::array<Real, Size>> newton(System system, const std::array<Real, Size>& start,
                                             const NewtonOptions& o) {
  using Vec = std::array<Real, Size>;
  using Mat = std::array<Vec, Size>;
  Vec x = start, value, step;
  Mat jac;
  for (int it = 0; it < o.max_iterations; ++it) {
    system(x, value, jac);
    if (!solve_linear<Size>(jac, value, step)) return std::nullopt;
    for (int i = 0; i < Size; ++i) x[i] -= step[i];
    Vec travel;
    for (int i = 0; i < Size; ++i) travel[i] = x[i] - start[i];
    if (max_norm(travel) > o.max_travel) return std::nullopt;
    if (max_norm(step) < o.tolerance) {
      system(x, value, jac);
      if (max_norm(value) < o.tolerance) return x;
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<JointPoint> newton_cusp(const DesignValues<Real>& p, const JointPoint& start,
                                      const NewtonOptions& options) {
  auto system = [&p](const JointPoint& x, JointPoint& value, Mat2<Real>& jac) {
    const PointReading<Real> r = evaluate(p, x[0], x[1], 3);
    value = r.cusp;
    jac = r.cusp_jacobian;
  };
  return newton<2>(system, start, options);
}

std::optional<JointPoint> newton_reduced_cusp(const DesignValues<Real>& p, const JointPoint& start,
                                              const NewtonOptions& options) {
  auto system = [&p](const JointPoint& x, JointPoint& value, Mat2<Real>& jac) {
    const PointReading<Real> r = evaluate_reduced(p, x[0], x[1], 3);
    value = r.reduced_cusp;
    jac = r.reduced_cusp_jacobian;
  };
  return newton<2>(system, start, options);
}

std::optional<JointPair> newton_reduced_node(const DesignValues<Real>& p, const JointPair& start,
                                             const NewtonOptions& options) {
  auto system = [&p](const JointPair& x, JointPair& value, std::array<JointPair, 4>& jac) {
    const PointReading<Real> a = evaluate_reduced(p, x[0], x[1], 2),
                             b = evaluate_reduced(p, x[2], x[3], 2);
    value = {a.f[0] - b.f[0], a.f[1] - b.f[1], a.g, b.g};
    for (int i = 0; i < 2; ++i)
      jac[i] = {a.df[i][0], a.df[i][1], -b.df[i][0], -b.df[i][1]};
    jac[2] = {a.grad_g[0], a.grad_g[1], Real(0), Real(0)};
    jac[3] = {Real(0), Real(0), b.grad_g[0], b.grad_g[1]};
  };
  return newton<4>(system, start, options);
}

std::array<Real, 4> node_system(const DesignValues<Real>& p, const JointPair& x) {
  const PointReading<Real> a = evaluate(p, x[0], x[1], 1), b = evaluate(p, x[2], x[3], 1);
  return {a.f[0] - b.f[0], a.f[1] - b.f[1], a.det, b.det};
}

std::optional<JointPair> newton_node(const DesignValues<Real>& p, const JointPair& start,
                                     const NewtonOptions& options) {
  auto system = [&p](const JointPair& x, JointPair& value, std::array<JointPair, 4>& jac) {
    const PointReading<Real> a = evaluate(p, x[0], x[1], 2), b = evaluate(p, x[2], x[3], 2);
    value = {a.f[0] - b.f[0], a.f[1] - b.f[1], a.det, b.det};
    for (int i = 0; i < 2; ++i)
      jac[i] = {a.df[i][0], a.df[i][1], -b.df[i][0], -b.df[i][1]};
    jac[2] = {a.grad_det[0], a.grad_det[1], Real(0), Real(0)};
    jac[3] = {Real(0), Real(0), b.grad_det[0], b.grad_det[1]};
  };
  return newton<4>(system, start, options);
}

}  // namespace reference
