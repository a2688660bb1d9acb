// One manipulator (or parameter box): its systems, its internal motion, how its search
// domains split into work items, and the serial search of one item. A parallel driver
// distributes the items; `resolve` turns the collected results into the answer.
// src/DESIGN.md §Work items.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "collision/collision_analysis.hpp"
#include "search/case_systems.hpp"
#include "search/internal_motion.hpp"
#include "search/joint_domain.hpp"
#include "search/settings.hpp"
#include "search/sub_cell.hpp"
#include "search/work.hpp"

namespace thom {

class CaseAnalysis {
 public:
  CaseAnalysis(const Parameters& params, const SearchSettings& settings);

  const Parameters& parameters() const { return box_->map.parameters(); }
  const SearchSettings& settings() const { return settings_; }
  const JointDomain& domain() const { return domain_; }
  const InternalMotion& internal_motion() const { return im_; }
  /// A sweep cell that may straddle the onset of internal motion (some of its robots may
  /// have lines, not all provably): it is a boundary whatever its counts, so nothing is
  /// searched for cusps and nodes (settings.skip_straddling; src/DESIGN.md §Internal
  /// motion); a collision paving, which holds for every robot of the box, still is.
  bool skipped() const { return settings_.skip_straddling && im_.may_straddle(); }
  /// The systems of the whole parameter box.
  const CaseSystems& box_systems() const { return *box_; }
  const KinematicMap& map() const { return box_->map; }
  const CuspSystem& cusp_system() const { return box_->cusp(); }
  const BallSystem& ball_system() const { return box_->ball; }
  const MapReadings& readings() const { return box_->readings; }
  /// The collision paving of the case, when the settings ask for one (else null).
  const CollisionAnalysis* collision() const { return collision_.get(); }

  /// Counts of this parameter box by continuation (cusp_continuation.hpp for cusps,
  /// node_continuation.hpp for nodes): when the box has wide parameters (at most three of
  /// them coordinates of the continuation boxes: interval_parameters), no band set
  /// aside for internal motion and cusps are asked for (J the torus, or a box with a
  /// border: src/DESIGN.md §Continuation, "J with a border").
  /// The point searches then run on the centre manipulator, and the continuation items
  /// prove that its counts hold for the whole box.
  bool by_continuation() const { return swept_.has_value(); }
  /// The systems and settings the point searches (cusp, node, pair items) use: the
  /// box's, or its centre's by continuation — searched at a precision of at least
  /// kCentrePrecision (a point search, cheap; the cell's precision, for the continuation
  /// searches, may be far coarser).
  const CaseSystems& search_systems() const { return centre_ ? *centre_ : *box_; }
  const SearchSettings& search_settings() const { return centre_ ? centre_settings_ : settings_; }
  static constexpr double kCentrePrecision = 1e-4;
  /// By continuation, and every robot of the box has the θ2 mirror (model/mirror.hpp)
  /// with J symmetric under it: the continuation searches cover half of their domains,
  /// θ2 ≥ 0 (cusps), m2 ≥ 0 (ball), θ2(a) + θ2(b) ≥ 0 (pairs; src/DESIGN.md §Continuation).
  bool mirrored() const { return mirrored_; }
  /// The wide parameters swept as coordinates (by continuation only).
  const Swept& swept() const { return *swept_; }
  /// The systems the continuation searches read on parameter sub-boxes (sub_cell.hpp): a
  /// cache the items of the cell share, so it changes as they run (by continuation only).
  SubCellSystems& sub_cells() const { return *sub_cells_; }

  /// The cusp items first (they are fast, and node results are resolved against them).
  std::vector<WorkItem> initial_items(std::int32_t cell, std::uint64_t& next_id) const;

  /// Runs one item to the end.
  ItemResult run(const WorkItem& item) const;

 private:
  SearchSettings settings_;
  std::unique_ptr<CaseSystems> box_;
  InternalMotion im_;
  JointDomain domain_;
  std::optional<Swept> swept_;  // set: by continuation
  bool mirrored_ = false;
  std::unique_ptr<CaseSystems> centre_;
  SearchSettings centre_settings_;
  std::unique_ptr<SubCellSystems> sub_cells_;
  std::unique_ptr<CollisionAnalysis> collision_;
};

/// A work item being searched, in slices, able to hand part of its boxes to another
/// worker (load balancing on request).
class ItemRunner {
 public:
  ItemRunner(const CaseAnalysis& analysis, const WorkItem& item);
  ~ItemRunner();

  /// Processes up to `budget` boxes; true when the item is finished.
  bool step(std::size_t budget);
  std::size_t pending() const;
  /// Counters so far.
  SearchStats stats() const;
  /// Some box has been left undecided (what a cell that gives up at its first
  /// undecided box looks at: SearchSettings::give_up_unproved).
  bool undecided_found() const;
  /// Takes up to `count` pending boxes off the bottom of the stack.
  std::vector<FlatBox> donate(std::size_t count);
  /// The boxes still to be searched, bottom of the stack first.
  std::vector<FlatBox> pending_boxes() const;
  /// Everything concluded so far.
  ItemResult result() const;
  /// Everything concluded so far, which the runner then forgets (after a donation the
  /// conclusions so far are reported and the rest continues as a new item).
  ItemResult take_result();

  struct Search;  // one kind's problem and its branch and bound

 private:
  const WorkItem item_;
  std::unique_ptr<Search> search_;
  double seconds_ = 0.0;
};

}  // namespace thom
