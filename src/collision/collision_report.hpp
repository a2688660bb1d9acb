// What the collision analysis of one case concludes, from the paving its work items
// collected and the case's certified cusps and nodes: the paving (sorted), the
// collision-free aspects (posture_graph.hpp), the accessibility of every cusp and node
// point, the verdicts of the paths, and whether the robot can change posture without a
// singularity or a collision (posture_change.hpp).
#pragma once

#include <string>
#include <vector>

#include "collision/collision_analysis.hpp"
#include "collision/posture_graph.hpp"
#include "search/resolve.hpp"

namespace thom {

/// Accessibility of one joint point (θ2, θ3) of a cusp or a node.
enum class Access : std::int8_t {
  Free = 0,        // collision-free (in 3-D: for every θ1 of the range)
  Colliding = 1,   // colliding (in 3-D: for every θ1)
  Undecided = 2,   // neither proved
  PartlyFree = 3,  // 3-D: free for the θ1 intervals listed, colliding or undecided elsewhere
};
struct Accessibility {
  Access verdict = Access::Undecided;
  std::vector<Interval> free_theta1;  // 3-D: θ1 intervals proved free (merged)
};

/// A path u ∈ [0, S] (S segments; segment k is u ∈ [k, k + 1]).
struct PathReport {
  std::string name;
  std::int8_t collision = 2;  // 0 collision-free (proved), 1 colliding (proved), 2 undecided
  Interval first_collision;   // 1: encloses the first u where it collides; 2: the first u
                              // not proved free and where it may collide (empty interval
                              // bounds NaN when collision-free)
  std::int8_t singular = 2;   // 0 singularity-free (det sign proved constant), 1 crosses
                              // the singular set (det changes sign, proved), 2 undecided
  std::int8_t det_sign = 0;   // the constant sign when singularity-free
  std::vector<Interval> crossings;   // u intervals each holding a proved sign change of det
  std::vector<Interval> may_vanish;  // u intervals where det may vanish, nothing proved
};

enum class PostureVerdict : std::int8_t { Yes = 0, No = 1, Undecided = 2, NotAnalysed = 3 };

struct PostureReport {
  PostureVerdict verdict = PostureVerdict::NotAnalysed;
  std::string reason;
  // Yes: two joint points with one tip position, in free boxes of one component.
  Box<3> first, second;       // (θ1, θ2, θ3) enclosures (first: a point; second: proved
                              // by interval Newton to hold the unique other solution)
  Box<2> workspace;           // (ρ², z) of both
  Vec3I tip{};                // the tip in the world frame
  std::int32_t component = -1;
  std::int8_t det_sign = 0;
  std::vector<Box<3>> chain;  // free boxes of the component joining them, face to face
  std::uint64_t candidates = 0;  // candidate pairs examined
};

struct CollisionReport {
  bool analysed = false;
  int dimension = 2;
  std::vector<PavingBox> free, colliding, undecided;  // each sorted
  std::vector<std::int32_t> free_component;           // per free box; −1: det sign not proved
  std::vector<ComponentInfo> components;
  std::vector<Accessibility> cusps;                // per certified cusp of the report
  std::vector<std::array<Accessibility, 2>> nodes;  // per node: both joint points
  std::vector<PathReport> paths;
  PostureReport posture;
  SearchStats stats;         // of the paving
  double seconds = 0.0;      // paving, summed over items
  double analysis_seconds = 0.0;  // accessibility, paths, components, posture change
};

/// The raw paving boxes of a case as its items arrive.
struct CollisionCollector {
  std::vector<PavingBox> boxes;
  SearchStats stats;
  double seconds = 0.0;
  std::uint64_t items = 0;
  void add(const ItemResult& r);
};

/// The whole answer. `cases`: the resolved cusps and nodes of the case.
CollisionReport resolve_collision(const CollisionAnalysis& analysis, const CollisionCollector& collected,
                                  const CaseReport& cases);

/// Canonical order of boxes (by their bounds).
bool paving_less(const PavingBox& a, const PavingBox& b);

}  // namespace thom
