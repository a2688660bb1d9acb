// From the raw results of all work items of one case to its answer: cusps found twice
// (across item borders) merged, ball roots at r = 0 matched with certified cusps, node
// pairs found in several lifts merged, everything filtered by J and the bands.
// src/DESIGN.md §Resolution.
#pragma once

#include <vector>

#include "search/case_analysis.hpp"

namespace thom {

struct CaseReport {
  std::vector<CuspRecord> cusps;  // sorted by θ2, then θ3
  std::vector<NodeRecord> nodes;  // sorted by the first point
  std::vector<UndecidedBox<2>> cusp_undecided;
  std::vector<UndecidedBox<4>> node_undecided;  // ball coordinates (m2, m3, r, φ)
  std::vector<UndecidedBox<4>> pair_undecided;  // pair coordinates (θ2, θ3 of both points)
  SearchStats cusp_stats, node_stats;
  double cusp_seconds = 0.0, node_seconds = 0.0;  // summed over items
  int ball_roots_at_cusps = 0;    // ball roots at r = 0 matched with a cusp
  int cusps_without_ball_root = 0;  // consistency check: 0 when both searches ran
  bool cusps_searched = false, nodes_searched = false;
  bool cusps_at_centre = false;  // by continuation: the count holds for the whole box, the
                                 // cusp boxes are those of its centre manipulator
  bool nodes_at_centre = false;  // the same for the nodes (node_continuation.hpp)
  bool given_up = false;  // a sweep cell whose search stopped at its first undecided box
                          // (SearchSettings::give_up_unproved): no count, no box kept
  bool straddling = false;  // not searched: some robots of the box may have internal motion
                            // and others not (SearchSettings::skip_straddling); no count
                            // holds for all of them

  /// Counts hold for every parameter of the box: nothing left undecided.
  bool cusps_proved() const { return cusps_searched && !given_up && cusp_undecided.empty(); }
  bool nodes_proved() const {
    return nodes_searched && !given_up && node_undecided.empty() && pair_undecided.empty();
  }
  /// Undecided boxes narrower than their root's motion (Undecided::RootMotion).
  std::size_t root_motion_boxes() const;
};

/// The raw results of one case's items as they arrive (plain data, so a checkpoint can
/// store it and a resumed run continue from it).
struct CaseCollector {
  std::vector<CuspRecord> cusps;
  std::vector<UndecidedBox<2>> cusp_undecided;
  std::vector<BallRoot> ball_roots;
  std::vector<BallRoot> pair_roots;
  std::vector<UndecidedBox<4>> node_undecided;
  std::vector<UndecidedBox<4>> pair_undecided;
  SearchStats cusp_stats, node_stats;
  double cusp_seconds = 0.0, node_seconds = 0.0;
  std::uint64_t cusp_items = 0, node_items = 0;  // items completed

  void add(const ItemResult& r);
  /// Some box is left undecided.
  bool any_undecided() const { return !cusp_undecided.empty() || !node_undecided.empty() || !pair_undecided.empty(); }
  /// The search of a cell that gives up (at its first undecided box, or past its box
  /// budget) may stop (or has).
  bool given_up(const SearchSettings& s) const {
    return (s.give_up_unproved && any_undecided()) ||
           (s.give_up_after_boxes > 0 && cusp_stats.boxes + node_stats.boxes > s.give_up_after_boxes);
  }
  CaseReport resolve(const CaseAnalysis& analysis) const;
};

/// Cusps certified twice merged into one (same root: one tight box inside the other's
/// uniqueness box); pairs that cannot be told apart are kept and reported undecided.
std::vector<CuspRecord> merge_cusps(std::vector<CuspRecord> raw,
                                    std::vector<UndecidedBox<2>>& undecided);

}  // namespace thom
