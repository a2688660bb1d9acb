#include "search/case_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

#include "model/mirror.hpp"
#include "search/ball_domain.hpp"
#include "search/branch_and_bound.hpp"
#include "search/cusp_continuation.hpp"
#include "search/cusp_search.hpp"
#include "search/node_continuation.hpp"
#include "search/node_search.hpp"
#include "search/pair_search.hpp"

namespace thom {

namespace {
// A point manipulator's line that p_x does not cross is a double line: set aside. A box
// with wide parameters may straddle the onset; the continuation runs through its lines
// and reports what it cannot prove.
InternalMotion internal_motion_of(const KinematicMap& map, const Parameters& params, const SearchSettings& s) {
  return find_internal_motion(map, s.theta3, s.band(), !interval_parameters(params).has_value());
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
    : settings_(settings),
      box_(std::make_unique<CaseSystems>(params, settings.search_nodes ? settings.cover_depth : 0)),
      im_(internal_motion_of(box_->map, params, settings)),
      domain_(settings.theta2, settings.theta3, im_.set_aside ? im_.bands : std::vector<Interval>{}) {
  // Over a parameter box the roots of each system fill regions, not points: below the
  // precision deeper boxes decide nothing more, so there is no attack (deep_attack.hpp).
  const std::optional<Swept> wide = interval_parameters(params);
  if (wide) {
    settings_.floor = std::numeric_limits<double>::infinity();
    settings_.over_parameter_box = true;
  }
  if (settings.collision)
    collision_ = std::make_unique<CollisionAnalysis>(box_->map, settings.collision, settings.theta2, settings.theta3);
  if (!settings.search_cusps || im_.set_aside) return;
  swept_ = wide;
  if (!swept_) return;
  mirrored_ = settings.mirror && has_theta2_mirror(params) && lo(settings.theta2) == -hi(settings.theta2);
  Parameters centre = params;  // every wide parameter at its midpoint, swept or not
  for (int q = 0; q < static_cast<int>(Parameters::kNames.size()); ++q)
    if (wide_parameter(params[q])) centre[q] = Interval(mid(params[q]));
  centre_ = std::make_unique<CaseSystems>(centre, settings.search_nodes ? settings.cover_depth : 0);
  centre_settings_ = settings;  // the centre is a point: the attack is on
  centre_settings_.cusp_precision = std::min(settings.cusp_precision, kCentrePrecision);
  sub_cells_ = std::make_unique<SubCellSystems>(*box_, domain_, *swept_);
}

std::vector<WorkItem> CaseAnalysis::initial_items(std::int32_t cell, std::uint64_t& next_id) const {
  std::vector<WorkItem> items;
  auto add_all = [&](SearchKind kind, const std::vector<FlatBox>& boxes) {
    for (const FlatBox& b : boxes) {
      WorkItem w;
      w.id = next_id++;
      w.cell = cell;
      w.kind = kind;
      w.boxes = {b};
      items.push_back(std::move(w));
    }
  };
  const Box<2> j = domain_.box();
  const Box<4> ball = BallDomain::box();
  const std::array<int, 4> ball_parts = {settings_.node_split_m, settings_.node_split_m, settings_.node_split_r,
                                         settings_.node_split_phi};
  const int n = settings_.pair_split;
  // Unordered pairs: items entirely with θ2(a) > θ2(b) hold nothing to search; with the
  // mirror (continuation only) neither do those wholly in θ2(a) + θ2(b) < 0
  // (mirror_half_excluded).
  auto pair_items = [](std::vector<FlatBox> boxes, bool mirror) {
    std::vector<FlatBox> out;
    for (const FlatBox& b : boxes)
      if (!(b[0] > b[5]) && !(mirror && mirror_half_excluded(Interval(b[0], b[1]), Interval(b[4], b[5]))))
        out.push_back(b);
    return out;
  };
  // With the mirror the cusp and ball continuations take the halves θ2 ≥ 0 of J and
  // m2 ≥ 0 of the ball domain.
  Box<2> j_half = j;
  Box<4> ball_half = BallDomain::box_covering(kBallCoverage);
  if (mirrored_) {
    j_half(0) = Interval(0.0, hi(j(0)));
    ball_half(kM2) = Interval(0.0, hi(ball_half(kM2)));
  }
  if (settings_.search_cusps && !skipped()) {
    std::vector<FlatBox> boxes;
    for (const Box<2>& piece : domain_.outside_bands())
      split_grid<2>(piece, {settings_.cusp_split, settings_.cusp_split}, boxes);
    add_all(SearchKind::Cusp, boxes);
    if (by_continuation()) {
      boxes.clear();
      const int c = settings_.cusp_split;
      split_grid<2 + kSwept>(CuspContinuationProblem::whole(j_half, parameters(), *swept_), {c, c, 1, 1, 1}, boxes);
      add_all(SearchKind::CuspContinuation, boxes);
    }
  }
  if (settings_.search_nodes && !skipped()) {
    std::vector<FlatBox> boxes;
    split_grid<4>(ball, ball_parts, boxes);
    add_all(SearchKind::Node, boxes);
    boxes.clear();
    split_grid<4>(Box<4>(j(0), j(1), j(0), j(1)), {n, n, n, n}, boxes);
    add_all(SearchKind::Pair, pair_items(boxes, false));
    if (by_continuation()) {
      boxes.clear();
      split_grid<4 + kSwept>(BallContinuationProblem::whole(ball_half, parameters(), *swept_),
                             {ball_parts[0], ball_parts[1], ball_parts[2], ball_parts[3], 1, 1, 1}, boxes);
      add_all(SearchKind::BallContinuation, boxes);
      boxes.clear();
      split_grid<4 + kSwept>(with_parameters<4>(Box<4>(j(0), j(1), j(0), j(1)), parameters(), *swept_),
                             {n, n, n, n, 1, 1, 1}, boxes);
      add_all(SearchKind::PairContinuation, pair_items(boxes, mirrored_));
    }
  }
  if (collision_)
    add_all(SearchKind::Collision, collision_->item_boxes());
  return items;
}

ItemResult CaseAnalysis::run(const WorkItem& item) const {
  ItemRunner runner(*this, item);
  while (!runner.step(std::numeric_limits<std::size_t>::max())) {
  }
  return runner.result();
}

namespace {
// The conclusions of each kind of search, in the fields of an ItemResult.
void collect(const CuspProblem& p, ItemResult& r) {
  r.cusps = p.cusps;
  r.cusp_undecided = p.undecided;
}
void collect(const CuspContinuationProblem& p, ItemResult& r) { r.cusp_undecided = p.undecided; }
void collect(const NodeProblem& p, ItemResult& r) {
  r.ball_roots = p.roots;
  r.node_undecided = p.undecided;
}
void collect(const PairProblem& p, ItemResult& r) {
  r.pair_roots = p.roots;
  r.pair_undecided = p.undecided;
}
void collect(const BallContinuationProblem& p, ItemResult& r) { r.node_undecided = p.undecided; }
void collect(const PairContinuationProblem& p, ItemResult& r) { r.pair_undecided = p.undecided; }
void collect(const PavingProblem& p, ItemResult& r) { r.paving = p.boxes; }
void forget(PavingProblem& p) { p.boxes.clear(); }
void forget(CuspProblem& p) { p.cusps.clear(), p.undecided.clear(); }
void forget(CuspContinuationProblem& p) { p.undecided.clear(); }
void forget(NodeProblem& p) { p.roots.clear(), p.undecided.clear(); }
void forget(PairProblem& p) { p.roots.clear(), p.undecided.clear(); }
void forget(BallContinuationProblem& p) { p.undecided.clear(); }
void forget(PairContinuationProblem& p) { p.undecided.clear(); }
template <class Problem>
bool undecided_found(const Problem& p) { return !p.undecided.empty(); }
bool undecided_found(const PavingProblem&) { return false; }  // a paving's undecided boxes are its output
}  // namespace

struct ItemRunner::Search {
  virtual ~Search() = default;
  virtual void run(std::size_t budget) = 0;
  virtual std::size_t pending() const = 0;
  virtual SearchStats stats() const = 0;
  virtual void take_stats() = 0;
  virtual std::vector<FlatBox> donate(std::size_t count) = 0;
  virtual std::vector<FlatBox> pending_boxes() const = 0;
  virtual void collect(ItemResult& r) const = 0;
  virtual void forget() = 0;
  virtual bool undecided_found() const = 0;
};

namespace {

// A search's boxes to and from FlatBox: an N-D box, or a collision box and what it
// inherits (collision/paving.hpp).
template <class B>
struct FlatCodec {
  static constexpr int N = B::RowsAtCompileTime;
  static B from(const FlatBox& f) { return unflatten<N>(f); }
  static FlatBox to(const B& b) { return flatten<N>(b); }
};
template <>
struct FlatCodec<PavingState> {
  static PavingState from(const FlatBox& f) { return unflatten_paving(f); }
  static FlatBox to(const PavingState& b) { return flatten(b); }
};

template <class Problem>
struct Searcher final : ItemRunner::Search {
  using Codec = FlatCodec<typename Problem::BoxType>;
  Problem problem;
  BranchAndBound<Problem> bb;
  template <class... Args>
  Searcher(const std::vector<FlatBox>& boxes, Args&&... args) : problem(std::forward<Args>(args)...), bb(problem) {
    for (const FlatBox& b : boxes) bb.push(Codec::from(b));
  }
  void run(std::size_t budget) override { bb.run(budget); }
  std::size_t pending() const override { return bb.pending(); }
  SearchStats stats() const override { return bb.stats(); }
  void take_stats() override { bb.take_stats(); }
  std::vector<FlatBox> donate(std::size_t count) override { return flat(bb.take_bottom(count)); }
  std::vector<FlatBox> pending_boxes() const override { return flat(bb.pending_boxes()); }
  void collect(ItemResult& r) const override { thom::collect(problem, r); }
  void forget() override { thom::forget(problem); }
  bool undecided_found() const override { return thom::undecided_found(problem); }
  static std::vector<FlatBox> flat(const std::vector<typename Problem::BoxType>& boxes) {
    std::vector<FlatBox> out;
    for (const auto& b : boxes) out.push_back(Codec::to(b));
    return out;
  }
};

template <class Problem, class... Args>
std::unique_ptr<ItemRunner::Search> searcher(const WorkItem& item, Args&&... args) {
  return std::make_unique<Searcher<Problem>>(item.boxes, std::forward<Args>(args)...);
}

}  // namespace

ItemRunner::ItemRunner(const CaseAnalysis& a, const WorkItem& item) : item_(item) {
  const CaseSystems& point = a.search_systems();
  const SearchSettings& s = a.search_settings();
  auto continuation = [&]() -> SubCellSystems& {
    if (!a.by_continuation()) throw std::invalid_argument("a continuation item for a case not by continuation");
    return a.sub_cells();
  };
  const double precision = a.settings().cusp_precision;  // the cell's: the continuation searches'
  switch (item.kind) {
    case SearchKind::Cusp:
      search_ = searcher<CuspProblem>(item, point.cusp(), a.domain(), s);
      break;
    case SearchKind::Node:
      search_ = searcher<NodeProblem>(item, point.ball, point.readings, point.cover, a.domain(), s);
      break;
    case SearchKind::Pair:
      search_ = searcher<PairProblem>(item, point.pair, point.readings, point.cover, a.domain(), s);
      break;
    case SearchKind::CuspContinuation:
      search_ = searcher<CuspContinuationProblem>(item, continuation(), a.parameters(), a.swept(), precision,
                                            a.settings().search_nodes);
      break;
    case SearchKind::BallContinuation:
      search_ = searcher<BallContinuationProblem>(item, continuation(), a.parameters(), a.swept(), precision);
      break;
    case SearchKind::PairContinuation:
      search_ = searcher<PairContinuationProblem>(item, continuation(), a.parameters(), a.swept(), precision,
                                                  a.mirrored());
      break;
    case SearchKind::Collision: {
      const CollisionAnalysis* c = a.collision();
      if (!c) throw std::invalid_argument("a Collision item for a case without collision analysis");
      search_ = searcher<PavingProblem>(item, c->tester(), c->det_sign(), c->spec().precision,
                                        c->spec().det_precision(), c->uses_theta1());
      break;
    }
  }
  if (!search_) throw std::invalid_argument("an item of unknown kind");
}

ItemRunner::~ItemRunner() = default;

bool ItemRunner::step(std::size_t budget) {
  const auto t0 = std::chrono::steady_clock::now();
  {
    UpwardRounding up;
    search_->run(budget);
  }
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return pending() == 0;
}

SearchStats ItemRunner::stats() const { return search_->stats(); }
bool ItemRunner::undecided_found() const { return search_->undecided_found(); }
std::size_t ItemRunner::pending() const { return search_->pending(); }
std::vector<FlatBox> ItemRunner::donate(std::size_t count) { return search_->donate(count); }
std::vector<FlatBox> ItemRunner::pending_boxes() const { return search_->pending_boxes(); }

ItemResult ItemRunner::result() const {
  ItemResult r;
  r.id = item_.id;
  r.cell = item_.cell;
  r.kind = item_.kind;
  r.seconds = seconds_;
  search_->collect(r);
  r.stats = search_->stats();
  return r;
}

ItemResult ItemRunner::take_result() {
  ItemResult r = result();
  seconds_ = 0.0;
  search_->forget();
  search_->take_stats();
  return r;
}

}  // namespace thom
