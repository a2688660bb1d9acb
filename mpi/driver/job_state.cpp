#include "mpi/driver/job_state.hpp"

#include <algorithm>
#include <stdexcept>

#include "mpi/driver/cell_order.hpp"
#include "mpi/driver/verification.hpp"
#include "search/sweep.hpp"

#ifndef THOM_VERSION
#define THOM_VERSION "unknown"
#endif

namespace thom {

JobState::JobState(const JobConfig& config, std::pair<int, int> slice) : config_(config) {
  if (config_.sweep.active()) {
    const std::vector<Parameters> grid = sweep_grid(config_.manipulator, config_.sweep);
    const std::size_t n = grid.size(), k = slice.first, parts = slice.second;
    const std::size_t begin = n * k / parts, end = n * (k + 1) / parts;
    for (std::size_t i = begin; i < end; ++i) add_cell(grid[i], -1, 0);
  } else {
    add_cell(config_.manipulator, -1, 0);
  }
  fill_queue();
}

JobState::JobState(const JobConfig& config, RunRecord resumed) : config_(config) {
  previous_wall_ = resumed.wall_seconds;
  next_id_ = resumed.next_item_id;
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
  // An open cell without outstanding items was never queued (a cell is finished as soon
  // as its last item is in): fill_queue makes its items.
  fill_queue();
}

void JobState::fill_queue() {
  while (queue_.size() < kLowWater && next_unqueued_ < cells_.size()) {
    const int c = static_cast<int>(next_unqueued_++);
    if (!cells_[c].queued && !cells_[c].state.complete) queue_items(c);
  }
}

void JobState::add_cell(const Parameters& p, std::int32_t parent, std::int32_t depth) {
  Cell c;
  c.state.params = p;
  c.state.parent = parent;
  c.state.depth = depth;
  cells_.push_back(std::move(c));
}

CaseAnalysis& JobState::analysis(int cell) {
  Cell& c = cells_.at(cell);
  if (!c.analysis) c.analysis = std::make_unique<CaseAnalysis>(c.state.params, cell_settings(config_, c.state.role));
  return *c.analysis;
}

void JobState::queue_items(int cell) {
  cells_[cell].queued = true;
  CaseAnalysis& a = analysis(cell);
  if (cells_[cell].state.role == CellRole::Sweep) cells_[cell].state.internal_motion = a.internal_motion();
  for (WorkItem& w : a.initial_items(cell, next_id_)) {
    ++cells_[cell].open_items;
    queue_.push_back(std::move(w));
  }
  if (cells_[cell].open_items == 0) finish_cell(cell);
}

WorkItem JobState::pop() {
  WorkItem w = std::move(queue_.front());
  queue_.pop_front();
  running_[w.id] = w;
  return w;
}

void JobState::requeue(std::uint64_t id) {
  auto it = running_.find(id);
  if (it == running_.end()) return;
  queue_.push_front(std::move(it->second));
  running_.erase(it);
}

void JobState::complete(std::uint64_t id, const ItemResult& r) {
  auto it = running_.find(id);
  if (it == running_.end()) throw std::logic_error("result for an item that is not running");
  const int cell = it->second.cell;
  running_.erase(it);
  cells_[cell].state.collected.add(r);
  ++items_done_;
  close_item(cell);
}

std::uint64_t JobState::split(std::uint64_t id, const ItemResult& partial, std::vector<FlatBox> given,
                              std::vector<FlatBox> kept) {
  auto it = running_.find(id);
  if (it == running_.end()) throw std::logic_error("donation from an item that is not running");
  const WorkItem original = it->second;
  running_.erase(it);
  Cell& c = cells_[original.cell];
  c.state.collected.add(partial);
  ++items_done_;
  std::uint64_t kept_id = 0;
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

void JobState::close_item(int cell) {
  if (--cells_[cell].open_items == 0) finish_cell(cell);
}

void JobState::finish_cell(int cell) {
  if (cells_[cell].state.role == CellRole::Verification) return finish_verification(cell);
  CaseAnalysis& a = analysis(cell);
  CellState& s = cells_[cell].state;
  s.report = s.collected.resolve(a);
  s.internal_motion = a.internal_motion();
  if (config_.singular_set_precision > 0.0)
    s.singular_set = singular_set_boxes(a.readings(), config_.singular_set_precision);
  s.complete = true;
  s.seconds = s.report.cusp_seconds + s.report.node_seconds;
  s.collected = CaseCollector();  // the report holds what is kept
  cells_[cell].analysis.reset();
  if (fully_proved(s.report)) {
    s.status = CellStatus::Proved;
    if (config_.sweep.active()) add_verification_cells(cell);
  } else if (config_.sweep.active() && s.depth < config_.sweep.refine_depth) {
    s.status = CellStatus::Refined;
    const Parameters parent = s.params;
    const std::int32_t depth = s.depth + 1;
    for (const Parameters& child : refine_cell(parent, config_.sweep)) {
      add_cell(child, cell, depth);
      queue_items(static_cast<int>(cells_.size()) - 1);
    }
  } else {
    s.status = CellStatus::Boundary;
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

void JobState::finish_verification(int cell) {
  CellState& s = cells_[cell].state;
  s.report = s.collected.resolve(analysis(cell));
  s.complete = true;
  s.seconds = s.report.cusp_seconds + s.report.node_seconds;
  s.collected = CaseCollector();
  cells_[cell].analysis.reset();
  const bool proved = fully_proved(s.report);
  s.status = proved ? CellStatus::Proved : CellStatus::Boundary;
  VerifyRecord v;
  v.design = s.params;
  v.cell = s.verifies;
  v.sample = s.sample;
  const SearchCounts counts = counts_of(s.report);
  v.cusps = counts.cusps;
  v.nodes = counts.nodes;
  v.verdict = verification_verdict(counts_of(cells_.at(s.verifies).state.report), counts, proved);
  v.seconds = s.seconds;
  verified_.push_back(v);
}

JobState::Progress JobState::progress() const {
  Progress p;
  p.items_done = items_done_;
  p.items_queued = queue_.size();
  p.items_running = running_.size();
  p.cells = cells_.size();
  for (const Cell& c : cells_) {
    const CellState& s = c.state;
    if (s.complete) {
      ++p.cells_done;
      p.boxes += s.report.cusp_stats.boxes + s.report.node_stats.boxes;
      p.cusps += s.report.cusps.size();
      p.nodes += s.report.nodes.size();
    } else {
      p.boxes += s.collected.cusp_stats.boxes + s.collected.node_stats.boxes;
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
    if (s.role == CellRole::Verification && s.complete) continue;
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
  for (const auto& [id, w] : running_) r.outstanding.push_back(w);
  for (const WorkItem& w : queue_) r.outstanding.push_back(w);
  for (WorkItem& w : r.outstanding) w.cell = row[w.cell];
  // Canonical order, independent of the order in which cells were completed.
  if (r.is_sweep) put_in_canonical_order(r, config_.sweep);
  return r;
}

}  // namespace thom
