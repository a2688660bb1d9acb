// Newton's method in MPFR for the two square systems whose roots the oracle reports:
//   cusp system (paper eq. 2):  Df(θ)·w(θ) = 0                    θ ∈ R²
//   node system (paper eq. 3):  f(a) = f(b), det Df(a) = det Df(b) = 0,   (a, b) ∈ R⁴
// and, for r3 = β3 = 0 (det Df = p_x·G, point_reading.hpp), their reduced forms
//   reduced cusp system:  H(θ) = Df(θ)·w_G(θ) = 0
//   reduced node system:  f(a) = f(b), G(a) = G(b) = 0
// whose roots off the internal-motion lines {p_x = 0} are the same, but which stay
// regular near and on the lines, where F ≡ 0 and ∇det = 0.
// A result is returned only when the iteration converged: the last step and the
// residual are below 1e-50 (with 266-bit numbers Newton's quadratic convergence reaches
// that in a few steps from any start in the basin), and it never wandered further than
// `max_travel` from the start.
#pragma once

#include <array>
#include <optional>

#include "design.hpp"
#include "point_reading.hpp"

namespace reference {

struct NewtonOptions {
  int max_iterations = 60;
  double max_travel = 0.5;  // radians, in the max norm
  double tolerance = 1e-50;
};

using JointPoint = Vec2<Real>;
using JointPair = std::array<Real, 4>;  // (a2, a3, b2, b3)

std::optional<JointPoint> newton_cusp(const DesignValues<Real>& p, const JointPoint& start,
                                      const NewtonOptions& options = {});

std::optional<JointPair> newton_node(const DesignValues<Real>& p, const JointPair& start,
                                     const NewtonOptions& options = {});

std::optional<JointPoint> newton_reduced_cusp(const DesignValues<Real>& p, const JointPoint& start,
                                              const NewtonOptions& options = {});

std::optional<JointPair> newton_reduced_node(const DesignValues<Real>& p, const JointPair& start,
                                             const NewtonOptions& options = {});

/// The node system's value at a pair (for residual checks).
std::array<Real, 4> node_system(const DesignValues<Real>& p, const JointPair& x);

/// Solves the n×n system a·x = b (n ≤ 4) by Gaussian elimination with partial pivoting;
/// false when a pivot is exactly zero.
template <int Size>
bool solve_linear(std::array<std::array<Real, Size>, Size> a, std::array<Real, Size> b,
                  std::array<Real, Size>& x);

}  // namespace reference
