// The result file of a running job (io/FORMAT.md), kept up to date by whichever driver
// runs the job (serial_run.hpp, or the MPI master): written with status "running" when
// the run starts, rewritten at least every min(flush_seconds, checkpoint_seconds), and
// at the end with status "complete" or "interrupted" (then holding the checkpoint).
#pragma once

#include <string>

#include "io/run_record.hpp"
#include "mpi/driver/job_state.hpp"

namespace thom {

/// How a run ended. Bad input never gets this far (main refuses it first).
struct RunOutcome {
  enum class End { Complete, Interrupted };
  End end = End::Complete;
  int signal = 0;   // Interrupted: the signal that stopped it (0: a worker died or went silent)
  std::string why;  // Interrupted: what happened, as printed
};

/// Exit status of thom_mpi (io/FORMAT.md): complete 0, or 3 when a verification design
/// disagrees with its cell; interrupted 128 + signal, or 1.
int exit_status(const RunOutcome& outcome, const RunRecord& record);

class RunFile {
 public:
  /// Starts the clock and writes the file with status "running".
  RunFile(JobState& job, std::string path, int ranks);

  void write(const std::string& status);
  /// Writes when the last write is older than min(flush_seconds, checkpoint_seconds).
  void maybe_write();
  /// Seconds since this run started.
  double elapsed() const;
  /// Per-rank counters of this run, written with the file.
  Balance& balance() { return balance_; }
  const std::string& path() const { return path_; }
  /// The record last written.
  const RunRecord& record() const { return record_; }

  /// Writes status "complete".
  RunOutcome complete();
  /// Writes the checkpoint with status "interrupted" and says so on stderr.
  RunOutcome interrupted(int signal, const std::string& why);

 private:
  JobState& job_;
  std::string path_;
  int ranks_;
  Balance balance_;
  RunRecord record_;
  double start_ = 0.0, last_write_ = 0.0;
};

/// Seconds of a steady clock (for the drivers' timers).
double steady_seconds();

}  // namespace thom
