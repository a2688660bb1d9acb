#include "mpi/master.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <thread>

#include <boost/mpi.hpp>

#include "io/result_file.hpp"
#include "mpi/progress.hpp"
#include "mpi/protocol.hpp"
#include "mpi/signals.hpp"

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

struct WorkerState {
  int pid = 0;
  std::string host;
  std::optional<std::uint64_t> item;  // running item
  bool idle = false;                  // waiting for an item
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
          ws.idle = true;
          ws.idle_since = t;
          break;
        }
        case protocol::kResult: {
          ItemResult r;
          world_->recv(src, protocol::kResult, r);
          balance_.ranks[src].boxes += r.stats.boxes;
          balance_.ranks[src].busy_seconds += r.seconds;
          ++balance_.ranks[src].items;
          job_.complete(*ws.item, r);
          ws.item.reset();
          ws.idle = true;
          ws.idle_since = t;
          ws.live_boxes = ws.pending = 0;
          break;
        }
        case protocol::kDonation: {
          protocol::Donation d;
          world_->recv(src, protocol::kDonation, d);
          ws.asked = false;
          --asks_outstanding;
          if (!d.given.empty() && ws.item) {
            balance_.ranks[src].boxes += d.partial.stats.boxes;
            balance_.ranks[src].busy_seconds += d.partial.seconds;
            ++balance_.donations;
            balance_.donated_boxes += d.given.size();
            ws.item = job_.split(*ws.item, d.partial, std::move(d.given), std::move(d.kept));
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
    // Hand out work to idle workers.
    for (int i = 1; i < n && job_.has_queued(); ++i) {
      if (!w[i].idle) continue;
      const WorkItem item = job_.pop();
      world_->send(i, protocol::kItem, protocol::Item{item, job_.cell_params(item.cell)});
      balance_.ranks[i].idle_seconds += t - w[i].idle_since;
      w[i].idle = false;
      w[i].item = item.id;
      w[i].item_since = t;
    }
    // Queue dry and someone idle: ask busy workers to share (one ask per idle worker).
    if (!job_.has_queued()) {
      int idle = 0;
      for (int i = 1; i < n; ++i) idle += w[i].idle ? 1 : 0;
      while (asks_outstanding < idle) {
        int best = -1;
        for (int i = 1; i < n; ++i) {
          const WorkerState& c = w[i];
          if (!c.item || c.asked || t - c.refused_at < 0.02) continue;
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
      if (!w[i].item || t - w[i].last_heard < options_.worker_timeout) continue;
      progress.finish();
      const std::string state = process_gone(w[i].pid) ? "died" : "stopped responding";
      const int code = interrupted(0, "worker rank " + std::to_string(i) + " (pid " + std::to_string(w[i].pid) +
                                          " on " + w[i].host + ") " + state);
      world_->abort(code);
    }
    maybe_write();
    if (t - last_progress > 0.5) {
      std::uint64_t live = 0;
      for (int i = 1; i < n; ++i) live += w[i].item ? w[i].live_boxes : 0;
      progress.update(job_.progress(), live, elapsed());
      last_progress = t;
    }
    if (!got) std::this_thread::sleep_for(std::chrono::microseconds(300));
  }
  const double t = now_seconds();
  for (int i = 1; i < n; ++i) {
    if (w[i].idle) balance_.ranks[i].idle_seconds += t - w[i].idle_since;
    world_->send(i, protocol::kStop);
  }
  progress.finish();
  write("complete");
  return 0;
}

}  // namespace thom
