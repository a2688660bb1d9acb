// Cancellation of long set-up and wrap-up phases (internal-motion lines, singular-set
// covers, queuing of sweep cells, matching a cell's roots): a signal handler asks, the
// loops of those phases look every so often and throw Cancelled, which the driver turns
// into its interrupted ending (checkpoint, exit status 128 + signal). The searches
// themselves run in slices between which the driver looks itself.
#pragma once

#include <csignal>
#include <exception>

namespace thom {

namespace detail {
inline volatile std::sig_atomic_t g_cancel_signal = 0;
}  // namespace detail

/// Async-signal-safe: asks long set-up phases to stop (signal > 0).
inline void request_cancel(int signal) noexcept { detail::g_cancel_signal = signal; }
/// The signal that asked to cancel, or 0.
inline int cancel_requested() noexcept { return detail::g_cancel_signal; }

struct Cancelled : std::exception {
  int signal = 0;
  explicit Cancelled(int s) : signal(s) {}
  const char* what() const noexcept override { return "cancelled by a signal"; }
};

inline void throw_if_cancelled() {
  if (const int s = cancel_requested()) throw Cancelled(s);
}

}  // namespace thom
