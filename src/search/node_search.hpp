// Branch and bound for nodes (and cusps) on the ball system. Cheap tests on the two
// joint boxes x± come first (pair difference within the domain, J, bands, σ(x±) ∋ 0,
// f(x+) ∩ f(x−) ≠ ∅), then the ball system itself, then interval Newton.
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

class NodeProblem {
 public:
  using BoxType = Box<4>;

  NodeProblem(const BallSystem& ball, const MapReadings& map, const SingularCover& cover,
              const JointDomain& domain, const SearchSettings& settings);

  void process(const Box<4>& x, std::vector<Box<4>>& children, SearchStats& stats);

  std::vector<BallRoot> roots;
  std::vector<UndecidedBox<4>> undecided;

 private:
  bool excluded_by_pair(const Box<4>& x) const;
  void certify(const Box<4>& unique, SearchStats& stats);

  const BallSystem& ball_;
  const MapReadings& map_;
  const SingularCover& cover_;
  const JointDomain& domain_;
  const SearchSettings& settings_;
  Box<4> limit_;
};

}  // namespace thom
