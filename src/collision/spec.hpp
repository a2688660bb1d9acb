// What the user asks of the collision analysis ([solids], [obstacles], [collision],
// [path NAME]; io/FORMAT.md): capsules fixed to the bodies of the chain or to the world,
// the pairs to test, the paving precision, the θ1 range and the paths. Plain data, built
// by io/collision_config.cpp, read by everything in src/collision.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "arith/constants.hpp"
#include "arith/interval.hpp"

namespace thom {

/// The rigid bodies of a 3R chain. A capsule of the base and an obstacle are both fixed
/// in the world frame; link1 turns with θ1, link2 with θ1, θ2, link3 with all three.
enum class Body : std::int8_t { Base = 0, Link1 = 1, Link2 = 2, Link3 = 3 };

using Vec3I = std::array<Interval, 3>;

/// A capsule: the points within `radius` of the segment [a, b] (endpoints in the frame
/// of `body`; for an obstacle, in the world frame).
struct CapsuleSpec {
  std::string name;
  Body body = Body::Base;
  Vec3I a{}, b{};
  Interval radius{0.0};
  bool obstacle = false;  // from [obstacles]
  bool stick = false;     // a piece of the stick figure ([solids] link_radius)
};

/// The certified pair test (pair_test.hpp): thom's separating plane and witness pair
/// over the whole box, or the paper's bisection of both segments into sub-segments.
enum class PairMethod : std::int8_t { Plane = 0, SubSegments = 1 };

/// A joint-space path: straight segments between waypoints (θ1, θ2, θ3).
struct PathSpec {
  std::string name;
  std::vector<Vec3I> waypoints;
};

struct CollisionSpec {
  std::vector<CapsuleSpec> solids;         // [solids], the stick figure, then [obstacles]
  std::vector<std::array<int, 2>> pairs;   // indices into solids, first < second
  double precision = 1e-2;                 // boxes narrower than this are left undecided
  double singular_precision = 0.0;         // free boxes meeting the singular set are cut down
                                           // to this width; 0: 4 × precision
  double det_precision() const { return singular_precision > 0.0 ? singular_precision : 4.0 * precision; }
  Interval theta1{-kPiUp, kPiUp};  // the θ1 range (3-D pavings)
  PairMethod method = PairMethod::Plane;
  std::vector<PathSpec> paths;

  /// θ1 matters: some pair joins a world-fixed capsule (base or obstacle) that is not on
  /// axis 1 to a capsule that turns with θ1. Otherwise the paving is over (θ2, θ3).
  bool uses_theta1() const;
  /// The pair's name "A/B".
  std::string pair_name(int pair) const;
};

/// Most pairs a job may ask for (the pair sets of the boxes are 128-bit masks).
inline constexpr int kMaxPairs = 128;

/// Both endpoints exactly on the z axis of the world: invariant under every θ1.
bool on_axis1(const CapsuleSpec& c);
/// The capsule turns with the joints (link1, link2 or link3).
inline bool moving(const CapsuleSpec& c) { return !c.obstacle && c.body != Body::Base; }

/// The default pairs: every two capsules on bodies at least two apart in the chain
/// (base–link2, base–link3, link1–link3; adjacent bodies touch at their joint), and every
/// moving capsule with every obstacle. Pairs of two fixed capsules never change with the
/// joints and are left out.
std::vector<std::array<int, 2>> default_pairs(const std::vector<CapsuleSpec>& solids);

/// The robot's own stick figure as capsules of radius `radius` (the straight pieces of
/// the chain between frame origins; pieces of length exactly 0 left out), for the
/// parameters d2, d3, d4, r2, r3.
std::vector<CapsuleSpec> stick_figure(const Interval& d2, const Interval& d3, const Interval& d4,
                                      const Interval& r2, const Interval& r3, const Interval& radius);

}  // namespace thom
