#include "mpi/worker.hpp"

#include <unistd.h>

#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include <boost/mpi.hpp>

#include "mpi/driver/verification.hpp"
#include "mpi/protocol.hpp"
#include "search/case_analysis.hpp"

namespace thom {
namespace {

namespace mpi = boost::mpi;
using Clock = std::chrono::steady_clock;
constexpr std::size_t kSlice = 256;                // boxes between two looks at the mailbox
constexpr std::chrono::seconds kProgressEvery{5};  // also the master's sign of life

// Analyses of recent cells (a sweep sends items of many cells).
class AnalysisCache {
 public:
  explicit AnalysisCache(const JobConfig& c) : config_(c) {}
  const CaseAnalysis& get(int cell, const Parameters& p, CellRole role) {
    auto it = cache_.find(cell);
    if (it != cache_.end()) return *it->second;
    if (cache_.size() >= 8) cache_.erase(cache_.begin());
    return *(cache_[cell] = std::make_unique<CaseAnalysis>(p, cell_settings(config_, role)));
  }

 private:
  JobConfig config_;
  std::map<int, std::unique_ptr<CaseAnalysis>> cache_;
};

// Blocks until the master sends something, without spinning a core.
mpi::status wait_for_master(const mpi::communicator& world) {
  while (true) {
    if (auto st = world.iprobe(0, mpi::any_tag)) return *st;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

void answer_donation_asks(const mpi::communicator& world, ItemRunner* runner) {
  while (world.iprobe(0, protocol::kDonateAsk)) {
    world.recv(0, protocol::kDonateAsk);
    protocol::Donation d;
    if (runner && runner->pending() >= 2) {
      d.given = runner->donate(runner->pending() / 2);
      d.partial = runner->take_result();
      d.kept = runner->pending_boxes();
    }
    world.send(0, protocol::kDonation, d);
  }
}

}  // namespace

int run_worker(const mpi::communicator& world, const JobConfig& config) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  world.send(0, protocol::kHello, protocol::Hello{static_cast<int>(getpid()), host});
  AnalysisCache cache(config);
  while (true) {
    const mpi::status st = wait_for_master(world);
    if (st.tag() == protocol::kStop) {
      world.recv(0, protocol::kStop);
      return 0;
    }
    if (st.tag() == protocol::kDonateAsk) {
      answer_donation_asks(world, nullptr);
      continue;
    }
    protocol::Item msg;
    world.recv(0, protocol::kItem, msg);
    ItemRunner runner(cache.get(msg.item.cell, msg.params, msg.role), msg.item);
    auto last_progress = Clock::now();
    while (!runner.step(kSlice)) {
      answer_donation_asks(world, &runner);
      if (Clock::now() - last_progress > kProgressEvery) {
        const ItemResult so_far = runner.result();
        world.send(0, protocol::kProgress, protocol::Progress{so_far.stats.boxes, runner.pending()});
        last_progress = Clock::now();
      }
    }
    world.send(0, protocol::kResult, runner.result());
  }
}

}  // namespace thom
