// SIVIA over joint space for the serial BranchAndBound: each box is tested pair by pair
// (pair_test.hpp) and ends free, colliding or, at the precision, undecided. A free box is
// also labelled by the sign of det Df (det_sign.hpp); a free box that may meet the
// singular set is bisected further, down to the singular precision, so that the free boxes of one
// proved sign resolve the aspects near the singular set.
//
// What a box inherits from its parent travels with it (it is part of the box), so a box's
// fate depends on the box alone and the paving is the same whatever the split of the work:
// the pairs already proved free on an ancestor (the first 52 pairs; the others are tested
// again) and whether the whole box is already proved free. As a FlatBox (work items,
// donations, checkpoints): (θ1, θ2, θ3) bounds, then the mask of pairs proved free and
// the free flag, both whole numbers held exactly in doubles.
#pragma once

#include <vector>

#include "collision/det_sign.hpp"
#include "collision/pair_test.hpp"
#include "collision/paving_box.hpp"
#include "search/stats.hpp"
#include "search/work.hpp"

namespace thom {

struct PavingState {
  Box<3> box;
  std::uint64_t free_pairs = 0;  // pairs < kInheritedPairs proved free on an ancestor
  bool free = false;             // every pair proved free on an ancestor
};
inline constexpr int kInheritedPairs = 52;

FlatBox flatten(const PavingState& s);
PavingState unflatten_paving(const FlatBox& f);

class PavingProblem {
 public:
  using BoxType = PavingState;

  /// `uses_theta1`: the paving is over (θ1, θ2, θ3), else over (θ2, θ3) with θ1 = [0, 0].
  /// Boxes not proved free or colliding are cut down to `precision`; free boxes that may
  /// meet the singular set down to `singular_precision` (in θ2, θ3).
  PavingProblem(const PairTester& tester, const DetSign& det, double precision, double singular_precision,
                bool uses_theta1);

  void process(const PavingState& x, std::vector<PavingState>& children, SearchStats& stats);

  std::vector<PavingBox> boxes;

 private:
  void emit(const PavingState& x, PavingClass kind, const PairMask& pairs, int det_sign, SearchStats& stats);
  const PairTester& tester_;
  const DetSign& det_;
  double precision_, singular_precision_;
  int first_axis_;  // 0 with θ1, 1 without
  PairTester::OnBox on_box_;
};

/// Tests every pair over one box: the pairs proved colliding and those left unknown.
struct BoxVerdict {
  PairMask colliding, unknown;
  PavingClass kind() const {
    return colliding.any() ? PavingClass::Colliding : unknown.any() ? PavingClass::Undecided : PavingClass::Free;
  }
};
BoxVerdict test_box(PairTester::OnBox& on_box, const Box<3>& x, int pairs);

std::array<std::uint64_t, 2> mask_words(const PairMask& m);
PairMask mask_of(const std::array<std::uint64_t, 2>& w);

}  // namespace thom
