// The certified test of one pair of capsules over a box X of joint space: *free* when
// the distance of their segments exceeds the sum of the radii at every joint point of X
// (for every parameter of the box), *colliding* when it is at most that sum at every
// point, otherwise unknown.
//
// thom's test (PairMethod::Plane), from the closest points p, q of the two segments at
// the midpoint m of X (computed in double; only their choice is approximate):
//   free       n = q − p is the normal of a plane that separates the segments by more
//              than the radii over all of X:  min_j n·b_j(θ) − max_i n·a_i(θ) > (r_a + r_b)|n|,
//              each n·p(θ) of an endpoint enclosed by the centred form around m (a
//              segment lies between the planes through its endpoints);
//   colliding  the witness pair p(θ), q(θ) (the same segment parameters for every θ)
//              stays within the radii over all of X;
//   fallback   the longer segment cut in halves, each half separated by its own plane
//              (at most kPlaneSplits times).
// The paper's test (PairMethod::SubSegments): the segments cut into sub-segments, each
// enclosed over X by the natural interval extension, the distance of two sub-segment
// boxes bounded below (free) and above (colliding), sub-segment pairs cut in four while
// undecided, kSubSegmentDepth levels deep. It is the baseline of tests/bench.
#pragma once

#include <bitset>
#include <vector>

#include "collision/chain_motion.hpp"
#include "collision/spec.hpp"

namespace thom {

enum class PairVerdict : std::int8_t { Free = 0, Colliding = 1, Unknown = 2 };

using PairMask = std::bitset<kMaxPairs>;

class PairTester {
 public:
  PairTester(const CollisionSpec& spec, const Parameters& params);

  int pair_count() const { return static_cast<int>(pairs_.size()); }
  /// The joints (bit k: θ_{k+1}) the distance of the pair depends on: the joints between
  /// the two bodies in the chain, and θ1 for a fixed capsule off axis 1 against a moving one.
  unsigned joints_of(int pair) const { return pairs_[pair].joints; }
  const CollisionSpec& spec() const { return spec_; }
  const ChainMotion& chain() const { return chain_; }

  static constexpr int kPlaneSplits = 2;
  static constexpr int kSubSegmentDepth = 7;

  /// The pair tests over one box (reuses its buffers: one per search).
  class OnBox {
   public:
    explicit OnBox(const PairTester& tester);
    /// x = (θ1, θ2, θ3); in a paving without θ1, θ1 = [0, 0].
    void reset(const Box<3>& x);
    PairVerdict test(int pair);

   private:
    struct Solid {
      bool ready = false;
      CentredPoint a, b;       // endpoints (thom's test)
      Vec3I whole_a, whole_b;  // endpoints over the box (the paper's test)
      std::array<double, 3> mid_a{}, mid_b{};  // approximate endpoints at the midpoint
    };
    Solid& solid(int i);
    PairVerdict plane_test(int pair);
    PairVerdict subsegment_test(int pair);
    const PairTester& t_;
    ChainState state_;
    Vec3I offset_{};
    std::vector<Solid> solids_;
  };

 private:
  struct Pair {
    int a, b;
    Interval radius;  // r_a + r_b
    unsigned joints;  // see joints_of
  };
  const CollisionSpec& spec_;
  ChainMotion chain_;
  std::vector<Pair> pairs_;
};

/// Closest points of the segments [p0, p1] and [q0, q1] in double: their parameters
/// (s, t) in [0, 1]² (Ericson, Real-Time Collision Detection, 5.1.9).
std::array<double, 2> closest_parameters(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                                         const std::array<double, 3>& q0, const std::array<double, 3>& q1);

}  // namespace thom
