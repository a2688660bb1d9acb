// Where the bodies of the chain are, over a box of joint space, as affine maps from each
// body's frame to the frame of link1 (the world turned back by θ1: distances do not
// change, and a paving in which θ1 drops out needs no θ1 at all). With
// A_i = RotX(α_i), Z(θ) = RotZ(θ):
//   base (world)  q ↦ Z(−θ1) q
//   link1         q ↦ q
//   link2         q ↦ A2 (d2 e_x + Z(θ2) q)
//   link3         q ↦ A2 (d2 e_x + Z(θ2) ((d3, 0, −r2) + A3 Z(θ3) q))
// For each body the map at the box's midpoint and its derivatives in θ1, θ2, θ3 over the
// whole box, so that any point p(θ) of a body is enclosed by the centred form
//   p(θ) ∈ p(m) + Σ_k ∂_k p(X) (X_k − m_k),
// and, for the paper's test, the map over the whole box (natural interval extension).
// Parameters may be intervals: every enclosure holds for every parameter of the box.
#pragma once

#include <array>

#include "arith/box.hpp"
#include "collision/spec.hpp"
#include "model/parameters.hpp"

namespace thom {

using Mat3I = std::array<Vec3I, 3>;  // rows

/// q ↦ o + M q.
struct Affine {
  Mat3I m{};
  Vec3I o{};
  Vec3I apply(const Vec3I& q) const;
};

struct BodyMotion {
  Affine mid;                   // at the midpoint of the box
  std::array<Affine, 3> slope;  // ∂/∂θ1, ∂/∂θ2, ∂/∂θ3 over the whole box
  std::array<bool, 3> moves{};  // the body depends on θ_k
  Affine whole;                 // over the whole box (only when asked for)
};

/// The motions of base, link1, link2, link3 (indexed by Body).
using ChainState = std::array<BodyMotion, 4>;

class ChainMotion {
 public:
  explicit ChainMotion(const Parameters& p);

  /// Over the joint box x = (θ1, θ2, θ3); `whole`: also the maps over the whole box.
  void over(const Box<3>& x, ChainState& out, bool whole) const;

  /// The maps at one joint point (enclosures: exact up to rounding and parameters).
  std::array<Affine, 4> at(double theta1, double theta2, double theta3) const;

 private:
  Interval d2_, d3_, r2_;
  Interval ca2_, sa2_, ca3_, sa3_;  // cos and sin of α2 = π/2 − β2 and α3 = −π/2 + β3
};

/// Encloses a body point over a box by the centred form, given the motion of its body
/// and the offsets X − m of the box from its midpoint.
struct CentredPoint {
  Vec3I value;                 // at the midpoint
  std::array<Vec3I, 3> slope;  // ∂/∂θ_k over the box
};
CentredPoint centred(const BodyMotion& m, const Vec3I& q);
/// value + Σ slope_k · offset_k.
Vec3I enclose(const CentredPoint& p, const Vec3I& offset);

Interval dot(const Vec3I& a, const Vec3I& b);
Vec3I sub(const Vec3I& a, const Vec3I& b);

}  // namespace thom
