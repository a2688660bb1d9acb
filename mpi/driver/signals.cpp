#include "mpi/driver/signals.hpp"

#include <csignal>

#include "search/cancel.hpp"

namespace thom {
namespace {
volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_cancel_long_phases = 0;
extern "C" void on_stop(int sig) {
  g_signal = sig;
  if (g_cancel_long_phases) request_cancel(sig);
}
}  // namespace

void install_stop_handlers(bool cancel_long_phases) {
  g_cancel_long_phases = cancel_long_phases ? 1 : 0;
  struct sigaction sa = {};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stop_requested() { return g_signal; }

}  // namespace thom
