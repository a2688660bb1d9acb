// The collision side of one case: its capsules resolved for the manipulator, the pair
// tests, the det-sign labels, the domain of the paving and how it splits into work
// items (SearchKind::Collision). The search of an item is PavingProblem; what the items
// report is turned into the answer by resolve_collision (collision_report.hpp).
#pragma once

#include <memory>
#include <vector>

#include "collision/det_sign.hpp"
#include "collision/pair_test.hpp"
#include "collision/paving.hpp"
#include "model/kinematic_map.hpp"

namespace thom {

class CollisionAnalysis {
 public:
  /// `theta2`, `theta3`: the joint box J of the case (the paving's (θ2, θ3) domain).
  CollisionAnalysis(const KinematicMap& map, std::shared_ptr<const CollisionSpec> spec, const Interval& theta2,
                    const Interval& theta3);

  const CollisionSpec& spec() const { return *spec_; }
  const KinematicMap& map() const { return map_; }
  const PairTester& tester() const { return tester_; }
  const DetSign& det_sign() const { return det_; }
  /// The paving is over (θ1, θ2, θ3) (else θ1 drops out: over (θ2, θ3), θ1 = [0, 0]).
  bool uses_theta1() const { return uses_theta1_; }
  int dimension() const { return uses_theta1_ ? 3 : 2; }
  /// (θ1 or [0, 0], θ2, θ3).
  const Box<3>& domain() const { return domain_; }
  /// The paving's work items: the domain cut into a grid, one box each.
  std::vector<FlatBox> item_boxes() const;
  /// Joint box of (θ2, θ3) wrapping around (the domain covers the circle) per axis 0..2.
  const std::array<bool, 3>& wraps() const { return wraps_; }

  static constexpr int kItemSplit = 8;        // items per joint axis (θ2, θ3)
  static constexpr int kItemSplitTheta1 = 4;  // items along θ1 in a 3-D paving

 private:
  std::shared_ptr<const CollisionSpec> spec_;
  const KinematicMap& map_;
  PairTester tester_;
  DetSign det_;
  bool uses_theta1_;
  Box<3> domain_;
  std::array<bool, 3> wraps_{};
};

/// The interval covers a whole turn (its width is at least 2π).
bool covers_turn(const Interval& theta);

}  // namespace thom
