#include "collision_oracle.hpp"

#include <algorithm>
#include <cmath>

namespace collision_oracle {
namespace {

V rot_z(const V& p, L a) {
  const L c = cosl(a), s = sinl(a);
  return {c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]};
}
V rot_x(const V& p, L a) {
  const L c = cosl(a), s = sinl(a);
  return {p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]};
}
L dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V minus(const V& a, const V& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V along(const V& a, const V& d, L s) { return {a[0] + s * d[0], a[1] + s * d[1], a[2] + s * d[2]}; }
L centre(const thom::Interval& x) { return (static_cast<L>(x.lower()) + static_cast<L>(x.upper())) / 2; }

L point_segment(const V& p, const V& a, const V& b) {
  const V d = minus(b, a);
  const L dd = dot(d, d);
  L t = dd > 0 ? dot(minus(p, a), d) / dd : 0;
  t = std::clamp<L>(t, 0, 1);
  const V q = along(a, d, t);
  return sqrtl(dot(minus(p, q), minus(p, q)));
}

}  // namespace

Arm arm_of(const thom::Parameters& p) {
  return {centre(p.d2), centre(p.d3), centre(p.d4), centre(p.r2), centre(p.r3), centre(p.beta2), centre(p.beta3)};
}

V world(const Arm& arm, int body, const V& q, L t1, L t2, L t3) {
  const L pi = 3.141592653589793238462643383279502884L;
  V p = q;
  // RotZ(θ1) RotX(α2) TransX(d2) RotZ(θ2) TransZ(−r2) RotX(α3) TransX(d3) RotZ(θ3) · q
  if (body >= 3) {
    p = rot_z(p, t3);
    p[0] += arm.d3;
    p = rot_x(p, -pi / 2 + arm.beta3);
    p[2] -= arm.r2;
  }
  if (body >= 2) {
    p = rot_z(p, t2);
    p[0] += arm.d2;
    p = rot_x(p, pi / 2 - arm.beta2);
  }
  if (body >= 1) p = rot_z(p, t1);
  return p;
}

V tip(const Arm& arm, L t1, L t2, L t3) { return world(arm, 3, {arm.d4, 0, arm.r3}, t1, t2, t3); }

L segment_distance(const V& p0, const V& p1, const V& q0, const V& q1) {
  // |p0 + s u − q0 − t v|² = a s² − 2 b s t + c t² + 2 d s − 2 e t + f.
  const V u = minus(p1, p0), v = minus(q1, q0), w = minus(p0, q0);
  const L a = dot(u, u), b = dot(u, v), c = dot(v, v), d = dot(u, w), e = dot(v, w);
  L best = std::min({point_segment(p0, q0, q1), point_segment(p1, q0, q1), point_segment(q0, p0, p1),
                     point_segment(q1, p0, p1)});
  const L det = a * c - b * b;
  if (det > 1e-24L * (a * c + 1e-300L)) {
    const L s = (b * e - c * d) / det, t = (a * e - b * d) / det;
    if (s > 0 && s < 1 && t > 0 && t < 1) {
      const V x = minus(along(p0, u, s), along(q0, v, t));
      best = std::min(best, sqrtl(dot(x, x)));
    }
  }
  return best;
}

std::vector<Capsule> capsules(const thom::CollisionSpec& spec) {
  std::vector<Capsule> out;
  for (const thom::CapsuleSpec& c : spec.solids) {
    Capsule k;
    k.body = c.obstacle ? 0 : static_cast<int>(c.body);
    for (int i = 0; i < 3; ++i) k.a[i] = centre(c.a[i]), k.b[i] = centre(c.b[i]);
    k.radius = centre(c.radius);
    out.push_back(k);
  }
  return out;
}

L gap(const Arm& arm, const Capsule& a, const Capsule& b, L t1, L t2, L t3) {
  const V a0 = world(arm, a.body, a.a, t1, t2, t3), a1 = world(arm, a.body, a.b, t1, t2, t3);
  const V b0 = world(arm, b.body, b.a, t1, t2, t3), b1 = world(arm, b.body, b.b, t1, t2, t3);
  return segment_distance(a0, a1, b0, b1) - (a.radius + b.radius);
}

}  // namespace collision_oracle
