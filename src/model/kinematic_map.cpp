#include "model/kinematic_map.hpp"

#include "arith/sincos.hpp"

namespace thom {
namespace {

// det[a, b, c] of three columns.
TrigPoly det3(const TrigVec3& a, const TrigVec3& b, const TrigVec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

}  // namespace

KinematicMap::KinematicMap(const Parameters& p) : params_(p) {
  UpwardRounding up;
  std::array<Interval, kParamCount> values;
  for (int i = 0; i < kParamCount; ++i) values[i] = p[i];
  box_ = std::make_shared<const ParamBox>(values);
  const ParamBox& box = *box_;
  auto cst = [&](const ParamForm& f) { return TrigPoly::constant(f, box_); };
  auto par = [&](int i) { return cst(ParamForm::parameter(i, box)); };
  const TrigPoly d2 = par(0), d3 = par(1), d4 = par(2), r2 = par(3), r3 = par(4);
  // α2 = π/2 − β2, α3 = −π/2 + β3:  cos α2 = sin β2, sin α2 = cos β2,
  //                                  cos α3 = sin β3, sin α3 = −cos β3.
  const TrigPoly ca2 = cst(ParamForm::sin_of(5, box)), sa2 = cst(ParamForm::cos_of(5, box));
  const TrigPoly ca3 = cst(ParamForm::sin_of(6, box)), sa3 = -cst(ParamForm::cos_of(6, box));
  const TrigPoly c2 = TrigPoly::cos_of(0), s2 = TrigPoly::sin_of(0);
  const TrigPoly c3 = TrigPoly::cos_of(1), s3 = TrigPoly::sin_of(1);

  // P = RotX(α2) TransX(d2) RotZ(θ2) TransZ(−r2) RotX(α3) TransX(d3) RotZ(θ3) TransZ(r3) (d4,0,0),
  // applied from the right. The tip in joint-2 coordinates, before RotZ(θ2):
  const TrigPoly px = d4 * c3 + d3;
  const TrigPoly py = d4 * ca3 * s3 - r3 * sa3;
  const TrigPoly pz = d4 * sa3 * s3 + r3 * ca3 - r2;
  axis2_ = {px, py};
  // RotZ(θ2), TransX(d2), RotX(α2):
  const TrigPoly u = px * c2 - py * s2 + d2;
  const TrigPoly v = px * s2 + py * c2;
  tip_ = {u, ca2 * v - sa2 * pz, sa2 * v + ca2 * pz};

  const TrigPoly& x = tip_[0];
  const TrigPoly& y = tip_[1];
  f_ = {x * x + y * y, tip_[2]};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) df_[i][j] = f_[i].derivative(j);
  det_ = df_[0][0] * df_[1][1] - df_[0][1] * df_[1][0];

  // det Df = −2 det[e_z × P, ∂P/∂θ2, ∂P/∂θ3] and ∂P/∂θ2 = R(θ2)(e_z × p) with
  // e_z × p = (−p_y, p_x, 0); when p_y ≡ 0 this is p_x · R(θ2) e_y, which gives G.
  det_factors_ = py.is_zero();
  if (det_factors_) {
    const TrigVec3 axis1_cross = {-y, x, TrigPoly()};
    // R(θ2) e_y = RotX(α2)(−s2, c2, 0)
    const TrigVec3 q = {-s2, ca2 * c2, sa2 * c2};
    const TrigVec3 p3 = {x.derivative(1), y.derivative(1), tip_[2].derivative(1)};
    sigma_ = Interval(-2.0) * det3(axis1_cross, q, p3);
  } else {
    sigma_ = det_;
  }
  dsigma_ = {sigma_.derivative(0), sigma_.derivative(1)};
}

}  // namespace thom
