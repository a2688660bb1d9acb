// Units of work that a parallel driver hands out, and what comes back. Plain data, so
// any transport (MPI messages, checkpoint files) can carry them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "collision/paving_box.hpp"
#include "search/records.hpp"
#include "search/stats.hpp"

namespace thom {

/// Cusp: joint boxes, cusp system. Node: ball boxes near the diagonal, ball system.
/// Pair: pairs of joint boxes far from the diagonal, system (3). CuspContinuation: boxes
/// (θ2, θ3, q1, q2, q3) of J × P where the cusp system must be regular (cusp counts over a
/// parameter box by continuation, cusp_continuation.hpp). BallContinuation,
/// PairContinuation: boxes (ball or pair coordinates, q1, q2, q3) where the ball system and
/// system (3) must be regular (node counts by continuation, node_continuation.hpp).
/// Collision: boxes of the collision paving, (θ1, θ2, θ3) and their inherited state
/// (collision/paving.hpp). src/DESIGN.md §Work items. The values are stored in
/// checkpoints (io/FORMAT.md): never renumber them.
enum class SearchKind : int {
  Cusp = 0,
  Node = 1,
  Pair = 2,
  CuspContinuation = 3,
  BallContinuation = 4,
  PairContinuation = 5,
  Collision = 6
};
constexpr int kLastSearchKind = 6;
/// The kinds that prove a count over a parameter box (cusp_continuation.hpp, node_continuation.hpp).
constexpr bool is_continuation(SearchKind k) {
  return k == SearchKind::CuspContinuation || k == SearchKind::BallContinuation || k == SearchKind::PairContinuation;
}

/// A box of up to kFlatDims dimensions as (lo, hi) pairs (unused ones zero).
constexpr int kFlatDims = 7;  // a continuation box of 4 variables and 3 parameters
using FlatBox = std::array<double, 2 * kFlatDims>;

template <int N>
FlatBox flatten(const Box<N>& b) {
  FlatBox f{};
  for (int i = 0; i < N; ++i) f[2 * i] = lo(b(i)), f[2 * i + 1] = hi(b(i));
  return f;
}
template <int N>
Box<N> unflatten(const FlatBox& f) {
  Box<N> b;
  for (int i = 0; i < N; ++i) b(i) = Interval(f[2 * i], f[2 * i + 1], true);
  return b;
}

struct WorkItem {
  std::uint64_t id = 0;
  std::int32_t cell = 0;  // the parameter box (sweep cell) it belongs to
  SearchKind kind = SearchKind::Cusp;
  std::vector<FlatBox> boxes;
};

struct ItemResult {
  std::uint64_t id = 0;
  std::int32_t cell = 0;
  SearchKind kind = SearchKind::Cusp;
  std::vector<CuspRecord> cusps;
  std::vector<UndecidedBox<2>> cusp_undecided;
  std::vector<BallRoot> ball_roots;
  std::vector<BallRoot> pair_roots;            // (a, b) boxes of system (3)
  std::vector<UndecidedBox<4>> node_undecided;  // ball boxes (m2, m3, r, φ)
  std::vector<UndecidedBox<4>> pair_undecided;  // pair boxes (θ2, θ3 of a, of b)
  std::vector<PavingBox> paving;                // boxes of the collision paving
  SearchStats stats;
  double seconds = 0.0;
};

}  // namespace thom
