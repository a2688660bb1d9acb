// The wide parameters of a box that the continuation searches take as coordinates
// (src/DESIGN.md §Continuation). A continuation box is (x, q1, q2, q3): x the variables
// of a square system, q the swept parameters' intervals; an unused q is [0, 0], and a
// wide parameter beyond the third stays an interval coefficient, which the
// continuation argument allows (every box is settled for all of its parameters).
#pragma once

#include <array>
#include <optional>

#include "arith/box.hpp"
#include "model/parameters.hpp"

namespace thom {

/// A parameter interval at most this wide (relative) is a decimal's enclosure or a
/// tolerance far below any search precision: it stays an interval coefficient, as for
/// a point manipulator, and is not a coordinate of the boxes (the proofs hold for
/// every value of it all the same).
constexpr double kThinParameter = 1e-9;
bool wide_parameter(const Interval& x);

/// Parameters swept as coordinates at most.
constexpr int kSwept = 3;
/// Indices into Parameters::kNames, in index order; −1 after the last one used.
using Swept = std::array<int, kSwept>;

/// The parameters of a box wider than kThinParameter that become coordinates: up to
/// kSwept of them, the widest (relative; ties by index) when there are more. Nothing
/// for a (nearly) point box.
std::optional<Swept> interval_parameters(const Parameters& p);

/// A box of the variables `x` followed by the swept parameters' intervals of `cell`.
template <int N>
Box<N + kSwept> with_parameters(const Box<N>& x, const Parameters& cell, const Swept& swept) {
  Box<N + kSwept> b;
  b.template head<N>() = x;
  for (int k = 0; k < kSwept; ++k) b(N + k) = swept[k] >= 0 ? cell[swept[k]] : Interval(0.0);
  return b;
}

/// The parameters of the cell with the swept ones taken from the last kSwept
/// coordinates of a continuation box.
template <int M>
Parameters parameters_at(const Parameters& cell, const Swept& swept, const Box<M>& b) {
  Parameters p = cell;
  for (int k = 0; k < kSwept; ++k)
    if (swept[k] >= 0) p[swept[k]] = b(M - kSwept + k);
  return p;
}

/// The variables of a continuation box.
template <int N>
Box<N> variables_of(const Box<N + kSwept>& b) {
  return b.template head<N>();
}

}  // namespace thom
