#include "point_reading.hpp"

#include <cmath>

#include "chain.hpp"
#include "taylor.hpp"

namespace reference {
namespace {

template <class T, int N, bool Reduced = false>
PointReading<T> evaluate_order(const DesignValues<T>& p, const T& theta2, const T& theta3) {
  using std::cos, std::sin;
  using Series = Taylor<T, N>;
  const T c2 = cos(theta2), s2 = sin(theta2), c3 = cos(theta3), s3 = sin(theta3);
  const Vec3<Series> P = tip(p, Series::cos_seed(c2, s2, 0), Series::sin_seed(c2, s2, 0),
                             Series::cos_seed(c3, s3, 1), Series::sin_seed(c3, s3, 1));
  const Series f1 = P[0] * P[0] + P[1] * P[1];
  const Series& f2 = P[2];

  PointReading<T> r{};
  r.x = P[0].value();
  r.y = P[1].value();
  r.z = P[2].value();
  r.f = {f1.value(), f2.value()};
  const Series df[2][2] = {{f1.derivative(0), f1.derivative(1)},
                           {f2.derivative(0), f2.derivative(1)}};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) r.df[i][j] = df[i][j].value();
  const Series det = df[0][0] * df[1][1] - df[0][1] * df[1][0];
  r.det = det.value();
  if constexpr (N >= 2) {
    r.grad_det = {det.slope(0), det.slope(1)};
    const Series w1 = -det.derivative(1), w2 = det.derivative(0);
    r.w = {w1.value(), w2.value()};
    for (int i = 0; i < 2; ++i) {
      const Series F = df[i][0] * w1 + df[i][1] * w2;
      r.cusp[i] = F.value();
      if constexpr (N >= 3) r.cusp_jacobian[i] = {F.slope(0), F.slope(1)};
    }
  }
  if constexpr (Reduced) {
    // v = RotX(α2)·RotZ(θ2)·(0, 1, 0) = RotX(α2)·(−sin θ2, cos θ2, 0): ∂P/∂θ2 = p_x·v.
    const TwistAngles<T> a(p);
    const Series C2 = Series::cos_seed(c2, s2, 0), S2 = Series::sin_seed(c2, s2, 0);
    const Vec3<Series> v = rot_x(Vec3<Series>{-S2, C2, Series(T(0))}, a.c2, a.s2);
    const Series c[2] = {(P[0] * v[0] + P[1] * v[1]) * T(2), v[2]};
    const Series G = c[0] * df[1][1] - c[1] * df[0][1];
    r.px = joint2_tip(p, theta3)[0][0];
    r.g = G.value();
    if constexpr (N >= 2) {
      r.grad_g = {G.slope(0), G.slope(1)};
      const Series w1 = -G.derivative(1), w2 = G.derivative(0);
      r.w_g = {w1.value(), w2.value()};
      for (int i = 0; i < 2; ++i) {
        const Series H = df[i][0] * w1 + df[i][1] * w2;
        r.reduced_cusp[i] = H.value();
        if constexpr (N >= 3) r.reduced_cusp_jacobian[i] = {H.slope(0), H.slope(1)};
      }
    }
  }
  return r;
}

}  // namespace

template <class T>
PointReading<T> evaluate(const DesignValues<T>& p, const T& theta2, const T& theta3,
                         int order) {
  if (order <= 1) return evaluate_order<T, 1>(p, theta2, theta3);
  if (order == 2) return evaluate_order<T, 2>(p, theta2, theta3);
  return evaluate_order<T, 3>(p, theta2, theta3);
}

template <class T>
PointReading<T> evaluate_reduced(const DesignValues<T>& p, const T& theta2, const T& theta3,
                                 int order) {
  if (order <= 1) return evaluate_order<T, 1, true>(p, theta2, theta3);
  if (order == 2) return evaluate_order<T, 2, true>(p, theta2, theta3);
  return evaluate_order<T, 3, true>(p, theta2, theta3);
}

template <class T>
std::array<Vec2<T>, 3> joint2_tip(const DesignValues<T>& p, const T& theta3) {
  using std::cos, std::sin;
  using Series = Taylor<T, 1>;
  const T c3 = cos(theta3), s3 = sin(theta3);
  const Vec3<Series> q = tip_in_joint2_frame(p, TwistAngles<T>(p), Series::cos_seed(c3, s3, 1),
                                             Series::sin_seed(c3, s3, 1));
  std::array<Vec2<T>, 3> out;
  for (int i = 0; i < 3; ++i) out[i] = {q[i].value(), q[i].slope(1)};
  return out;
}

template <class T>
ReducedDeterminant<T> reduced_determinant(const DesignValues<T>& p, const T& theta2,
                                          const T& theta3) {
  const PointReading<T> r = evaluate(p, theta2, theta3, 2);
  const Vec2<T> px = joint2_tip(p, theta3)[0];  // (p_x, ∂p_x/∂θ3); p_x does not depend on θ2
  ReducedDeterminant<T> g;
  g.value = r.det / px[0];
  g.grad = {r.grad_det[0] / px[0], (r.grad_det[1] * px[0] - r.det * px[1]) / (px[0] * px[0])};
  return g;
}

template PointReading<double> evaluate(const DesignValues<double>&, const double&,
                                       const double&, int);
template PointReading<Real> evaluate(const DesignValues<Real>&, const Real&, const Real&, int);
template PointReading<double> evaluate_reduced(const DesignValues<double>&, const double&,
                                               const double&, int);
template PointReading<Real> evaluate_reduced(const DesignValues<Real>&, const Real&, const Real&,
                                             int);
template std::array<Vec2<double>, 3> joint2_tip(const DesignValues<double>&, const double&);
template std::array<Vec2<Real>, 3> joint2_tip(const DesignValues<Real>&, const Real&);
template ReducedDeterminant<double> reduced_determinant(const DesignValues<double>&,
                                                        const double&, const double&);
template ReducedDeterminant<Real> reduced_determinant(const DesignValues<Real>&, const Real&,
                                                      const Real&);

}  // namespace reference
