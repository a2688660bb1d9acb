// Interval Newton operators (src/DESIGN.md §Interval Newton): Krawczyk and Hansen–Sengupta, both
// preconditioned by the inverse of the midpoint Jacobian.
//   N(X) ⊂ int X  ⇒  X holds exactly one root (for every parameter of the box);
//   N(X) ∩ X = ∅  ⇒  X holds none;  otherwise every root of X lies in X ∩ N(X).
#pragma once

#include "newton/square_system.hpp"

namespace thom {

enum class NewtonOperator { Krawczyk, HansenSengupta };

enum class NewtonVerdict {
  Unique,      // existence and uniqueness proved in the input box; `box` = X ∩ N(X)
  Empty,       // proved root-free
  Contracted,  // `box` = X ∩ N(X) is smaller, nothing proved
  Stalled      // no useful contraction (or the preconditioner is singular)
};

template <int N>
struct NewtonResult {
  NewtonVerdict verdict;
  Box<N> box;
  // Y·F(c) alone is at least twice as wide as X in some coordinate, with ‖I − Y·F'(X)‖∞
  // < 1. Over a parameter box that width is the motion of a root of the system as the
  // parameters vary: the image is at least as wide, so no sub-box of X, nor its
  // ε-inflation, is proved to hold a root for every parameter (src/DESIGN.md §Branch and
  // bound, "Root motion").
  bool root_moves_more = false;
};

/// One operator application on X (with F'(X) supplied, so callers may reuse it).
/// Y = the inverse of the midpoint of `jac` (the operators' preconditioner); false when
/// that midpoint is singular or not finite.
template <int N>
bool preconditioner(const IMatrix<N>& jac, Eigen::Matrix<double, N, N>& y);

template <int N>
NewtonResult<N> newton_step(const SquareSystem<N>& sys, const Box<N>& x, const IMatrix<N>& jac,
                            NewtonOperator op);

/// Applies the operator while it contracts X by at least `min_ratio` in some coordinate
/// (at most max_iter times).
template <int N>
NewtonResult<N> newton_contract(const SquareSystem<N>& sys, const Box<N>& x, NewtonOperator op,
                                int max_iter = 8, double min_ratio = 0.1);

/// A box U known to hold a unique root, shrunk by further iterations towards the root
/// (the result still contains it) until the widths stop decreasing.
template <int N>
Box<N> tighten(const SquareSystem<N>& sys, const Box<N>& u, NewtonOperator op,
               int max_iter = 40);

/// Epsilon-inflation (Rump): from a small box around an approximate root, inflate and
/// try to prove a unique root; the inflated box U (within `limit`) is returned on success.
template <int N>
bool prove_by_inflation(const SquareSystem<N>& sys, const Box<N>& around, const Box<N>& limit,
                        NewtonOperator op, Box<N>& unique_box);

}  // namespace thom
