// One manipulator (or parameter box): its systems, its internal motion, how its search
// domains split into work items, and the serial search of one item. A parallel driver
// distributes the items; `resolve` turns the collected results into the answer.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <variant>

#include "collision/collision_analysis.hpp"
#include "model/kinematic_map.hpp"
#include "search/branch_and_bound.hpp"
#include "search/cusp_search.hpp"
#include "search/internal_motion.hpp"
#include "search/joint_domain.hpp"
#include "search/node_search.hpp"
#include "search/pair_search.hpp"
#include "search/regularity_search.hpp"
#include "search/settings.hpp"
#include "search/singular_cover.hpp"
#include "search/work.hpp"
#include "systems/ball_system.hpp"
#include "systems/cusp_system.hpp"
#include "systems/map_readings.hpp"
#include "systems/pair_system.hpp"

namespace thom {

class CaseAnalysis {
 public:
  CaseAnalysis(const Parameters& params, const SearchSettings& settings);

  const Parameters& parameters() const { return map_.parameters(); }
  const SearchSettings& settings() const { return settings_; }
  const KinematicMap& map() const { return map_; }
  const CuspSystem& cusp_system() const { return cusp_; }
  const BallSystem& ball_system() const { return ball_; }
  const MapReadings& readings() const { return readings_; }
  const PairSystem& pair_system() const { return pair_; }
  const SingularCover& singular_cover() const { return cover_; }
  const JointDomain& domain() const { return domain_; }
  const InternalMotion& internal_motion() const { return im_; }
  /// The collision paving of the case, when the settings ask for one (else null).
  const CollisionAnalysis* collision() const { return collision_.get(); }

  /// Cusp counts of this parameter box by continuation (regularity_search.hpp): when
  /// the box has one or two interval parameters, no band set aside for internal motion,
  /// J is the whole torus and only cusps are asked for. The cusp search then runs on the centre manipulator, and Regular items
  /// prove that its count holds for the whole box.
  bool by_continuation() const { return swept_.has_value(); }
  /// The system the cusp items search: the box's, or its centre's by continuation.
  const CuspSystem& cusp_search_system() const { return centre_cusp_ ? *centre_cusp_ : cusp_; }
  /// Their settings: by continuation the centre is searched at a precision of at least
  /// kCentrePrecision (a point search, cheap; the cell's precision, for the regularity
  /// search, may be far coarser).
  const SearchSettings& cusp_search_settings() const { return centre_cusp_ ? centre_settings_ : settings_; }
  static constexpr double kCentrePrecision = 1e-4;
  /// The interval parameters (by continuation only).
  const std::array<int, 2>& swept() const { return *swept_; }

  /// The cusp items first (they are fast, and node results are resolved against them).
  std::vector<WorkItem> initial_items(std::int32_t cell, std::uint64_t& next_id) const;

  /// Runs one item to the end.
  ItemResult run(const WorkItem& item) const;

 private:
  KinematicMap map_;
  SearchSettings settings_;
  CuspSystem cusp_;
  BallSystem ball_;
  MapReadings readings_;
  PairSystem pair_;
  SingularCover cover_;
  InternalMotion im_;
  JointDomain domain_;
  std::optional<std::array<int, 2>> swept_;  // set: by continuation
  std::unique_ptr<KinematicMap> centre_map_;
  std::unique_ptr<CuspSystem> centre_cusp_;
  SearchSettings centre_settings_;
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
  /// Takes up to `count` pending boxes off the bottom of the stack.
  std::vector<FlatBox> donate(std::size_t count);
  /// The boxes still to be searched, bottom of the stack first.
  std::vector<FlatBox> pending_boxes() const;
  /// Everything concluded so far.
  ItemResult result() const;
  /// Everything concluded so far, which the runner then forgets (after a donation the
  /// conclusions so far are reported and the rest continues as a new item).
  ItemResult take_result();

 private:
  struct Cusp;
  struct Node;
  struct Pair;
  struct Regular;
  struct Collision;
  template <class F>
  decltype(auto) visit(F&& f) const;
  const WorkItem item_;
  std::unique_ptr<Cusp> cusp_;
  std::unique_ptr<Node> node_;
  std::unique_ptr<Pair> pair_;
  std::unique_ptr<Regular> regular_;
  std::unique_ptr<Collision> collision_;
  double seconds_ = 0.0;
};

}  // namespace thom
