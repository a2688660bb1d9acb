// Rank 0: hands out work items to workers that ask, asks busy workers to give up half of
// their boxes when the queue runs dry, collects results and keeps the result file (and
// its checkpoint) up to date. With a single rank it runs the items itself.
#pragma once

#include <string>

#include <boost/mpi/communicator.hpp>

#include "mpi/driver/job_state.hpp"

namespace thom {

struct MasterOptions {
  std::string output;          // the HDF5 result file
  bool quiet = false;          // no progress lines
  double worker_timeout = 120; // seconds without a sign of life from a busy worker
};

class Master {
 public:
  /// `world` null: a serial run without MPI (thom_mpi started without mpirun).
  Master(const boost::mpi::communicator* world, JobState& job, MasterOptions options);
  /// Runs the job; the exit status (0: complete).
  int run();
  /// The record last written.
  const RunRecord& record() const { return record_; }

 private:
  int run_serial();
  int run_distributed();
  void write(const std::string& status);
  void maybe_write();
  double elapsed() const;
  int interrupted(int signal, const std::string& why);

  const boost::mpi::communicator* world_;
  int ranks() const { return world_ ? world_->size() : 1; }
  JobState& job_;
  MasterOptions options_;
  Balance balance_;
  RunRecord record_;
  double start_ = 0.0, last_write_ = 0.0;
};

}  // namespace thom
