#include "mpi/driver/job_state.hpp"

#include <algorithm>
#include <stdexcept>

#include "io/boundary_witness.hpp"
#include "mpi/driver/cell_order.hpp"
#include "mpi/driver/verification.hpp"
#include "search/cancel.hpp"
#include "search/sweep.hpp"

#ifndef THOM_VERSION
#define THOM_VERSION "unknown"
#endif

namespace thom {
namespace {
// The collision paving's results go to their own collector.
void collect_result(CellState& s, const ItemResult& r) {
  if (r.kind == SearchKind::Collision) s.collision_collected.add(r);
  else s.collected.add(r);
}
}  // namespace

// Nothing is computed here (no analysis, no grid): a signal during set-up finds the
// master in its loop, which fills the queue as it runs.
JobState::JobState(const JobConfig& config, std::pair<int, int> slice)
    : config_(config), whole_cells_(config.sweep.active()) {
  if (config_.sweep.active()) {
    // The k-th of `parts` contiguous slices; the grid's cell count fits 31 bits (config).
    const std::uint64_t n = sweep_cell_count(config_.sweep), k = slice.first, parts = slice.second;
    grid_next_ = n * k / parts;
    grid_end_ = n * (k + 1) / parts;
  } else {
    add_cell(config_.manipulator, -1, 0);
  }
}

JobState::JobState(const JobConfig& config, RunRecord resumed)
    : config_(config), whole_cells_(config.sweep.active()) {
  previous_wall_ = resumed.wall_seconds;
  next_id_ = resumed.next_item_id;
  grid_next_ = resumed.grid_next;
  grid_end_ = resumed.grid_end;
  verified_ = std::move(resumed.verified);
  for (CellState& s : resumed.cells) {
    Cell c;
    c.state = std::move(s);
    cells_.push_back(std::move(c));
  }
  for (WorkItem& w : resumed.outstanding) {
    if (w.cell < 0 || w.cell >= static_cast<std::int32_t>(cells_.size()) || cells_[w.cell].state.complete)
      throw std::runtime_error("checkpoint: an outstanding item refers to no open cell");
    ++cells_[w.cell].open_items;
    cells_[w.cell].queued = true;
    queue_.push_back(std::move(w));
  }
  // An open cell without outstanding items was not begun, was out whole (its work is
  // lost with the run that held it), or had all its items in but its finishing cut
  // short: in a sweep it goes out whole again, in a single case fill_queue makes its
  // items or finishes it.
  if (whole_cells_)
    for (const Cell& c : cells_) cells_waiting_ += !c.queued && !c.state.complete ? 1 : 0;
}

// A sweep hands its cells out whole (take); grid cells are made there as they are needed.
void JobState::fill_queue() {
  if (whole_cells_) return;
  while (queue_.size() < kLowWater && next_unqueued_ < cells_.size()) {
    throw_if_cancelled();
    const int c = static_cast<int>(next_unqueued_++);
    Cell& cc = cells_[c];
    if (cc.queued || cc.state.complete) continue;
    if (cc.state.collected.cusp_items + cc.state.collected.node_items > 0) {
      cc.queued = true;  // its items are all done: only its finishing was cut short
      finish_cell(c);
    } else {
      queue_items(c);
    }
  }
}

void JobState::add_cell(const Parameters& p, std::int32_t parent, std::int32_t depth) {
  Cell c;
  c.state.params = p;
  c.state.parent = parent;
  c.state.depth = depth;
  cells_.push_back(std::move(c));
  if (whole_cells_) ++cells_waiting_;
}

CaseAnalysis& JobState::analysis(int cell) {
  Cell& c = cells_.at(cell);
  if (!c.analysis) c.analysis = std::make_unique<CaseAnalysis>(c.state.params, cell_settings(config_, c.state.role, c.state.depth, c.state.retried));
  return *c.analysis;
}

void JobState::queue_items(int cell) {
  CaseAnalysis& a = analysis(cell);  // may throw Cancelled: the cell stays unqueued
  cells_[cell].queued = true;
  if (cells_[cell].state.role == CellRole::Sweep) cells_[cell].state.internal_motion = a.internal_motion();
  for (WorkItem& w : a.initial_items(cell, next_id_)) {
    ++cells_[cell].open_items;
    queue_.push_back(std::move(w));
  }
  if (cells_[cell].open_items == 0) finish_cell(cell);
}

void JobState::queue_first(std::vector<WorkItem> items) {
  for (auto it = items.rbegin(); it != items.rend(); ++it) {
    ++cells_[it->cell].open_items;
    queue_.push_front(std::move(*it));
  }
}

Unit JobState::take(std::size_t max_items) {
  fill_queue();
  Unit u;
  if (!queue_.empty()) {
    u.kind = Unit::Kind::Item;
    u.item = std::move(queue_.front());
    queue_.pop_front();
    u.cell = u.item.cell;
    while (u.items < max_items && !queue_.empty() && queue_.front().cell == u.cell &&
           queue_.front().kind == u.item.kind) {
      const WorkItem& next = queue_.front();
      u.item.boxes.insert(u.item.boxes.end(), next.boxes.begin(), next.boxes.end());
      queue_.pop_front();
      --cells_[u.cell].open_items;  // two open items are one now (the cell has more: this one)
      ++u.items;
    }
    running_.emplace(u.item.id, u.item);
    return u;
  }
  if (cells_waiting_ == 0 && grid_next_ == grid_end_) throw std::logic_error("JobState::take: no work");
  // The grid's cells first, each made as it is taken (cells_ grows with the cells taken,
  // not with the grid); then the cells added since (children, verification designs).
  if (grid_next_ < grid_end_) {
    throw_if_cancelled();
    add_cell(sweep_cell(config_.manipulator, config_.sweep, grid_next_++), -1, 0);
    u.kind = Unit::Kind::Cell;
    u.cell = static_cast<std::int32_t>(cells_.size() - 1);
    cells_.back().out = true;
    --cells_waiting_;
    ++cells_out_;
    return u;
  }
  while (cells_[next_whole_].queued || cells_[next_whole_].state.complete || cells_[next_whole_].out) ++next_whole_;
  u.kind = Unit::Kind::Cell;
  u.cell = static_cast<std::int32_t>(next_whole_);
  cells_[next_whole_].out = true;
  --cells_waiting_;
  ++cells_out_;
  return u;
}

void JobState::complete(std::uint64_t id, const ItemResult& r) {
  auto it = running_.find(id);
  if (it == running_.end()) throw std::logic_error("result for an item that is not running");
  const int cell = it->second.cell;
  running_.erase(it);
  collect_result(cells_[cell].state, r);
  ++items_done_;
  if (gives_up(cell)) drop_queued(cell);
  close_item(cell);
}

void JobState::give_back(std::uint64_t id, const ItemResult& partial, std::vector<FlatBox> rest) {
  auto it = running_.find(id);
  if (it == running_.end()) throw std::logic_error("budget cut of an item that is not running");
  const WorkItem original = std::move(it->second);
  running_.erase(it);
  collect_result(cells_[original.cell].state, partial);
  ++items_done_;
  ++cuts_;
  std::vector<WorkItem> pieces;
  if (!gives_up(original.cell))
    for (std::vector<FlatBox>& p : cut_into_pieces(std::move(rest)))
      pieces.push_back(WorkItem{next_id_++, original.cell, original.kind, std::move(p)});
  queue_first(std::move(pieces));
  close_item(original.cell);
}

std::uint64_t JobState::split(std::uint64_t id, const ItemResult& partial, std::vector<FlatBox> given,
                              std::vector<FlatBox> kept) {
  auto it = running_.find(id);
  if (it == running_.end()) throw std::logic_error("donation from an item that is not running");
  const WorkItem original = it->second;
  running_.erase(it);
  Cell& c = cells_[original.cell];
  collect_result(c.state, partial);
  ++items_done_;
  std::uint64_t kept_id = 0;
  if (gives_up(original.cell)) {
    drop_queued(original.cell);
    given.clear();
  }
  if (!given.empty()) {
    WorkItem g{next_id_++, original.cell, original.kind, std::move(given)};
    ++c.open_items;
    queue_.push_front(std::move(g));
  }
  if (!kept.empty()) {
    WorkItem k{next_id_++, original.cell, original.kind, std::move(kept)};
    kept_id = k.id;
    ++c.open_items;
    running_[k.id] = std::move(k);
  }
  close_item(original.cell);
  return kept_id;
}

void JobState::complete_cell(CellOutcome o) {
  if (o.cell < 0 || static_cast<std::size_t>(o.cell) >= cells_.size() || !cells_[o.cell].out)
    throw std::logic_error("outcome for a cell that is not out");
  Cell& c = cells_[o.cell];
  c.out = false;
  --cells_out_;
  items_done_ += o.items;  // items begun: finished, or cut with their rest queued
  if (o.done) {
    conclude_cell(o.cell, std::move(o.resolution));
    return;
  }
  // Cut at its budget: split here from now on, with what it found so far.
  ++cuts_;
  c.queued = true;
  for (const ItemResult& r : o.finished) collect_result(c.state, r);
  std::vector<WorkItem> items;
  if (o.cut) {
    collect_result(c.state, o.cut->result);
    for (std::vector<FlatBox>& p : cut_into_pieces(std::move(o.cut->rest)))
      items.push_back(WorkItem{0, o.cell, o.cut->result.kind, std::move(p)});
  }
  for (WorkItem& w : o.unstarted) items.push_back(std::move(w));
  if (gives_up(o.cell)) items.clear();
  for (WorkItem& w : items) {
    w.id = next_id_++;
    w.cell = o.cell;
  }
  queue_first(std::move(items));
  if (c.open_items == 0) finish_cell(o.cell);
}

bool JobState::gives_up(int cell) const {
  const CellState& s = cells_[cell].state;
  return s.collected.given_up(cell_settings(config_, s.role, s.depth, s.retried));
}

void JobState::drop_queued(int cell) {
  const auto end = std::remove_if(queue_.begin(), queue_.end(), [&](const WorkItem& w) { return w.cell == cell; });
  cells_[cell].open_items -= static_cast<std::uint64_t>(queue_.end() - end);
  queue_.erase(end, queue_.end());
}

void JobState::close_item(int cell) {
  if (--cells_[cell].open_items == 0) finish_cell(cell);
}

void JobState::finish_cell(int cell) {
  // What may be cancelled (the analysis, the singular-set cover) comes before the cell
  // changes: cancelled, it is an open cell without items whose results are all in, which
  // is finished (or goes out whole again) after a resume. Hence a copy of the results.
  CaseAnalysis& a = analysis(cell);
  const CellState& s = cells_[cell].state;
  CellResolution r = resolve_cell(s.collected, a, singular_set_precision(config_, s.role));
  std::optional<CollisionReport> collision;
  if (a.collision()) collision = resolve_collision(*a.collision(), s.collision_collected, r.report);
  conclude_cell(cell, std::move(r), std::move(collision));
}

void JobState::conclude_cell(int cell, CellResolution resolution, std::optional<CollisionReport> collision) {
  CellState& s = cells_[cell].state;
  s.report = std::move(resolution.report);
  s.complete = true;
  s.seconds = (s.retried ? s.seconds : 0.0) + s.report.cusp_seconds + s.report.node_seconds;  // both searches
  if (collision) {
    s.collision = std::move(*collision);
    s.seconds += s.collision.seconds;
  }
  s.collected = CaseCollector();  // the report holds what is kept
  s.collision_collected = CollisionCollector();
  cells_[cell].analysis.reset();
  s.internal_motion = std::move(resolution.internal_motion);
  if (s.role != CellRole::Sweep) return conclude_verification(cell);
  s.singular_set = std::move(resolution.singular_set);
  // A sweep cell whose robots may have internal motion, but not all of them provably,
  // may straddle its onset: its class is not one, whatever its counts (a boundary).
  const bool straddles = config_.sweep.active() && s.internal_motion.may_straddle();
  if (fully_proved(s.report) && !straddles) {
    s.status = CellStatus::Proved;
    if (s.retried) witnesses_verify(cell);
    else if (config_.sweep.active()) add_verification_cells(cell);
  } else if (config_.sweep.active() && s.depth < config_.sweep.refine_depth) {
    s.status = CellStatus::Refined;
    const Parameters parent = s.params;
    const std::int32_t depth = s.depth + 1;
    // Every child exists before any is queued: queuing may be cancelled, and a
    // checkpoint must then hold all of them (open, without items).
    const std::size_t first = cells_.size();
    for (const Parameters& child : refine_cell(parent, config_.sweep)) add_cell(child, cell, depth);
    if (!whole_cells_)
      for (std::size_t c = first; c < cells_.size(); ++c) queue_items(static_cast<int>(c));
  } else {
    s.status = CellStatus::Boundary;
    if (config_.sweep.active() && s.role == CellRole::Sweep && !s.retried) add_witness_cells(cell);
  }
}

void JobState::search_again_if_unexplained(int leaf) {
  Cell& c = cells_[leaf];
  CellState& s = c.state;
  if (config_.sweep.retry_precision <= 0.0 || s.retried || s.status != CellStatus::Boundary) return;
  std::vector<const VerifyRecord*> witnesses;
  for (const VerifyRecord& v : verified_)
    if (v.role == CellRole::Witness && v.cell == leaf) witnesses.push_back(&v);
  if (static_cast<int>(witnesses.size()) < config_.witnesses) return;  // some still run
  if (!unexplained(judge_boundary(s, leaf, witnesses, false))) return;
  // Open again, as a cell not begun: it goes out whole (take() looks from next_whole_),
  // and a checkpoint holds it open with its witnesses, to go out again after a resume.
  s.retried = true;
  s.complete = false;
  s.status = CellStatus::Undecided;
  s.report = CaseReport();
  s.internal_motion = InternalMotion();
  s.singular_set.clear();
  c.queued = false;
  ++cells_waiting_;
  next_whole_ = std::min(next_whole_, static_cast<std::size_t>(leaf));
}

void JobState::witnesses_verify(int leaf) {
  const SearchCounts counts = counts_of(cells_[leaf].state.report);
  for (VerifyRecord& v : verified_) {
    if (v.role != CellRole::Witness || v.cell != leaf) continue;
    v.role = CellRole::Verification;
    v.verdict = v.verdict == Verdict::Agrees ? verification_verdict(counts, {v.cusps, v.nodes}, true)
                                             : Verdict::Inconclusive;
  }
}

void JobState::add_witness_cells(int cell) {
  const Parameters params = cells_[cell].state.params;  // add_cell moves cells_
  std::int32_t k = 0;
  for (const Parameters& d : witness_designs(params, config_.sweep, config_.witnesses)) {
    add_cell(d, -1, 0);
    CellState& w = cells_.back().state;
    w.role = CellRole::Witness;
    w.verifies = cell;
    w.sample = k++;
  }
}

void JobState::add_verification_cells(int cell) {
  const Parameters params = cells_[cell].state.params;  // add_cell moves cells_
  const std::vector<Parameters> designs = verification_designs(params, config_.sweep, config_.verify);
  for (std::size_t k = 0; k < designs.size(); ++k) {
    add_cell(designs[k], -1, 0);
    CellState& v = cells_.back().state;
    v.role = CellRole::Verification;
    v.verifies = cell;
    v.sample = static_cast<std::int32_t>(k);
  }
}

void JobState::conclude_verification(int cell) {
  CellState& s = cells_[cell].state;
  const bool proved = fully_proved(s.report);
  s.status = proved ? CellStatus::Proved : CellStatus::Boundary;
  VerifyRecord v;
  v.role = s.role;
  v.internal_motion = s.internal_motion.lines.empty() ? 0 : 1;
  v.design = s.params;
  v.cell = s.verifies;
  v.sample = s.sample;
  const SearchCounts counts = counts_of(s.report);
  v.cusps = counts.cusps;
  v.nodes = counts.nodes;
  // A witness's class counts only when it is proved, internal motion included: lines
  // found but not proved to exist leave it inconclusive.
  const bool class_proved = proved && (s.internal_motion.lines.empty() || s.internal_motion.everywhere());
  v.verdict = s.role == CellRole::Witness ? (class_proved ? Verdict::Agrees : Verdict::Inconclusive)
                                          : verification_verdict(counts_of(cells_.at(s.verifies).state.report), counts, proved);
  v.seconds = s.seconds;
  verified_.push_back(v);
  if (s.role == CellRole::Witness) search_again_if_unexplained(s.verifies);
}

JobState::Progress JobState::progress() const {
  Progress p;
  p.items_done = items_done_;
  p.items_queued = queue_.size();
  p.items_running = running_.size();
  p.cuts = cuts_;
  p.cells = cells_.size() + (grid_end_ - grid_next_);
  p.cells_out = cells_out_;
  for (const Cell& c : cells_) {
    const CellState& s = c.state;
    if (s.complete) {
      ++p.cells_done;
      p.boxes += s.report.cusp_stats.boxes + s.report.node_stats.boxes + s.collision.stats.boxes;
      p.cusps += s.report.cusps.size();
      p.nodes += s.report.nodes.size();
    } else {
      p.boxes += s.collected.cusp_stats.boxes + s.collected.node_stats.boxes + s.collision_collected.stats.boxes;
      p.cusps += s.collected.cusps.size();
      for (const BallRoot& b : s.collected.ball_roots) p.nodes += lo(b.tight(kR)) > 0.0 ? 1 : 0;
    }
  }
  return p;
}

RunRecord JobState::snapshot(const std::string& status, double wall_seconds, int ranks,
                             const Balance& balance) const {
  RunRecord r;
  r.version = THOM_VERSION;
  r.config_path = config_.path;
  r.config_text = config_.text;
  r.ranks = ranks;
  r.status = status;
  r.wall_seconds = previous_wall_ + wall_seconds;
  r.is_sweep = config_.sweep.active();
  for (const SweepAxis& a : config_.sweep.axes)
    r.sweep_parameters.emplace_back(Parameters::kNames[a.parameter]);
  // Finished verification cells are written as their VerifyRecord only.
  std::vector<std::int32_t> row(cells_.size(), -1);
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const CellState& s = cells_[i].state;
    if (s.role != CellRole::Sweep && s.complete) continue;
    row[i] = static_cast<std::int32_t>(r.cells.size());
    r.cells.push_back(s);
  }
  for (CellState& s : r.cells) {
    if (s.parent >= 0) s.parent = row[s.parent];
    if (s.verifies >= 0) s.verifies = row[s.verifies];
  }
  for (VerifyRecord v : verified_) {
    v.cell = row[v.cell];
    r.verified.push_back(v);
  }
  r.balance = balance;
  r.next_item_id = next_id_;
  r.grid_next = grid_next_;
  r.grid_end = grid_end_;
  for (const auto& [id, w] : running_) r.outstanding.push_back(w);
  for (const WorkItem& w : queue_) r.outstanding.push_back(w);
  for (WorkItem& w : r.outstanding) w.cell = row[w.cell];
  // Canonical order, independent of the order in which cells were completed.
  if (r.is_sweep) put_in_canonical_order(r, config_.sweep);
  return r;
}

}  // namespace thom
