#include "mpi/worker.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include <boost/mpi.hpp>

#include "mpi/driver/run_file.hpp"
#include "mpi/driver/verification.hpp"
#include "mpi/driver/work_units.hpp"
#include "mpi/protocol.hpp"
#include "search/case_analysis.hpp"

namespace thom {
namespace {

namespace mpi = boost::mpi;
constexpr double kProgressEvery = 5.0;  // seconds; also the master's sign of life
// Outcomes are sent at the end of each batch, or once the oldest held is this old.
constexpr double kHoldSeconds = 1.0;

// Analyses of recent cells (a sweep sends units of many cells).
class AnalysisCache {
 public:
  explicit AnalysisCache(const JobConfig& c) : config_(c) {}
  // A leaf searched again has other settings than its first search: (cell, retried).
  const CaseAnalysis& get(int cell, const Parameters& p, CellRole role, int depth, bool retried) {
    const std::pair key{cell, retried};
    auto it = cache_.find(key);
    if (it != cache_.end()) return *it->second;
    if (cache_.size() >= 8) cache_.erase(cache_.begin());
    return *(cache_[key] = std::make_unique<CaseAnalysis>(p, cell_settings(config_, role, depth, retried)));
  }

 private:
  JobConfig config_;
  std::map<std::pair<int, bool>, std::unique_ptr<CaseAnalysis>> cache_;
};

class WorkerRank {
 public:
  WorkerRank(const mpi::communicator& world, const JobConfig& config, SyntheticUnits synthetic)
      : world_(world), config_(config), synthetic_(synthetic), cache_(config) {}

  int run() {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    world_.send(0, protocol::kHello, protocol::Hello{static_cast<int>(getpid()), host});
    while (true) {
      if (local_.empty()) {
        flush();
        const mpi::status st = wait_for_master();
        if (st.tag() == protocol::kStop) {
          world_.recv(0, protocol::kStop);
          return 0;
        }
        handle(st);
        continue;
      }
      const Order o = std::move(local_.front());
      local_.pop_front();
      if (held_.empty()) held_since_ = steady_seconds();
      held_.push_back(run_unit(o.order));
      if (o.ends_batch || steady_seconds() - held_since_ > kHoldSeconds) flush();
    }
  }

 private:
  struct Order {
    protocol::UnitOrder order;
    bool ends_batch = false;
  };

  // Blocks until the master sends something, without spinning a core: naps from 0.1 ms,
  // doubling up to 2 ms while nothing comes (many idle ranks on few cores must not eat
  // the master's CPU; a worker holds its next batch ahead, so it rarely waits at all).
  mpi::status wait_for_master() {
    auto nap = std::chrono::microseconds(100);
    while (true) {
      if (auto st = world_.iprobe(0, mpi::any_tag)) return *st;
      std::this_thread::sleep_for(nap);
      nap = std::min(2 * nap, std::chrono::microseconds(2000));
    }
  }

  // Everything in the mailbox, between two slices of a unit.
  void poll() {
    while (auto st = world_.iprobe(0, mpi::any_tag)) handle(*st);
  }

  void handle(const mpi::status& st) {
    switch (st.tag()) {
      case protocol::kWork: {
        protocol::Work w;
        world_.recv(0, protocol::kWork, w);
        for (std::size_t i = 0; i < w.units.size(); ++i)
          local_.push_back(Order{std::move(w.units[i]), i + 1 == w.units.size()});
        break;
      }
      case protocol::kDonateAsk:
        world_.recv(0, protocol::kDonateAsk);
        answer_ask();
        break;
      default:
        throw std::logic_error("protocol: worker got tag " + std::to_string(st.tag()) + " while it had work");
    }
  }

  // The outcomes held go first, so the Donation concerns the oldest unit the master has
  // no outcome for: the one running. An item gives up the bottom half of its stack; a
  // cell run whole is cut now (its rest comes back with its outcome and is queued).
  void answer_ask() {
    flush();
    protocol::Donation d;
    if (item_ && item_->pending() >= 2) {
      d.given = item_->runner().donate(item_->pending() / 2);
      d.partial = item_->runner().take_result();
      d.kept = item_->runner().pending_boxes();
    } else if (cell_) {
      cell_->stop_early();
    }
    world_.send(0, protocol::kDonation, d);
  }

  void flush() {
    if (held_.empty()) return;
    protocol::Results r;
    r.outcomes = std::move(held_);
    held_.clear();
    world_.send(0, protocol::kResults, r);
  }

  // Between two slices: the mailbox, and a sign of life now and then.
  template <class Run>
  void between_slices(const Run& run) {
    poll();
    if (steady_seconds() - last_progress_ > kProgressEvery) {
      world_.send(0, protocol::kProgress, protocol::Progress{run.boxes(), run.pending()});
      last_progress_ = steady_seconds();
    }
  }

  protocol::Outcome run_unit(const protocol::UnitOrder& order) {
    if (synthetic_.enabled) return run_synthetic(order);
    protocol::Outcome o;
    o.kind = order.unit.kind;
    const CaseAnalysis& a = cache_.get(order.unit.cell, order.params, order.role, order.depth, order.retried);
    last_progress_ = steady_seconds();
    if (order.unit.kind == Unit::Kind::Item) {
      ItemRun run(a, order.unit.item, config_.item_budget);
      item_ = &run;
      while (!run.step()) between_slices(run);
      item_ = nullptr;
      o.item = run.outcome();
    } else {
      CellRun run(a, order.unit.cell, config_.item_budget);
      cell_ = &run;
      while (!run.step()) between_slices(run);
      cell_ = nullptr;
      o.cell = run.outcome(singular_set_precision(config_, order.role));
    }
    return o;
  }

  // tests/bench: sleep instead of searching, in naps short enough to keep the mailbox
  // served; the outcome carries nothing but its bookkeeping (and the synthetic cuts).
  protocol::Outcome run_synthetic(const protocol::UnitOrder& order) {
    const bool item = order.unit.kind == Unit::Kind::Item;
    const std::vector<FlatBox>& boxes = order.unit.item.boxes;
    const double seconds = item ? synthetic_.item_seconds * static_cast<double>(boxes.size()) : synthetic_.cell_seconds;
    const double start = steady_seconds(), end = start + seconds;
    for (double left = seconds; left > 0; left = end - steady_seconds()) {
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left, 0.005)));
      poll();
    }
    protocol::Outcome o;
    o.kind = order.unit.kind;
    if (item) {
      o.item.result.id = order.unit.item.id;
      o.item.result.cell = order.unit.item.cell;
      o.item.result.kind = order.unit.item.kind;
      o.item.result.stats.boxes = boxes.size();
      o.item.result.seconds = steady_seconds() - start;
      for (const FlatBox& b : boxes)
        if (b[7] < synthetic_.item_generations)
          for (int k = 0; k < 4; ++k) {
            FlatBox next = b;
            next[7] = b[7] + 1;
            o.item.rest.push_back(next);
          }
    } else {
      o.cell.cell = order.unit.cell;
      o.cell.done = true;
      o.cell.items = o.cell.boxes = 1;
      o.cell.seconds = steady_seconds() - start;
    }
    return o;
  }

  const mpi::communicator& world_;
  const JobConfig config_;
  const SyntheticUnits synthetic_;
  AnalysisCache cache_;
  std::deque<Order> local_;             // units received, not begun
  std::vector<protocol::Outcome> held_;  // outcomes not yet sent
  double held_since_ = 0.0, last_progress_ = 0.0;
  ItemRun* item_ = nullptr;  // the unit running, for donation asks
  CellRun* cell_ = nullptr;
};

}  // namespace

int run_worker(const mpi::communicator& world, const JobConfig& config, SyntheticUnits synthetic) {
  return WorkerRank(world, config, synthetic).run();
}

}  // namespace thom
