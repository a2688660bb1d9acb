#include "mpi/driver/run_file.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "io/result_file.hpp"
#include "mpi/driver/summary.hpp"

namespace thom {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int exit_status(const RunOutcome& outcome, const RunRecord& record) {
  if (outcome.end == RunOutcome::End::Interrupted) return outcome.signal > 0 ? 128 + outcome.signal : 1;
  return exit_status(record);
}

RunFile::RunFile(JobState& job, std::string path, int ranks)
    : job_(job), path_(std::move(path)), ranks_(ranks), start_(steady_seconds()) {
  balance_.ranks.resize(ranks);
  write("running");
}

double RunFile::elapsed() const { return steady_seconds() - start_; }

void RunFile::write(const std::string& status) {
  record_ = job_.snapshot(status, elapsed(), ranks_, balance_);
  write_run_file(path_, record_);
  last_write_ = steady_seconds();
}

void RunFile::maybe_write() {
  const JobConfig& c = job_.config();
  if (steady_seconds() - last_write_ >= std::min(c.flush_seconds, c.checkpoint_seconds)) write("running");
}

RunOutcome RunFile::complete() {
  write("complete");
  return RunOutcome{};
}

RunOutcome RunFile::interrupted(int signal, const std::string& why) {
  write("interrupted");
  std::fprintf(stderr, "\nthom: %s; checkpoint written to %s (resume with: thom_mpi --resume %s)\n", why.c_str(),
               path_.c_str(), path_.c_str());
  return RunOutcome{RunOutcome::End::Interrupted, signal, why};
}

}  // namespace thom
