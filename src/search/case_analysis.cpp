#include "search/case_analysis.hpp"

#include <algorithm>
#include <chrono>

#include "search/ball_domain.hpp"

namespace thom {

namespace {
InternalMotion internal_motion_of(const KinematicMap& map, const SearchSettings& s) {
  return find_internal_motion(map, s.theta3, s.band());
}

template <int N>
void split_grid(const Box<N>& b, const std::array<int, N>& parts, std::vector<FlatBox>& out) {
  std::array<int, N> idx{};
  while (true) {
    Box<N> piece;
    for (int i = 0; i < N; ++i) {
      const double l = lo(b(i)), h = hi(b(i));
      const double step = (h - l) / parts[i];
      const double a = idx[i] == 0 ? l : l + step * idx[i];
      const double z = idx[i] == parts[i] - 1 ? h : l + step * (idx[i] + 1);
      piece(i) = Interval(a, z, true);
    }
    out.push_back(flatten<N>(piece));
    int i = 0;
    while (i < N && ++idx[i] == parts[i]) idx[i++] = 0;
    if (i == N) break;
  }
}
}  // namespace

CaseAnalysis::CaseAnalysis(const Parameters& params, const SearchSettings& settings)
    : map_(params),
      settings_(settings),
      cusp_(map_),
      ball_(map_),
      readings_(map_),
      pair_(readings_),
      cover_(readings_, settings.search_nodes ? settings.cover_depth : 0),  // used by the node search only
      im_(internal_motion_of(map_, settings)),
      domain_(settings.theta2, settings.theta3, im_.set_aside ? im_.bands : std::vector<Interval>{}) {
  if (settings.collision)
    collision_ = std::make_unique<CollisionAnalysis>(map_, settings.collision, settings.theta2, settings.theta3);
  if (!settings.search_cusps || settings.search_nodes || im_.set_aside || !covers_circle(settings.theta2) ||
      !covers_circle(settings.theta3))
    return;
  swept_ = interval_parameters(params);
  if (!swept_) return;
  Parameters centre = params;
  for (const int q : *swept_)
    if (q >= 0) centre[q] = Interval(mid(params[q]));
  centre_map_ = std::make_unique<KinematicMap>(centre);
  centre_cusp_ = std::make_unique<CuspSystem>(*centre_map_);
  centre_settings_ = settings;
  centre_settings_.cusp_precision = std::min(settings.cusp_precision, kCentrePrecision);
}

std::vector<WorkItem> CaseAnalysis::initial_items(std::int32_t cell, std::uint64_t& next_id) const {
  std::vector<WorkItem> items;
  auto add = [&](SearchKind kind, const FlatBox& b) {
    WorkItem w;
    w.id = next_id++;
    w.cell = cell;
    w.kind = kind;
    w.boxes = {b};
    items.push_back(std::move(w));
  };
  if (settings_.search_cusps) {
    std::vector<FlatBox> boxes;
    for (const Box<2>& piece : domain_.outside_bands())
      split_grid<2>(piece, {settings_.cusp_split, settings_.cusp_split}, boxes);
    for (const FlatBox& b : boxes) add(SearchKind::Cusp, b);
    if (by_continuation()) {
      const int n = settings_.cusp_split;
      std::vector<FlatBox> pieces;
      split_grid<4>(RegularityProblem::whole(domain_.box(), parameters(), *swept_), {n, n, 1, 1}, pieces);
      for (const FlatBox& b : pieces) add(SearchKind::Regular, b);
    }
  }
  if (settings_.search_nodes) {
    std::vector<FlatBox> boxes;
    split_grid<4>(BallDomain::box(), {settings_.node_split_m, settings_.node_split_m,
                                      settings_.node_split_r, settings_.node_split_phi},
                  boxes);
    for (const FlatBox& b : boxes) add(SearchKind::Node, b);
    boxes.clear();
    const Box<2> j = domain_.box();
    const int n = settings_.pair_split;
    split_grid<4>(Box<4>(j(0), j(1), j(0), j(1)), {n, n, n, n}, boxes);
    // Unordered pairs: items entirely with θ2(a) > θ2(b) hold nothing to search.
    for (const FlatBox& b : boxes)
      if (!(b[0] > b[5])) add(SearchKind::Pair, b);
  }
  if (collision_)
    for (const FlatBox& b : collision_->item_boxes()) add(SearchKind::Collision, b);
  return items;
}

ItemResult CaseAnalysis::run(const WorkItem& item) const {
  ItemRunner runner(*this, item);
  while (!runner.step(std::numeric_limits<std::size_t>::max())) {
  }
  return runner.result();
}

struct ItemRunner::Cusp {
  CuspProblem problem;
  BranchAndBound<CuspProblem> bb;
  explicit Cusp(const CaseAnalysis& a)
      : problem(a.cusp_search_system(), a.domain(), a.cusp_search_settings()), bb(problem) {}
};

struct ItemRunner::Regular {
  RegularityProblem problem;
  BranchAndBound<RegularityProblem> bb;
  explicit Regular(const CaseAnalysis& a)
      : problem(a.cusp_system(), a.parameters(), a.swept(), a.settings().cusp_precision), bb(problem) {}
};

struct ItemRunner::Pair {
  PairProblem problem;
  BranchAndBound<PairProblem> bb;
  explicit Pair(const CaseAnalysis& a)
      : problem(a.pair_system(), a.readings(), a.singular_cover(), a.domain(), a.settings()), bb(problem) {}
};

struct ItemRunner::Collision {
  PavingProblem problem;
  BranchAndBound<PavingProblem> bb;
  explicit Collision(const CollisionAnalysis& c)
      : problem(c.tester(), c.det_sign(), c.spec().precision, c.spec().det_precision(), c.uses_theta1()),
        bb(problem) {}
};

struct ItemRunner::Node {
  NodeProblem problem;
  BranchAndBound<NodeProblem> bb;
  explicit Node(const CaseAnalysis& a)
      : problem(a.ball_system(), a.readings(), a.singular_cover(), a.domain(), a.settings()), bb(problem) {}
};

ItemRunner::ItemRunner(const CaseAnalysis& analysis, const WorkItem& item) : item_(item) {
  switch (item.kind) {
    case SearchKind::Cusp:
      cusp_ = std::make_unique<Cusp>(analysis);
      for (const FlatBox& b : item.boxes) cusp_->bb.push(unflatten<2>(b));
      break;
    case SearchKind::Node:
      node_ = std::make_unique<Node>(analysis);
      for (const FlatBox& b : item.boxes) node_->bb.push(unflatten<4>(b));
      break;
    case SearchKind::Pair:
      pair_ = std::make_unique<Pair>(analysis);
      for (const FlatBox& b : item.boxes) pair_->bb.push(unflatten<4>(b));
      break;
    case SearchKind::Regular:
      if (!analysis.by_continuation()) throw std::invalid_argument("a Regular item for a case not by continuation");
      regular_ = std::make_unique<Regular>(analysis);
      for (const FlatBox& b : item.boxes) regular_->bb.push(unflatten<4>(b));
      break;
    case SearchKind::Collision:
      if (!analysis.collision()) throw std::invalid_argument("a Collision item for a case without collision analysis");
      collision_ = std::make_unique<Collision>(*analysis.collision());
      for (const FlatBox& b : item.boxes) collision_->bb.push(unflatten_paving(b));
      break;
  }
}

ItemRunner::~ItemRunner() = default;

namespace {
// The conclusions of each kind of search, in the fields of an ItemResult.
void collect(const CuspProblem& p, ItemResult& r) {
  r.cusps = p.cusps;
  r.cusp_undecided = p.undecided;
}
void collect(const RegularityProblem& p, ItemResult& r) { r.cusp_undecided = p.undecided; }
void collect(const NodeProblem& p, ItemResult& r) {
  r.ball_roots = p.roots;
  r.node_undecided = p.undecided;
}
void collect(const PairProblem& p, ItemResult& r) {
  r.pair_roots = p.roots;
  r.pair_undecided = p.undecided;
}
void collect(const PavingProblem& p, ItemResult& r) { r.paving = p.boxes; }
void forget(PavingProblem& p) { p.boxes.clear(); }
void forget(CuspProblem& p) { p.cusps.clear(), p.undecided.clear(); }
void forget(RegularityProblem& p) { p.undecided.clear(); }
void forget(NodeProblem& p) { p.roots.clear(), p.undecided.clear(); }
void forget(PairProblem& p) { p.roots.clear(), p.undecided.clear(); }
}  // namespace

// Calls f(problem, branch_and_bound) of the item's kind.
template <class F>
decltype(auto) ItemRunner::visit(F&& f) const {
  if (cusp_) return f(cusp_->problem, cusp_->bb);
  if (node_) return f(node_->problem, node_->bb);
  if (pair_) return f(pair_->problem, pair_->bb);
  if (collision_) return f(collision_->problem, collision_->bb);
  return f(regular_->problem, regular_->bb);
}

bool ItemRunner::step(std::size_t budget) {
  const auto t0 = std::chrono::steady_clock::now();
  {
    UpwardRounding up;
    visit([&](auto&, auto& bb) { bb.run(budget); });
  }
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return pending() == 0;
}

SearchStats ItemRunner::stats() const {
  return visit([](auto&, auto& bb) { return bb.stats(); });
}

std::size_t ItemRunner::pending() const {
  return visit([](auto&, auto& bb) { return bb.pending(); });
}

std::vector<FlatBox> ItemRunner::donate(std::size_t count) {
  return visit([&](auto&, auto& bb) {
    std::vector<FlatBox> out;
    for (const auto& b : bb.take_bottom(count)) out.push_back(flatten(b));
    return out;
  });
}

std::vector<FlatBox> ItemRunner::pending_boxes() const {
  return visit([](auto&, auto& bb) {
    std::vector<FlatBox> out;
    for (const auto& b : bb.pending_boxes()) out.push_back(flatten(b));
    return out;
  });
}

ItemResult ItemRunner::result() const {
  ItemResult r;
  r.id = item_.id;
  r.cell = item_.cell;
  r.kind = item_.kind;
  r.seconds = seconds_;
  visit([&](auto& problem, auto& bb) {
    collect(problem, r);
    r.stats = bb.stats();
  });
  return r;
}

ItemResult ItemRunner::take_result() {
  ItemResult r = result();
  seconds_ = 0.0;
  visit([](auto& problem, auto& bb) {
    forget(problem);
    bb.take_stats();
  });
  return r;
}

}  // namespace thom
