// The tip of a 3R manipulator by composing the modified Denavit–Hartenberg chain of
// src/DESIGN.md §Model literally, one elementary motion at a time (θ1 = 0):
//   P = RotX(α2) TransX(d2) RotZ(θ2) TransZ(−r2) RotX(α3) TransX(d3) RotZ(θ3) TransZ(r3)·(d4,0,0)
// with α2 = π/2 − β2, α3 = −π/2 + β3. S is a scalar or a Taylor series in (θ2, θ3).
#pragma once

#include <array>
#include <cmath>

#include "design.hpp"

namespace reference {

template <class S>
using Vec3 = std::array<S, 3>;

template <class S, class T>
Vec3<S> rot_x(const Vec3<S>& p, const T& c, const T& s) {
  return {p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]};
}
template <class S>
Vec3<S> rot_z(const Vec3<S>& p, const S& c, const S& s) {
  return {c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]};
}
template <class S, class T>
Vec3<S> trans_x(Vec3<S> p, const T& d) { p[0] = p[0] + d; return p; }
template <class S, class T>
Vec3<S> trans_z(Vec3<S> p, const T& d) { p[2] = p[2] + d; return p; }

/// cos and sin of α2 = π/2 − β2 and α3 = −π/2 + β3, by the exact identities
/// cos α2 = sin β2, sin α2 = cos β2, cos α3 = sin β3, sin α3 = −cos β3.
template <class T>
struct TwistAngles {
  T c2, s2, c3, s3;
  explicit TwistAngles(const DesignValues<T>& p) {
    using std::cos, std::sin;
    c2 = sin(p.beta2); s2 = cos(p.beta2);
    c3 = sin(p.beta3); s3 = -cos(p.beta3);
  }
};

/// The tip in the frame of joint 2 before its rotation: it lies on joint axis 2 (internal
/// motion) exactly where the first two coordinates vanish.
template <class T, class S>
Vec3<S> tip_in_joint2_frame(const DesignValues<T>& p, const TwistAngles<T>& a, const S& c3,
                            const S& s3) {
  Vec3<S> q = {S(p.d4), S(T(0)), S(p.r3)};  // TransZ(r3)·(d4, 0, 0)
  q = rot_z(q, c3, s3);
  q = trans_x(q, p.d3);
  q = rot_x(q, a.c3, a.s3);
  return trans_z(q, T(-p.r2));
}

/// P(θ) from cos and sin of θ2, θ3.
template <class T, class S>
Vec3<S> tip(const DesignValues<T>& p, const S& c2, const S& s2, const S& c3, const S& s3) {
  const TwistAngles<T> a(p);
  Vec3<S> q = tip_in_joint2_frame(p, a, c3, s3);
  q = rot_z(q, c2, s2);
  q = trans_x(q, p.d2);
  return rot_x(q, a.c2, a.s2);
}

}  // namespace reference
