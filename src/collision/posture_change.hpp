// Can the robot change posture without meeting a singularity or a collision?
//
// Yes, with a certificate: a joint point x (a double) in a free box of a component of
// the posture graph, and a box U proved by interval Newton (ε-inflation, Hansen–Sengupta)
// to hold exactly one solution x' of f(x') = f(x) (the same (ρ², z); θ1' then fixes the
// azimuth, proved by a 1-D interval Newton in 3-D), U disjoint from x (modulo 2π), and
// U inside a free box of the same component: the chain of boxes joining them is a
// collision-free path with det Df of one sign from one inverse solution of the tip
// position to another. Candidates x, x' come from double-precision Newton: first
// around every collision-free cusp (a cuspidal robot changes posture around a cusp, with
// pairs of solutions as close to it as wanted), then in the largest components.
//
// No, only with a proof (injectivity.hpp). Otherwise undecided, with the reason.
#pragma once

#include "collision/collision_report.hpp"

namespace thom {

/// `report` holds the paving, its graph's components and the accessibility verdicts.
PostureReport decide_posture_change(const CollisionAnalysis& a, const PostureGraph& graph,
                                    const CollisionReport& report, const CaseReport& cases);

/// f = (ρ², z) and Df of the centre manipulator in double (for Newton's guesses only).
struct ArmInDouble {
  explicit ArmInDouble(const Parameters& p);
  std::array<double, 2> f(double t2, double t3) const;
  std::array<double, 4> df(double t2, double t3) const;  // row major
  std::array<double, 3> tip(double t2, double t3) const;  // θ1 = 0
  double d2, d3, d4, r2, r3, ca2, sa2, ca3, sa3;
};

/// Every solution of f(y) = target found by Newton from the given starting points
/// (deduplicated, reduced to [−π, π)).
std::vector<std::array<double, 2>> inverse_solutions(const ArmInDouble& arm, const std::array<double, 2>& target,
                                                     const std::vector<std::array<double, 2>>& starts);

}  // namespace thom
