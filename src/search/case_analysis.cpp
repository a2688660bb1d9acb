#include "search/case_analysis.hpp"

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
      im_(internal_motion_of(map_, settings)),
      domain_(settings.theta2, settings.theta3, im_.bands) {}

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
  }
  if (settings_.search_nodes) {
    std::vector<FlatBox> boxes;
    split_grid<4>(BallDomain::box(), {settings_.node_split_m, settings_.node_split_m,
                                      settings_.node_split_r, settings_.node_split_phi},
                  boxes);
    for (const FlatBox& b : boxes) add(SearchKind::Node, b);
  }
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
      : problem(a.cusp_system(), a.domain(), a.settings()), bb(problem) {}
};

struct ItemRunner::Node {
  NodeProblem problem;
  BranchAndBound<NodeProblem> bb;
  explicit Node(const CaseAnalysis& a)
      : problem(a.ball_system(), a.readings(), a.domain(), a.settings()), bb(problem) {}
};

ItemRunner::ItemRunner(const CaseAnalysis& analysis, const WorkItem& item) : item_(item) {
  if (item.kind == SearchKind::Cusp) {
    cusp_ = std::make_unique<Cusp>(analysis);
    for (const FlatBox& b : item.boxes) cusp_->bb.push(unflatten<2>(b));
  } else {
    node_ = std::make_unique<Node>(analysis);
    for (const FlatBox& b : item.boxes) node_->bb.push(unflatten<4>(b));
  }
}

ItemRunner::~ItemRunner() = default;

bool ItemRunner::step(std::size_t budget) {
  const auto t0 = std::chrono::steady_clock::now();
  {
    UpwardRounding up;
    if (cusp_) cusp_->bb.run(budget);
    else node_->bb.run(budget);
  }
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return pending() == 0;
}

std::size_t ItemRunner::pending() const { return cusp_ ? cusp_->bb.pending() : node_->bb.pending(); }

std::vector<FlatBox> ItemRunner::donate(std::size_t count) {
  std::vector<FlatBox> out;
  if (cusp_)
    for (const Box<2>& b : cusp_->bb.take_bottom(count)) out.push_back(flatten<2>(b));
  else
    for (const Box<4>& b : node_->bb.take_bottom(count)) out.push_back(flatten<4>(b));
  return out;
}

ItemResult ItemRunner::result() const {
  ItemResult r;
  r.id = item_.id;
  r.cell = item_.cell;
  r.kind = item_.kind;
  r.seconds = seconds_;
  if (cusp_) {
    r.cusps = cusp_->problem.cusps;
    r.cusp_undecided = cusp_->problem.undecided;
    r.stats = cusp_->bb.stats();
  } else {
    r.ball_roots = node_->problem.roots;
    r.node_undecided = node_->problem.undecided;
    r.stats = node_->bb.stats();
  }
  return r;
}

}  // namespace thom
