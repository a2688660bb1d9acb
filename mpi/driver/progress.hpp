// Progress of a long run on stderr: a line rewritten in place on a terminal, a quiet log
// line now and then otherwise.
#pragma once

#include <chrono>

#include "mpi/driver/job_state.hpp"

namespace thom {

class ProgressReporter {
 public:
  explicit ProgressReporter(bool quiet);
  /// Called often; prints when due. `live_boxes` adds boxes of items still running.
  void update(const JobState::Progress& p, std::uint64_t live_boxes, double elapsed);
  /// Ends the in-place line.
  void finish();

 private:
  bool quiet_, tty_;
  double last_;
  bool dirty_ = false;
};

}  // namespace thom
