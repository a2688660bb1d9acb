#include "collision/chain_motion.hpp"

#include "arith/sincos.hpp"
#include "trig/rotation.hpp"

namespace thom {
namespace {

const Interval kZero(0.0), kOne(1.0);

Mat3I rot_z(const UnitPair& a) {
  return {{{a.c, -a.s, kZero}, {a.s, a.c, kZero}, {kZero, kZero, kOne}}};
}
Mat3I rot_x(const Interval& c, const Interval& s) {
  return {{{kOne, kZero, kZero}, {kZero, c, -s}, {kZero, s, c}}};
}
Mat3I mul(const Mat3I& a, const Mat3I& b) {
  Mat3I r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}
Vec3I mul(const Mat3I& a, const Vec3I& v) {
  Vec3I r;
  for (int i = 0; i < 3; ++i) r[i] = a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2];
  return r;
}
// M·E with E = [e_z ×]: d/dθ Z(θ) = Z(θ) E.
Mat3I times_e(const Mat3I& m) {
  Mat3I r;
  for (int i = 0; i < 3; ++i) r[i] = {m[i][1], -m[i][0], kZero};
  return r;
}
Mat3I negate(Mat3I m) {
  for (auto& row : m)
    for (auto& v : row) v = -v;
  return m;
}
const Mat3I kIdentity = {{{kOne, kZero, kZero}, {kZero, kOne, kZero}, {kZero, kZero, kOne}}};

// (cos, sin) at the midpoint c of x and over the whole of x.
struct AngleValues {
  UnitPair at_mid, over;
};
AngleValues angle(const Interval& x) {
  const double c = mid(x);
  const SinCos sc = sincos_point(c);
  const UnitPair m{sc.cos, sc.sin};
  const double rho = radius_about(x, c);
  return {m, rho == 0.0 ? m : clamp_unit(rotate(m, rotor(rho)))};
}

}  // namespace

Vec3I Affine::apply(const Vec3I& q) const {
  Vec3I r = mul(m, q);
  for (int i = 0; i < 3; ++i) r[i] += o[i];
  return r;
}

Interval dot(const Vec3I& a, const Vec3I& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3I sub(const Vec3I& a, const Vec3I& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

ChainMotion::ChainMotion(const Parameters& p) : d2_(p.d2), d3_(p.d3), r2_(p.r2) {
  UpwardRounding up;
  const SinCos b2 = sincos(p.beta2), b3 = sincos(p.beta3);
  ca2_ = b2.sin, sa2_ = b2.cos;
  ca3_ = b3.sin, sa3_ = -b3.cos;
}

void ChainMotion::over(const Box<3>& x, ChainState& out, bool whole) const {
  const AngleValues t1 = angle(x(0)), t2 = angle(x(1)), t3 = angle(x(2));
  const Mat3I a2 = rot_x(ca2_, sa2_), a3 = rot_x(ca3_, sa3_);
  const Vec3I zero{kZero, kZero, kZero};
  const Vec3I off3{d3_, kZero, -r2_};  // from axis 2 to axis 3, in the frame of link2
  const Vec3I d3y{kZero, d3_, kZero};  // E·off3
  const Vec3I d2x{d2_, kZero, kZero};

  // Base: Z(−θ1).
  auto base_at = [&](const UnitPair& a) { return Affine{rot_z(conj(a)), zero}; };
  BodyMotion& base = out[0];
  base.mid = base_at(t1.at_mid);
  base.slope[0] = {negate(times_e(rot_z(conj(t1.over)))), zero};
  base.slope[1] = base.slope[2] = Affine{};
  base.moves = {true, false, false};
  if (whole) base.whole = base_at(t1.over);

  BodyMotion& l1 = out[1];
  l1.mid = {kIdentity, zero};
  l1.slope = {Affine{}, Affine{}, Affine{}};
  l1.moves = {false, false, false};
  if (whole) l1.whole = l1.mid;

  // link2: A2 (d2 e_x + Z2 q).
  const Mat3I a2z2_mid = mul(a2, rot_z(t2.at_mid)), a2z2 = mul(a2, rot_z(t2.over));
  BodyMotion& l2 = out[2];
  l2.mid = {a2z2_mid, d2x};
  l2.slope[0] = l2.slope[2] = Affine{};
  l2.slope[1] = {times_e(a2z2), zero};
  l2.moves = {false, true, false};
  if (whole) l2.whole = {a2z2, d2x};

  // link3: A2 (d2 e_x + Z2 (off3 + A3 Z3 q)).
  auto link3_at = [&](const Mat3I& a2z2m, const UnitPair& z3) {
    const Vec3I o = mul(a2z2m, off3);
    return Affine{mul(a2z2m, mul(a3, rot_z(z3))), {o[0] + d2_, o[1], o[2]}};
  };
  const Mat3I a3z3 = mul(a3, rot_z(t3.over));
  const Mat3I full = mul(a2z2, a3z3);
  BodyMotion& l3 = out[3];
  l3.mid = link3_at(a2z2_mid, t3.at_mid);
  l3.slope[0] = Affine{};
  l3.slope[1] = {mul(times_e(a2z2), a3z3), mul(a2z2, d3y)};
  l3.slope[2] = {times_e(full), zero};
  l3.moves = {false, true, true};
  if (whole) l3.whole = link3_at(a2z2, t3.over);
}

std::array<Affine, 4> ChainMotion::at(double theta1, double theta2, double theta3) const {
  ChainState s;
  over(Box<3>(Interval(theta1), Interval(theta2), Interval(theta3)), s, false);
  return {s[0].mid, s[1].mid, s[2].mid, s[3].mid};
}

CentredPoint centred(const BodyMotion& m, const Vec3I& q) {
  CentredPoint p;
  p.value = m.mid.apply(q);
  for (int k = 0; k < 3; ++k) p.slope[k] = m.moves[k] ? m.slope[k].apply(q) : Vec3I{kZero, kZero, kZero};
  return p;
}

Vec3I enclose(const CentredPoint& p, const Vec3I& offset) {
  Vec3I r = p.value;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) r[i] += p.slope[k][i] * offset[k];
  return r;
}

}  // namespace thom
