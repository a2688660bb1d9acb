// Branch and bound for nodes far from the diagonal, on pairs of joint boxes (a, b) with
// system (3). There the two points are separated, the system is regular, and the tests
// on each point (σ(a) ∋ 0, σ(b) ∋ 0, f(a) ∩ f(b) ≠ ∅) are as tight as on a single joint
// box. Pairs closer than `near` on the torus are left to the ball system.
// src/DESIGN.md §Pair system.
#pragma once

#include <vector>

#include "search/joint_domain.hpp"
#include "search/records.hpp"
#include "search/singular_cover.hpp"
#include "search/settings.hpp"
#include "search/stats.hpp"
#include "systems/pair_system.hpp"

namespace thom {

/// Pairs within this max-norm distance on the torus are searched in ball coordinates.
constexpr double kNearPairs = 0.5;

/// Largest distance to 2πZ of the points of d.
double torus_gap_sup(const Interval& d);

/// The cheap tests on a pair box (a, b): the other order of an unordered pair, near
/// the diagonal (the ball system's part), a point in a set-aside band, or no singular
/// pair with one image (pair_test.hpp). With `deviation`: for a parameter sub-box.
/// `near`: the max-norm distance below which pairs are the ball system's.
bool pair_box_excluded(const Box<4>& x, const JointDomain& domain, const SingularCover& cover,
                       const MapReadings& map, const Deviations* deviation = nullptr, double near = kNearPairs);

class PairProblem {
 public:
  using BoxType = Box<4>;  // (θ2, θ3) of a, then of b

  PairProblem(const PairSystem& system, const MapReadings& map, const SingularCover& cover,
              const JointDomain& domain, const SearchSettings& settings);

  void process(const Box<4>& x, std::vector<Box<4>>& children, SearchStats& stats) {
    step(x, children, stats, false);
  }
  /// One box; `deep`: below the precision, down to the floor (deep_attack.hpp).
  void step(const Box<4>& x, std::vector<Box<4>>& children, SearchStats& stats, bool deep);

  std::vector<BallRoot> roots;  // boxes in pair coordinates
  std::vector<UndecidedBox<4>> undecided;

 private:
  void certify(const Box<4>& unique, SearchStats& stats);

  const PairSystem& sys_;
  const MapReadings& map_;
  const SingularCover& cover_;
  const JointDomain& domain_;
  const SearchSettings& settings_;
  Box<4> limit_;
};

}  // namespace thom
