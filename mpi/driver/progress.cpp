#include "mpi/driver/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace thom {

// Off a terminal the first log line comes after one period: short runs stay quiet.
ProgressReporter::ProgressReporter(bool quiet)
    : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), last_(tty_ ? -1e9 : 0.0) {}

void ProgressReporter::update(const JobState::Progress& p, std::uint64_t live_boxes, double elapsed) {
  if (quiet_) return;
  const double every = tty_ ? 0.5 : 30.0;
  if (elapsed - last_ < every) return;
  last_ = elapsed;
  char cells[96] = "", cuts[48] = "";
  if (p.cells > 1)
    std::snprintf(cells, sizeof cells, ", cells %llu/%llu (%llu out whole)", (unsigned long long)p.cells_done,
                  (unsigned long long)p.cells, (unsigned long long)p.cells_out);
  if (p.cuts > 0) std::snprintf(cuts, sizeof cuts, " (%llu cut at the budget)", (unsigned long long)p.cuts);
  std::fprintf(stderr, "%sthom: items %llu done%s, %llu running, %llu pending; boxes %llu; roots %llu cusps %llu nodes%s; %.1f s%s",
               tty_ ? "\r\033[K" : "", (unsigned long long)p.items_done, cuts,
               (unsigned long long)p.items_running, (unsigned long long)p.items_queued,
               (unsigned long long)(p.boxes + live_boxes), (unsigned long long)p.cusps,
               (unsigned long long)p.nodes, cells, elapsed, tty_ ? "" : "\n");
  std::fflush(stderr);
  dirty_ = tty_;
}

void ProgressReporter::finish() {
  if (dirty_) std::fprintf(stderr, "\n");
  dirty_ = false;
}

}  // namespace thom
