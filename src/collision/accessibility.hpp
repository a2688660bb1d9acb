// Verdicts at given joint points and along given paths, proved with the same pair tests
// as the paving, directly on the small boxes concerned (a certified cusp's tight box,
// the boxes of a path) rather than read off the paving.
#pragma once

#include "collision/collision_report.hpp"

namespace thom {

/// Free / colliding over the whole box x, else undecided; where undecided, x is cut in
/// halves (in the axes from `first_axis`) up to `depth` levels.
PavingClass classify_box(PairTester::OnBox& on_box, const Box<3>& x, int pairs, int depth, int first_axis);

/// The accessibility of the joint points of `joint` (a certified root's tight box):
/// in 3-D, the θ1 range is cut down to the paving precision and the free parts merged.
Accessibility point_access(const CollisionAnalysis& a, PairTester::OnBox& on_box, const Box<2>& joint);

/// Collision and singularity verdicts of a path: each segment's parameter interval is cut
/// until its joint boxes are narrower than the paving precision.
PathReport path_report(const CollisionAnalysis& a, PairTester::OnBox& on_box, const PathSpec& path);

/// The joint box of the points of segment [w0, w1] with parameter t ∈ [t0, t1].
Box<3> segment_box(const Vec3I& w0, const Vec3I& w1, double t0, double t1);

}  // namespace thom
