#include "collision/collision_analysis.hpp"

#include "arith/constants.hpp"

namespace thom {

bool covers_turn(const Interval& theta) {
  UpwardRounding up;
  return lo(Interval(hi(theta)) - Interval(lo(theta))) >= hi(two_pi_interval());
}

CollisionAnalysis::CollisionAnalysis(const KinematicMap& map, std::shared_ptr<const CollisionSpec> spec,
                                     const Interval& theta2, const Interval& theta3)
    : spec_(std::move(spec)),
      map_(map),
      tester_(*spec_, map.parameters()),
      det_(map),
      uses_theta1_(spec_->uses_theta1()),
      domain_(uses_theta1_ ? spec_->theta1 : Interval(0.0), theta2, theta3) {
  wraps_ = {uses_theta1_ && covers_turn(spec_->theta1), covers_turn(theta2), covers_turn(theta3)};
}

std::vector<FlatBox> CollisionAnalysis::item_boxes() const {
  const std::array<int, 3> parts = {uses_theta1_ ? kItemSplitTheta1 : 1, kItemSplit, kItemSplit};
  std::vector<FlatBox> out;
  auto cut = [&](int axis, int k) {
    const double l = lo(domain_(axis)), h = hi(domain_(axis));
    const double step = (h - l) / parts[axis];
    const double a = k == 0 ? l : l + step * k;
    const double b = k == parts[axis] - 1 ? h : l + step * (k + 1);
    return Interval(a, b, true);
  };
  for (int i = 0; i < parts[0]; ++i)
    for (int j = 0; j < parts[1]; ++j)
      for (int k = 0; k < parts[2]; ++k) {
        PavingState s;
        s.box = Box<3>(cut(0, i), cut(1, j), cut(2, k));
        out.push_back(flatten(s));
      }
  return out;
}

}  // namespace thom
