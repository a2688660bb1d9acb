// Rank 0 of a run on several ranks: hands out batches of units to the workers, collects
// their outcomes into the JobState, asks busy workers to share when the queue runs dry,
// watches the workers' health and keeps the result file up to date. The protocol is
// described in mpi/PROTOCOL.md; one rank runs the serial driver instead
// (mpi/driver/serial_run.hpp).
#pragma once

#include <deque>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <boost/mpi/communicator.hpp>
#include <boost/mpi/request.hpp>

#include "mpi/driver/job_state.hpp"
#include "mpi/driver/progress.hpp"
#include "mpi/driver/run_file.hpp"

namespace thom {

struct MasterOptions {
  bool quiet = false;           // no progress lines
  double worker_timeout = 120;  // seconds without a sign of life from a busy worker
  bool works = false;           // the master also runs units when every worker is fed
};

/// On at most this many workers the master also runs units between its rounds (a
/// laptop's `mpirun -np 2` then computes on both cores); on more it only serves them.
inline constexpr int kMasterWorksUpTo = 3;

class Master {
 public:
  Master(const boost::mpi::communicator& world, JobState& job, RunFile& file, MasterOptions options);
  /// Runs the job to its end and stops the workers. An interrupted run (signal, a worker
  /// dead or silent) writes its checkpoint and ends the whole job with MPI_Abort: workers
  /// may be deep in a unit (PROTOCOL.md, "Termination"); it does not return then.
  RunOutcome run();

  /// Where the master's CPU went (tests/bench/run_master_throughput): rounds of its loop
  /// that received something, and rounds that found the mailbox empty (then it naps).
  struct Load {
    double busy_cpu = 0.0, idle_cpu = 0.0;  // CPU seconds of this thread
    std::uint64_t busy_rounds = 0, idle_rounds = 0;
  };
  const Load& load() const { return load_; }

  /// Batches: the master aims at kBatchSeconds of work per Work message (estimated from
  /// the mean unit time seen so far), at most kMaxBatch units, and at most a
  /// 1/(2·workers) share of the units waiting (guided self-scheduling). Queued items of
  /// one cell and search in a batch travel merged into one item.
  static constexpr double kBatchSeconds = 0.2;
  static constexpr std::size_t kMaxBatch = 1024;

 private:
  struct Sent {  // a unit handed out, no outcome yet
    Unit::Kind kind = Unit::Kind::Item;
    std::uint64_t id = 0;  // item id (replaced by the kept part's after a donation)
    std::int32_t cell = 0;
    std::uint32_t items = 1;  // queued items merged into it
  };
  struct Worker {
    int pid = 0;
    std::string host;
    std::deque<Sent> sent;      // in the order sent; the front is running (or next to)
    std::size_t last_batch = 0;  // units in the last Work message
    bool ready = false;          // said Hello
    bool asked = false;          // a DonateAsk is unanswered
    double idle_since = 0.0, last_heard = 0.0, refused_at = -1e9, unit_since = 0.0;
    std::uint64_t live_boxes = 0;  // boxes of its current unit (Progress)
  };

  // One round of the loop, phase by phase.
  bool receive();  // drains the mailbox; false when it was empty
  /// Receives the message `probed` saw without blocking in MPI: see master.cpp.
  template <class T>
  void take(const boost::mpi::status& probed, T& value);
  void on_hello(const boost::mpi::status& probed);
  void on_results(const boost::mpi::status& probed);
  void on_donation(const boost::mpi::status& probed);
  void on_progress(const boost::mpi::status& probed);
  void hand_out();
  std::size_t batch_size();
  void send_batch(int w, std::size_t units);
  void ask_for_donations();
  /// The master's own unit (MasterOptions::works): one slice of it, taken when every
  /// worker has something and work waits; false when there was nothing to do.
  bool work_a_slice();
  void finish_own_unit();
  void check_health();
  void report_progress();
  void stop_workers();
  [[noreturn]] void abort_job(int signal, const std::string& why);
  std::string dead_workers() const;

  const boost::mpi::communicator& world_;
  JobState& job_;
  RunFile& file_;
  MasterOptions options_;
  ProgressReporter progress_;
  std::vector<Worker> workers_;  // index = rank; 0 unused
  // Work messages in flight. The master never blocks on a send: a batch larger than MPI's
  // eager limit waits for its worker to receive it, and that worker may itself be sending
  // its outcomes to the master.
  std::vector<boost::mpi::request> sends_;
  int ready_ = 0;                // workers that said Hello
  std::set<int> idle_;           // ready workers with nothing sent
  std::vector<int> served_;      // workers that sent outcomes this round (and are not idle)
  double last_sweep_ = -1e9;
  double last_death_check_ = -1e9;
  static constexpr double kDeathCheckEvery = 0.25;  // seconds: reads /proc for each local worker
  int asks_outstanding_ = 0;
  double now_ = 0.0, last_progress_ = -1e9;
  // Mean seconds of the units of each kind seen so far (batch sizes).
  double item_seconds_ = 0.0, cell_seconds_ = 0.0;
  std::uint64_t items_seen_ = 0, cells_seen_ = 0;
  Load load_;
  // The unit the master runs itself (one of the two runs is set while it has one).
  Unit own_;
  std::optional<ItemRun> own_item_;
  std::optional<CellRun> own_cell_;
};

}  // namespace thom
