#include "mpi/master.hpp"

#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <boost/mpi.hpp>

#include "mpi/driver/signals.hpp"
#include "mpi/driver/verification.hpp"
#include "mpi/protocol.hpp"
#include "search/cancel.hpp"

namespace thom {
namespace {

namespace mpi = boost::mpi;

// The master's nap when its mailbox is empty. Workers hold their next batch, so it costs
// them nothing; on a machine with fewer cores than ranks every wake-up preempts a worker.
constexpr std::chrono::microseconds kNap{1000};
// A worker that refused to donate is not asked again for this long.
constexpr double kRefusalPause = 0.02;
// Checks that look at every worker or send (health, completed sends) run this often.
constexpr double kSweepEvery = 0.01;

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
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

}  // namespace

Master::Master(const mpi::communicator& world, JobState& job, RunFile& file, MasterOptions options)
    : world_(world), job_(job), file_(file), options_(options), progress_(options.quiet), workers_(world.size()) {
  const double t0 = steady_seconds();
  for (Worker& w : workers_) w.last_heard = w.idle_since = t0;
}

RunOutcome Master::run() {
  // A long set-up phase (a cell's analysis, the singular-set cover) that sees the signal
  // throws Cancelled; it ends the job as the stop check does.
  try {
  while (true) {
    const double cpu = thread_cpu_seconds();
    const bool got = receive();
    now_ = steady_seconds();
    hand_out();
    if (!job_.has_work()) ask_for_donations();
    const bool over = job_.finished() && asks_outstanding_ == 0;
    if (!over) {
      // Once in a while: these look at every worker or every send (O(workers)).
      if (now_ - last_sweep_ >= kSweepEvery) {
        std::erase_if(sends_, [](boost::mpi::request& r) { return r.test().has_value(); });
        check_health();
        last_sweep_ = now_;
      } else if (stop_requested()) {
        check_health();  // names dead workers and ends the job
      }
      file_.maybe_write();
      report_progress();
    }
    (got ? load_.busy_cpu : load_.idle_cpu) += thread_cpu_seconds() - cpu;
    ++(got ? load_.busy_rounds : load_.idle_rounds);
    if (over) break;
    if (!got && !work_a_slice()) std::this_thread::sleep_for(kNap);
  }
  } catch (const Cancelled& c) {
    std::string why = "interrupted by signal " + std::to_string(c.signal);
    const std::string gone = dead_workers();
    if (!gone.empty()) why += "; worker " + gone + " died";
    abort_job(c.signal, why);
  }
  stop_workers();
  progress_.finish();
  return file_.complete();
}

// ---- receiving

bool Master::receive() {
  bool got = false;
  while (auto st = world_.iprobe(mpi::any_source, mpi::any_tag)) {
    got = true;
    const int src = st->source();
    workers_[src].last_heard = now_ = steady_seconds();
    switch (st->tag()) {
      case protocol::kHello: on_hello(*st); break;
      case protocol::kResults: on_results(*st); break;
      case protocol::kDonation: on_donation(*st); break;
      case protocol::kProgress: on_progress(*st); break;
      default: world_.recv(src, st->tag());
    }
  }
  return got;
}

// A probed message may still be in flight: a large one is read from the sender's memory
// (Open MPI's single copy). A worker that dies then leaves a blocking receive waiting for
// ever ("Read -1, expected N, errno = 3"), deaf to mpirun's SIGTERM, until mpirun's
// SIGKILL ends the master without its checkpoint. Boost.MPI's own irecv of a serialized
// value is no help (it matches with MPI_Improbe, then blocks in MPI_Mrecv). So the packed
// bytes Boost.MPI sends as one message (BOOST_MPI_USE_IMPROBE) are received with a
// polled MPI_Irecv, and a stop request or a dead worker ends the job meanwhile
// (check_health), checkpoint written; then they are unpacked as Boost.MPI's recv would.
#if !defined(BOOST_MPI_USE_IMPROBE)
#error "Master::take assumes Boost.MPI sends a serialized value as one MPI_PACKED message"
#endif
template <class T>
void Master::take(const mpi::status& probed, T& value) {
  int bytes = 0;
  MPI_Get_count(&static_cast<const MPI_Status&>(probed), MPI_PACKED, &bytes);
  mpi::packed_iarchive archive(world_);
  archive.resize(static_cast<std::size_t>(bytes));
  MPI_Request req;  // matches the probed message: the first of its source and tag
  MPI_Irecv(archive.address(), bytes, MPI_PACKED, probed.source(), probed.tag(), world_, &req);
  int done = 0;
  for (int polls = 0;; ++polls) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) break;
    now_ = steady_seconds();
    check_health();
    if (polls < 1000) std::this_thread::yield();
    else std::this_thread::sleep_for(kNap);
  }
  archive >> value;
}

void Master::on_hello(const mpi::status& probed) {
  const int src = probed.source();
  protocol::Hello h;
  take(probed, h);
  Worker& w = workers_[src];
  w.pid = h.pid;
  w.host = h.host;
  w.ready = true;
  w.idle_since = now_;
  ++ready_;
  idle_.insert(src);
}

void Master::on_results(const mpi::status& probed) {
  const int src = probed.source();
  protocol::Results r;
  take(probed, r);
  Worker& w = workers_[src];
  RankBalance& b = file_.balance().ranks[src];
  for (protocol::Outcome& o : r.outcomes) {
    if (w.sent.empty() || w.sent.front().kind != o.kind)
      throw std::logic_error("protocol: rank " + std::to_string(src) + " sent the outcome of a unit not handed out");
    const Sent s = w.sent.front();
    w.sent.pop_front();
    if (o.kind == Unit::Kind::Item) {
      ItemOutcome& io = o.item;
      b.boxes += io.result.stats.boxes;
      b.busy_seconds += io.result.seconds;
      b.items += s.items;
      item_seconds_ += io.result.seconds;
      items_seen_ += s.items;
      if (io.rest.empty()) job_.complete(s.id, io.result);
      else job_.give_back(s.id, io.result, std::move(io.rest));
    } else {
      if (o.cell.cell != s.cell) throw std::logic_error("protocol: the outcome of another cell");
      b.boxes += o.cell.boxes;
      b.busy_seconds += o.cell.seconds;
      b.items += o.cell.items;
      cell_seconds_ += o.cell.seconds;
      ++cells_seen_;
      job_.complete_cell(std::move(o.cell));
    }
  }
  w.unit_since = now_;
  w.live_boxes = 0;
  if (w.sent.empty()) {
    w.idle_since = now_;
    idle_.insert(src);
  } else {
    served_.push_back(src);  // may be on its last batch
  }
}

void Master::on_donation(const mpi::status& probed) {
  const int src = probed.source();
  protocol::Donation d;
  take(probed, d);
  Worker& w = workers_[src];
  w.asked = false;
  --asks_outstanding_;
  // The worker sent its outcomes before this: the front is the unit it is running.
  if (!d.given.empty() && !w.sent.empty() && w.sent.front().kind == Unit::Kind::Item) {
    RankBalance& b = file_.balance().ranks[src];
    b.boxes += d.partial.stats.boxes;
    b.busy_seconds += d.partial.seconds;
    ++file_.balance().donations;
    file_.balance().donated_boxes += d.given.size();
    w.sent.front().id = job_.split(w.sent.front().id, d.partial, std::move(d.given), std::move(d.kept));
    w.live_boxes = 0;
  } else {
    w.refused_at = now_;
  }
}

void Master::on_progress(const mpi::status& probed) {
  const int src = probed.source();
  protocol::Progress p;
  take(probed, p);
  workers_[src].live_boxes = p.boxes;
}

// ---- handing out

std::size_t Master::batch_size() {
  const std::size_t available = job_.available();
  if (available == 0) return 0;
  const std::size_t workers = static_cast<std::size_t>(std::max(ready_, 1));
  const std::size_t share = (available + 2 * workers - 1) / (2 * workers);
  const bool items = job_.queued_items() > 0;
  const std::uint64_t seen = items ? items_seen_ : cells_seen_;
  const double mean = seen == 0 ? 0.0 : (items ? item_seconds_ : cell_seconds_) / static_cast<double>(seen);
  // Nothing seen yet: one unit (its time is unknown). Units of no measurable time: the cap.
  std::size_t by_time = seen == 0 ? 1 : mean <= 0.0 ? kMaxBatch : static_cast<std::size_t>(kBatchSeconds / mean);
  return std::clamp<std::size_t>(std::min(share, by_time), 1, kMaxBatch);
}

void Master::send_batch(int i, std::size_t units) {
  Worker& w = workers_[i];
  protocol::Work work;
  for (std::size_t k = 0; k < units && job_.has_work();) {
    Unit u = job_.take(units - k);
    k += u.kind == Unit::Kind::Item ? u.items : 1;
    w.sent.push_back(Sent{u.kind, u.item.id, u.cell, u.items});
    work.units.push_back(protocol::UnitOrder{std::move(u), job_.cell_params(w.sent.back().cell),
                                             job_.cell_role(w.sent.back().cell),
                                             job_.cell_depth(w.sent.back().cell),
                                             job_.cell_retried(w.sent.back().cell)});
  }
  if (work.units.empty()) return;
  sends_.push_back(world_.isend(i, protocol::kWork, work));
  if (w.sent.size() == work.units.size()) {  // it was idle
    idle_.erase(i);
    file_.balance().ranks[i].idle_seconds += now_ - w.idle_since;
    w.unit_since = now_;
  }
  w.last_batch = work.units.size();
}

void Master::hand_out() {
  // Idle workers first (lowest rank first); then a second batch to each worker that sent
  // outcomes this round and is on its last batch, so that it never waits a round trip,
  // while more than one unit per worker waits (at the end, units stay here for whoever
  // is idle first). Only those workers are looked at: a round costs O(its messages).
  while (!idle_.empty() && job_.has_work()) {
    const int i = *idle_.begin();
    send_batch(i, batch_size());
    served_.push_back(i);
  }
  for (const int i : served_) {
    if (job_.available() <= static_cast<std::size_t>(ready_)) break;
    const Worker& w = workers_[i];
    if (!w.sent.empty() && w.sent.size() <= w.last_batch) send_batch(i, batch_size());
  }
  served_.clear();
}

// Queue dry and someone idle: ask busy workers to share (one ask per idle worker), the
// one whose unit has run longest first.
void Master::ask_for_donations() {
  const int idle = static_cast<int>(idle_.size());
  while (asks_outstanding_ < idle) {
    int best = -1;
    for (int i = 1; i < world_.size(); ++i) {
      const Worker& c = workers_[i];
      if (c.sent.empty() || c.asked || now_ - c.refused_at < kRefusalPause) continue;
      if (best < 0 || c.unit_since < workers_[best].unit_since) best = i;
    }
    if (best < 0) break;
    world_.send(best, protocol::kDonateAsk);
    workers_[best].asked = true;
    workers_[best].unit_since = now_;  // rotate among busy workers
    ++asks_outstanding_;
    ++file_.balance().requests;
  }
}

// ---- the master's own unit

bool Master::work_a_slice() {
  if (!options_.works) return false;
  const bool running = own_item_ || own_cell_;
  if (!running) {
    // Workers first: only when every one has said Hello and holds work.
    if (ready_ < world_.size() - 1 || !idle_.empty() || !job_.has_work()) return false;
    own_ = job_.take(1);
    if (own_.kind == Unit::Kind::Item) own_item_.emplace(job_.analysis(own_.cell), own_.item, job_.item_budget());
    else own_cell_.emplace(job_.analysis(own_.cell), own_.cell, job_.item_budget());
  } else if (!idle_.empty() && !job_.has_work()) {
    // A worker waits and nothing is queued: share, as a worker asked to does.
    if (own_item_ && own_item_->pending() >= 2) {
      std::vector<FlatBox> given = own_item_->runner().donate(own_item_->pending() / 2);
      const ItemResult partial = own_item_->runner().take_result();
      own_.item.id = job_.split(own_.item.id, partial, std::move(given), own_item_->runner().pending_boxes());
    } else if (own_cell_) {
      own_cell_->stop_early();
    }
  }
  const double t0 = steady_seconds();
  const bool done = own_item_ ? own_item_->step() : own_cell_->step();
  file_.balance().ranks[0].busy_seconds += steady_seconds() - t0;
  if (done) finish_own_unit();
  return true;
}

void Master::finish_own_unit() {
  RankBalance& me = file_.balance().ranks[0];
  if (own_item_) {
    ItemOutcome o = own_item_->outcome();
    own_item_.reset();
    me.boxes += o.result.stats.boxes;
    ++me.items;
    if (o.rest.empty()) job_.complete(own_.item.id, o.result);
    else job_.give_back(own_.item.id, o.result, std::move(o.rest));
  } else {
    CellOutcome o = own_cell_->outcome(singular_set_precision(job_.config(), job_.cell_role(own_.cell)));
    own_cell_.reset();
    me.boxes += o.boxes;
    me.items += o.items;
    job_.complete_cell(std::move(o));
  }
}

// ---- health, progress, the end

std::string Master::dead_workers() const {
  std::string names;
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  for (int i = 1; i < world_.size(); ++i)
    if (workers_[i].host == host && process_gone(workers_[i].pid))
      names += (names.empty() ? "" : ", ") +
               ("rank " + std::to_string(i) + " (pid " + std::to_string(workers_[i].pid) + ")");
  return names;
}

void Master::abort_job(int signal, const std::string& why) {
  progress_.finish();
  const RunOutcome o = file_.interrupted(signal, why);
  const int code = exit_status(o, file_.record());
  world_.abort(code);
  std::_Exit(code);  // MPI_Abort does not return
}

void Master::check_health() {
  if (const int sig = stop_requested()) {
    std::string why = "interrupted by signal " + std::to_string(sig);
    const std::string gone = dead_workers();
    if (!gone.empty()) why += "; worker " + gone + " died";
    abort_job(sig, why);
  }
  // A worker of this host that died, even idle: the launcher ends the job when it sees
  // that, so the master ends it first with its checkpoint and the rank's name.
  if (now_ - last_death_check_ >= kDeathCheckEvery) {
    last_death_check_ = now_;
    const std::string gone = dead_workers();
    if (!gone.empty()) abort_job(0, "worker " + gone + " died");
  }
  for (int i = 1; i < world_.size(); ++i) {
    const Worker& w = workers_[i];
    if (w.sent.empty() || now_ - w.last_heard < options_.worker_timeout) continue;
    const std::string state = process_gone(w.pid) ? "died" : "stopped responding";
    abort_job(0, "worker rank " + std::to_string(i) + " (pid " + std::to_string(w.pid) + " on " + w.host + ") " +
                     state);
  }
}

void Master::report_progress() {
  if (now_ - last_progress_ <= 0.5) return;
  std::uint64_t live = 0;
  for (const Worker& w : workers_) live += w.sent.empty() ? 0 : w.live_boxes;
  progress_.update(job_.progress(), live, file_.elapsed());
  last_progress_ = now_;
}

void Master::stop_workers() {
  boost::mpi::wait_all(sends_.begin(), sends_.end());  // all received: every outcome is in
  sends_.clear();
  const double t = steady_seconds();
  for (int i = 1; i < world_.size(); ++i) {
    if (workers_[i].sent.empty()) file_.balance().ranks[i].idle_seconds += t - workers_[i].idle_since;
    world_.send(i, protocol::kStop);
  }
}

}  // namespace thom
