#include "app/exec/interrupt.hpp"

#include <csignal>

namespace knot::app {

namespace {

volatile std::sig_atomic_t gInterrupted = 0;
struct sigaction gOldInt, gOldTerm;

extern "C" void onInterrupt(int sig) {
  gInterrupted = 1;
  // A second signal takes the default action.
  std::signal(sig, SIG_DFL);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  gInterrupted = 0;
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &gOldInt);
  sigaction(SIGTERM, &sa, &gOldTerm);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &gOldInt, nullptr);
  sigaction(SIGTERM, &gOldTerm, nullptr);
}

bool interruptRequested() { return gInterrupted != 0; }

void requestInterrupt() { gInterrupted = 1; }

}  // namespace knot::app
