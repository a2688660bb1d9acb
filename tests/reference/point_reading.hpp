// Everything the oracle knows about a manipulator at one joint point θ = (θ2, θ3): the
// tip, f = (ρ², z), Df, det Df and its gradient, the cusp system F = Df·w with
// w = (−∂det/∂θ3, ∂det/∂θ2) and its Jacobian. All derivatives come from one truncated
// Taylor series of order 3 pushed through the Denavit–Hartenberg chain (taylor.hpp).
//
// When r3 = β3 = 0 the tip in the joint-2 frame is (p_x(θ3), 0, p_z(θ3)), so θ2 moves it
// only by rotating p_x about axis 2: ∂f/∂θ2 = p_x·c with c = (2(x v_x + y v_y), v_z),
// v = RotX(α2)·RotZ(θ2)·(0, 1, 0), and det Df = p_x·G with G = c_1 ∂z/∂θ3 − c_2 ∂ρ²/∂θ3.
// `evaluate_reduced` computes G this way, as a series, without dividing by p_x: it is
// exact on the internal-motion lines (p_x = 0) too. Its cusp system is H = Df·w_G with
// w_G = (−∂G/∂θ3, ∂G/∂θ2); on G = 0, F = p_x·H.
#pragma once

#include <array>

#include "design.hpp"

namespace reference {

template <class T>
using Vec2 = std::array<T, 2>;
template <class T>
using Mat2 = std::array<std::array<T, 2>, 2>;  // m[row][column]

template <class T>
struct PointReading {
  T x, y, z;
  Vec2<T> f;         // (ρ², z)
  Mat2<T> df;        // df[i][j] = ∂f_i/∂θ_j (j = 0: θ2, 1: θ3)
  T det;             // det Df
  Vec2<T> grad_det;  // (∂det/∂θ2, ∂det/∂θ3)
  Vec2<T> w;         // (−∂det/∂θ3, ∂det/∂θ2): tangent to the singular curve
  Vec2<T> cusp;      // F = Df·w
  Mat2<T> cusp_jacobian;  // ∂F_i/∂θ_j
  // Filled by evaluate_reduced only (r3 = β3 = 0):
  T px;                     // p_x(θ3), the distance of the tip from joint axis 2 (signed)
  T g;                      // G = det Df / p_x, the reduced determinant
  Vec2<T> grad_g;           // (∂G/∂θ2, ∂G/∂θ3)
  Vec2<T> w_g;              // (−∂G/∂θ3, ∂G/∂θ2): tangent to {G = 0}
  Vec2<T> reduced_cusp;     // H = Df·w_G
  Mat2<T> reduced_cusp_jacobian;  // ∂H_i/∂θ_j
};

/// How much of the reading is needed: derivatives of f of order 1 (det), 2 (w, F) or
/// 3 (the Jacobian of F). Lower orders are cheaper; unneeded fields stay zero.
template <class T>
PointReading<T> evaluate(const DesignValues<T>& p, const T& theta2, const T& theta3,
                         int order = 3);

/// The same reading and, in addition, p_x, G, ∇G, w_G, H and (order 3) its Jacobian.
/// Only for r3 = β3 = 0 (has_factored_determinant); G needs order ≥ 1, w_G and H ≥ 2.
template <class T>
PointReading<T> evaluate_reduced(const DesignValues<T>& p, const T& theta2, const T& theta3,
                                 int order = 3);

/// r3 = β3 = 0 exactly: the tip's joint-2 frame coordinate p_y vanishes identically and
/// det Df = p_x·G.
template <class T>
bool has_factored_determinant(const DesignValues<T>& p) {
  return p.r3 == 0 && p.beta3 == 0;
}

/// The tip in the frame of joint 2 (p_x, p_y, p_z) and d/dθ3 of it, at θ3.
template <class T>
std::array<Vec2<T>, 3> joint2_tip(const DesignValues<T>& p, const T& theta3);

/// When r3 = β3 = 0 the determinant factors as det = p_x(θ3)·G(θ) (thom's σ); G and
/// ∇G from det, ∇det and p_x by the quotient rule (undefined where p_x = 0).
template <class T>
struct ReducedDeterminant {
  T value;
  Vec2<T> grad;
};
template <class T>
ReducedDeterminant<T> reduced_determinant(const DesignValues<T>& p, const T& theta2,
                                          const T& theta3);

}  // namespace reference
