#include "mpi/master.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <thread>

#include <boost/mpi.hpp>

#include "io/result_file.hpp"
#include "mpi/driver/progress.hpp"
#include "mpi/driver/signals.hpp"
#include "mpi/protocol.hpp"

namespace thom {
namespace {

namespace mpi = boost::mpi;
constexpr std::size_t kSlice = 256;

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A process of this host that no longer runs (gone, or a zombie waiting to be reaped).
bool process_gone(int pid) {
  if (pid <= 0) return false;
  if (kill(pid, 0) != 0) return true;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string skip, state;
  stat >> skip >> skip >> state;
  return state == "Z" || state == "X";
}

// A worker holds up to kDepth items: the one it runs and the next ones, already in its
// mailbox, so that it never waits a round trip between two items (many sweep items take
// 0.1 ms, less than the master's nap). Measured (tests/bench/run_scaling, 400 cells, 2
// workers, over serial / over 1 worker): one item per request 1.44x / 2.1x (1 worker
// then 47% slower than serial), depth 2 and a 0.3 ms nap 1.31x / 1.49x, depth 8 and a
// 1 ms nap 1.51x / 1.87x. Items and results
// travel in order between two ranks, so results arrive in the order the items were sent
// and a Donation always concerns the front item.
constexpr std::size_t kDepth = 8;
// The master's nap when its mailbox is empty. Workers hold their next item, so it costs
// them nothing; on a machine with fewer cores than ranks every wake-up preempts a worker.
constexpr std::chrono::microseconds kNap{1000};

struct WorkerState {
  int pid = 0;
  std::string host;
  std::deque<std::uint64_t> items;  // front: running; then sent and not started
  bool ready = false;               // said Hello
  bool asked = false;                 // a DonateAsk is unanswered
  double idle_since = 0.0, last_heard = 0.0, refused_at = -1e9, item_since = 0.0;
  std::uint64_t live_boxes = 0, pending = 0;
};

}  // namespace

Master::Master(const mpi::communicator* world, JobState& job, MasterOptions options)
    : world_(world), job_(job), options_(std::move(options)) {
  balance_.ranks.resize(ranks());
}

double Master::elapsed() const { return now_seconds() - start_; }

void Master::write(const std::string& status) {
  record_ = job_.snapshot(status, elapsed(), ranks(), balance_);
  write_run_file(options_.output, record_);
  last_write_ = now_seconds();
}

void Master::maybe_write() {
  const JobConfig& c = job_.config();
  if (now_seconds() - last_write_ >= std::min(c.flush_seconds, c.checkpoint_seconds)) write("running");
}

int Master::interrupted(int signal, const std::string& why) {
  write("interrupted");
  std::fprintf(stderr, "\nthom: %s; checkpoint written to %s (resume with: thom_mpi --resume %s)\n",
               why.c_str(), options_.output.c_str(), options_.output.c_str());
  return signal > 0 ? 128 + signal : 1;
}

int Master::run() {
  start_ = now_seconds();
  write("running");
  return ranks() == 1 ? run_serial() : run_distributed();
}

int Master::run_serial() {
  ProgressReporter progress(options_.quiet);
  RankBalance& me = balance_.ranks[0];
  while (job_.has_queued()) {
    const WorkItem item = job_.pop();
    ItemRunner runner(job_.analysis(item.cell), item);
    while (!runner.step(kSlice)) {
      if (const int sig = stop_requested()) {
        progress.finish();
        return interrupted(sig, "interrupted by signal " + std::to_string(sig));
      }
      maybe_write();
      progress.update(job_.progress(), runner.stats().boxes, elapsed());
    }
    const ItemResult r = runner.result();
    me.boxes += r.stats.boxes;
    me.busy_seconds += r.seconds;
    ++me.items;
    job_.complete(item.id, r);
    maybe_write();
  }
  progress.finish();
  write("complete");
  return 0;
}

int Master::run_distributed() {
  ProgressReporter progress(options_.quiet);
  const int n = world_->size();
  std::vector<WorkerState> w(n);
  const double t0 = now_seconds();
  for (int i = 1; i < n; ++i) w[i].last_heard = w[i].idle_since = t0;
  int asks_outstanding = 0;
  double last_progress = -1e9;

  auto gone_workers = [&] {
    std::string names;
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    for (int i = 1; i < n; ++i)
      if (w[i].host == host && process_gone(w[i].pid))
        names += (names.empty() ? "" : ", ") + ("rank " + std::to_string(i) + " (pid " + std::to_string(w[i].pid) + ")");
    return names;
  };

  while (true) {
    bool got = false;
    while (auto st = world_->iprobe(mpi::any_source, mpi::any_tag)) {
      got = true;
      const int src = st->source();
      WorkerState& ws = w[src];
      const double t = now_seconds();
      ws.last_heard = t;
      switch (st->tag()) {
        case protocol::kHello: {
          protocol::Hello h;
          world_->recv(src, protocol::kHello, h);
          ws.pid = h.pid;
          ws.host = h.host;
          ws.ready = true;
          ws.idle_since = t;
          break;
        }
        case protocol::kResult: {
          ItemResult r;
          world_->recv(src, protocol::kResult, r);
          balance_.ranks[src].boxes += r.stats.boxes;
          balance_.ranks[src].busy_seconds += r.seconds;
          ++balance_.ranks[src].items;
          job_.complete(ws.items.front(), r);
          ws.items.pop_front();
          ws.item_since = t;
          if (ws.items.empty()) ws.idle_since = t;
          ws.live_boxes = ws.pending = 0;
          break;
        }
        case protocol::kDonation: {
          protocol::Donation d;
          world_->recv(src, protocol::kDonation, d);
          ws.asked = false;
          --asks_outstanding;
          if (!d.given.empty() && !ws.items.empty()) {
            balance_.ranks[src].boxes += d.partial.stats.boxes;
            balance_.ranks[src].busy_seconds += d.partial.seconds;
            ++balance_.donations;
            balance_.donated_boxes += d.given.size();
            ws.items.front() = job_.split(ws.items.front(), d.partial, std::move(d.given), std::move(d.kept));
            ws.live_boxes = 0;
          } else {
            ws.refused_at = t;
          }
          break;
        }
        case protocol::kProgress: {
          protocol::Progress p;
          world_->recv(src, protocol::kProgress, p);
          ws.live_boxes = p.boxes;
          ws.pending = p.pending;
          break;
        }
        default:
          world_->recv(src, st->tag());
      }
    }

    const double t = now_seconds();
    // Hand out work: first to idle workers, then items ahead to busy ones, one round per
    // depth, while the queue holds more than one item per worker (at the end, items stay
    // here for whoever is idle first).
    auto give = [&](int i) {
      const WorkItem item = job_.pop();
      world_->send(i, protocol::kItem,
                   protocol::Item{item, job_.cell_params(item.cell), job_.cell_role(item.cell)});
      if (w[i].items.empty()) {
        balance_.ranks[i].idle_seconds += t - w[i].idle_since;
        w[i].item_since = t;
      }
      w[i].items.push_back(item.id);
    };
    for (int i = 1; i < n && job_.has_queued(); ++i)
      if (w[i].ready && w[i].items.empty()) give(i);
    for (std::size_t depth = 2; depth <= kDepth; ++depth)
      for (int i = 1; i < n && job_.queued_count() > static_cast<std::size_t>(n - 1); ++i)
        if (w[i].ready && w[i].items.size() < depth) give(i);
    // Queue dry and someone idle: ask busy workers to share (one ask per idle worker).
    if (!job_.has_queued()) {
      int idle = 0;
      for (int i = 1; i < n; ++i) idle += w[i].ready && w[i].items.empty() ? 1 : 0;
      while (asks_outstanding < idle) {
        int best = -1;
        for (int i = 1; i < n; ++i) {
          const WorkerState& c = w[i];
          if (c.items.empty() || c.asked || t - c.refused_at < 0.02) continue;
          if (best < 0 || c.item_since < w[best].item_since) best = i;
        }
        if (best < 0) break;
        world_->send(best, protocol::kDonateAsk);
        w[best].asked = true;
        w[best].item_since = t;  // rotate among busy workers
        ++asks_outstanding;
        ++balance_.requests;
      }
    }
    if (job_.finished() && asks_outstanding == 0) break;

    if (const int sig = stop_requested()) {
      progress.finish();
      std::string why = "interrupted by signal " + std::to_string(sig);
      const std::string gone = gone_workers();
      if (!gone.empty()) why += "; worker " + gone + " died";
      const int code = interrupted(sig, why);
      world_->abort(code);
    }
    for (int i = 1; i < n; ++i) {
      if (w[i].items.empty() || t - w[i].last_heard < options_.worker_timeout) continue;
      progress.finish();
      const std::string state = process_gone(w[i].pid) ? "died" : "stopped responding";
      const int code = interrupted(0, "worker rank " + std::to_string(i) + " (pid " + std::to_string(w[i].pid) +
                                          " on " + w[i].host + ") " + state);
      world_->abort(code);
    }
    maybe_write();
    if (t - last_progress > 0.5) {
      std::uint64_t live = 0;
      for (int i = 1; i < n; ++i) live += w[i].items.empty() ? 0 : w[i].live_boxes;
      progress.update(job_.progress(), live, elapsed());
      last_progress = t;
    }
    if (!got) std::this_thread::sleep_for(kNap);
  }
  const double t = now_seconds();
  for (int i = 1; i < n; ++i) {
    if (w[i].items.empty()) balance_.ranks[i].idle_seconds += t - w[i].idle_since;
    world_->send(i, protocol::kStop);
  }
  progress.finish();
  write("complete");
  return 0;
}

}  // namespace thom
