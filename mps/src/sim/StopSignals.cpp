#include "sim/StopSignals.hpp"

#include <csignal>

namespace overmps {
namespace {
// The one piece of state a signal handler may touch.
volatile std::sig_atomic_t received = 0;
void onStopSignal(int sig) { received = sig; }
}  // namespace

void installStopSignals() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stopSignal() { return received; }

}  // namespace overmps
