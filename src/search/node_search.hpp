// Branch and bound for nodes (and cusps) on the ball system. Cheap tests on the two
// joint boxes x± come first (pair difference within the domain, J, bands, σ(x±) ∋ 0,
// f(x+) ∩ f(x−) ≠ ∅), then the ball system itself, then interval Newton.
// src/DESIGN.md §Ball system.
#pragma once

#include <vector>

#include "search/joint_domain.hpp"
#include "search/records.hpp"
#include "search/singular_cover.hpp"
#include "search/settings.hpp"
#include "search/stats.hpp"
#include "systems/ball_system.hpp"
#include "systems/map_readings.hpp"

namespace thom {

/// The cheap tests on the two joint boxes x± of a ball box: no real pair (r < 0), a
/// difference outside the square of lifts, a point outside J or in a set-aside band, or
/// no singular pair with one image (pair_test.hpp). For the parameters of a sub-box of
/// the map's with `deviation`.
bool ball_box_excluded(const Box<4>& x, const JointDomain& domain, const SingularCover& cover,
                       const MapReadings& map, const Deviations* deviation = nullptr);

class NodeProblem {
 public:
  using BoxType = Box<4>;

  NodeProblem(const BallSystem& ball, const MapReadings& map, const SingularCover& cover,
              const JointDomain& domain, const SearchSettings& settings);

  void process(const Box<4>& x, std::vector<Box<4>>& children, SearchStats& stats) {
    step(x, children, stats, false);
  }
  /// One box; `deep`: below the precision, down to the floor (deep_attack.hpp).
  void step(const Box<4>& x, std::vector<Box<4>>& children, SearchStats& stats, bool deep);

  std::vector<BallRoot> roots;
  std::vector<UndecidedBox<4>> undecided;

 private:
  void certify(const Box<4>& unique, SearchStats& stats);

  const BallSystem& ball_;
  const MapReadings& map_;
  const SingularCover& cover_;
  const JointDomain& domain_;
  const SearchSettings& settings_;
  Box<4> limit_;
};

}  // namespace thom
