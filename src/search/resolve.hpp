// From the raw results of all work items of one case to its answer: cusps found twice
// (across item borders) merged, ball roots at r = 0 matched with certified cusps, node
// pairs found in several lifts merged, everything filtered by J and the bands.
#pragma once

#include <vector>

#include "search/case_analysis.hpp"

namespace thom {

struct CaseReport {
  std::vector<CuspRecord> cusps;  // sorted by θ2, then θ3
  std::vector<NodeRecord> nodes;  // sorted by the first point
  std::vector<UndecidedBox<2>> cusp_undecided;
  std::vector<UndecidedBox<4>> node_undecided;
  SearchStats cusp_stats, node_stats;
  double cusp_seconds = 0.0, node_seconds = 0.0;  // summed over items
  int ball_roots_at_cusps = 0;    // ball roots at r = 0 matched with a cusp
  int cusps_without_ball_root = 0;  // consistency check: 0 when both searches ran
  bool cusps_searched = false, nodes_searched = false;

  /// Counts hold for every parameter of the box: nothing left undecided.
  bool cusps_proved() const { return cusps_searched && cusp_undecided.empty(); }
  bool nodes_proved() const { return nodes_searched && node_undecided.empty(); }
};

/// Collects item results of one case as they arrive.
class CaseCollector {
 public:
  void add(const ItemResult& r);
  CaseReport resolve(const CaseAnalysis& analysis) const;

  const std::vector<CuspRecord>& raw_cusps() const { return cusps_; }
  std::size_t items_done(SearchKind k) const { return k == SearchKind::Cusp ? cusp_items_ : node_items_; }

 private:
  std::vector<CuspRecord> cusps_;
  std::vector<UndecidedBox<2>> cusp_undecided_;
  std::vector<BallRoot> ball_roots_;
  std::vector<UndecidedBox<4>> node_undecided_;
  SearchStats cusp_stats_, node_stats_;
  double cusp_seconds_ = 0.0, node_seconds_ = 0.0;
  std::size_t cusp_items_ = 0, node_items_ = 0;
};

/// Cusps certified twice merged into one (same root: one tight box inside the other's
/// uniqueness box); pairs that cannot be told apart are kept and reported undecided.
std::vector<CuspRecord> merge_cusps(std::vector<CuspRecord> raw,
                                    std::vector<UndecidedBox<2>>& undecided);

}  // namespace thom
