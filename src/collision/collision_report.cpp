#include "collision/collision_report.hpp"

#include <algorithm>
#include <chrono>

#include "collision/accessibility.hpp"
#include "collision/posture_change.hpp"

namespace thom {

bool paving_less(const PavingBox& a, const PavingBox& b) {
  for (int i = 0; i < 3; ++i) {
    if (lo(a.box(i)) != lo(b.box(i))) return lo(a.box(i)) < lo(b.box(i));
    if (hi(a.box(i)) != hi(b.box(i))) return hi(a.box(i)) < hi(b.box(i));
  }
  return false;
}

void CollisionCollector::add(const ItemResult& r) {
  boxes.insert(boxes.end(), r.paving.begin(), r.paving.end());
  stats += r.stats;
  seconds += r.seconds;
  ++items;
}

CollisionReport resolve_collision(const CollisionAnalysis& a, const CollisionCollector& collected,
                                  const CaseReport& cases) {
  const auto t0 = std::chrono::steady_clock::now();
  UpwardRounding up;
  CollisionReport r;
  r.analysed = true;
  r.dimension = a.dimension();
  r.stats = collected.stats;
  r.seconds = collected.seconds;
  for (const PavingBox& b : collected.boxes) {
    if (b.kind == PavingClass::Free) r.free.push_back(b);
    else if (b.kind == PavingClass::Colliding) r.colliding.push_back(b);
    else r.undecided.push_back(b);
  }
  for (auto* list : {&r.free, &r.colliding, &r.undecided}) std::sort(list->begin(), list->end(), paving_less);

  const PostureGraph graph(r.free, r.dimension, a.wraps(), a.domain());
  r.free_component = graph.components_of_boxes();
  r.components = graph.components();

  PairTester::OnBox on_box(a.tester());
  for (const CuspRecord& c : cases.cusps) r.cusps.push_back(point_access(a, on_box, c.tight));
  for (const NodeRecord& n : cases.nodes)
    r.nodes.push_back({point_access(a, on_box, n.first), point_access(a, on_box, n.second)});
  for (const PathSpec& p : a.spec().paths) r.paths.push_back(path_report(a, on_box, p));
  r.posture = decide_posture_change(a, graph, r, cases);
  r.analysis_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace thom
