#include "mpi/driver/work_units.hpp"

#include <algorithm>
#include <tuple>

#include "search/singular_cover.hpp"

namespace thom {
namespace {

// A total order on boxes: bounds compared lexicographically, (lo, hi) per coordinate.
template <int N>
int compare(const Box<N>& a, const Box<N>& b) {
  for (int i = 0; i < N; ++i) {
    if (lo(a(i)) != lo(b(i))) return lo(a(i)) < lo(b(i)) ? -1 : 1;
    if (hi(a(i)) != hi(b(i))) return hi(a(i)) < hi(b(i)) ? -1 : 1;
  }
  return 0;
}

template <int N>
void sort_undecided(std::vector<UndecidedBox<N>>& v) {
  std::sort(v.begin(), v.end(), [](const UndecidedBox<N>& a, const UndecidedBox<N>& b) {
    const int c = compare<N>(a.box, b.box);
    return c != 0 ? c < 0 : static_cast<int>(a.why) < static_cast<int>(b.why);
  });
}

void sort_cusps(std::vector<CuspRecord>& v) {
  std::sort(v.begin(), v.end(), [](const CuspRecord& a, const CuspRecord& b) {
    int c = compare<2>(a.tight, b.tight);
    if (c == 0) c = compare<2>(a.unique, b.unique);
    if (c == 0) c = compare<2>(a.workspace, b.workspace);
    return c < 0;
  });
}

void sort_roots(std::vector<BallRoot>& v) {
  std::sort(v.begin(), v.end(), [](const BallRoot& a, const BallRoot& b) {
    const int c = compare<4>(a.tight, b.tight);
    return c != 0 ? c < 0 : compare<4>(a.unique, b.unique) < 0;
  });
}

}  // namespace

CellResolution resolve_cell(CaseCollector c, const CaseAnalysis& analysis, double singular_set_precision) {
  sort_cusps(c.cusps);
  sort_roots(c.ball_roots);
  sort_roots(c.pair_roots);
  sort_undecided(c.cusp_undecided);
  sort_undecided(c.node_undecided);
  sort_undecided(c.pair_undecided);
  CellResolution r;
  r.report = c.resolve(analysis);
  sort_undecided(r.report.cusp_undecided);
  sort_undecided(r.report.node_undecided);
  sort_undecided(r.report.pair_undecided);
  r.internal_motion = analysis.internal_motion();
  if (singular_set_precision > 0.0) r.singular_set = singular_set_boxes(analysis.readings(), singular_set_precision);
  return r;
}

std::vector<std::vector<FlatBox>> cut_into_pieces(std::vector<FlatBox> rest) {
  const std::size_t k = std::min(rest.size(), kPieces);
  std::vector<std::vector<FlatBox>> pieces(k);
  for (std::size_t i = 0; i < rest.size(); ++i) pieces[i % k].push_back(rest[i]);
  return pieces;
}

// ---- one item

ItemRun::ItemRun(const CaseAnalysis& analysis, const WorkItem& item, std::uint64_t budget)
    : runner_(analysis, item),
      budget_(budget),
      give_up_(analysis.settings().give_up_unproved),
      cut_at_undecided_(analysis.settings().give_up_continuation && is_continuation(item.kind)) {}

bool ItemRun::step(std::size_t slice) {
  if (stop_ || gave_up_ || cut_) return true;
  if (budget_ > 0) slice = static_cast<std::size_t>(std::min<std::uint64_t>(slice, budget_ - std::min(budget_, boxes_)));
  if (slice == 0) return true;  // over budget
  const std::uint64_t before = runner_.stats().boxes;
  const bool done = runner_.step(slice);
  boxes_ += runner_.stats().boxes - before;
  const bool undecided = runner_.undecided_found();
  gave_up_ = give_up_ && undecided;
  cut_ = cut_at_undecided_ && undecided;
  return done || gave_up_ || cut_ || over_budget();
}

ItemOutcome ItemRun::outcome() {
  ItemOutcome o;
  if (!gave_up_ && !cut_) o.rest = runner_.pending_boxes();
  o.result = runner_.take_result();
  return o;
}

// ---- a whole cell

CellRun::CellRun(const CaseAnalysis& analysis, std::int32_t cell, std::uint64_t budget)
    : analysis_(analysis), cell_(cell), budget_(budget) {
  std::uint64_t id = 0;  // local numbers; the driver numbers whatever comes back
  items_ = analysis.initial_items(cell, id);
  for (WorkItem& w : items_) w.id = 0;
}

void CellRun::begin_next() {
  const std::uint64_t left = budget_ == 0 ? 0 : budget_ - std::min(budget_, boxes_);
  current_.emplace(analysis_, items_[next_++], budget_ == 0 ? 0 : std::max<std::uint64_t>(left, 1));
}

void CellRun::stop_early() {
  stop_ = true;
  if (current_) current_->stop_early();
}

bool CellRun::step(std::size_t slice) {
  if (!current_) {
    if (next_ == items_.size()) return true;
    if (stop_ || (budget_ > 0 && boxes_ >= budget_)) return true;
    begin_next();
  }
  const std::uint64_t before = current_->boxes();
  const bool stop = current_->step(slice);
  boxes_ += current_->boxes() - before;
  if (stop && !current_->over_budget()) {  // the item is done
    ItemOutcome o = current_->outcome();
    seconds_ += o.result.seconds;
    finished_.push_back(std::move(o.result));
    if (current_->gave_up()) next_ = items_.size();  // the cell gives up: nothing more to run
    current_.reset();
    return next_ == items_.size() || stop_ || (budget_ > 0 && boxes_ >= budget_);
  }
  return stop;
}

CellOutcome CellRun::outcome(double singular_set_precision) {
  CellOutcome o;
  o.cell = cell_;
  o.boxes = boxes_;
  o.items = finished_.size() + (current_ ? 1 : 0);
  if (!current_ && next_ == items_.size()) {
    CaseCollector c;
    for (const ItemResult& r : finished_) c.add(r);
    o.done = true;
    o.resolution = resolve_cell(std::move(c), analysis_, singular_set_precision);
    o.seconds = seconds_;
    return o;
  }
  o.finished = std::move(finished_);
  if (current_) {
    o.cut = current_->outcome();
    seconds_ += o.cut->result.seconds;
    current_.reset();
  }
  o.unstarted.assign(items_.begin() + static_cast<std::ptrdiff_t>(next_), items_.end());
  o.seconds = seconds_;
  return o;
}

}  // namespace thom
