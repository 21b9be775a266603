#include "app/exec/interrupt.hpp"

#include <unistd.h>

#include <csignal>

#include "render/output_file.hpp"

namespace knot::app {

namespace {

volatile std::sig_atomic_t gInterrupted = 0;
volatile std::sig_atomic_t gSignal = 0;
volatile std::sig_atomic_t gGuards = 0;

extern "C" void onSignal(int sig) {
  gSignal = sig;
  if (gGuards > 0 && !gInterrupted) {
    gInterrupted = 1;  // the render stops between frames and cleans up
    return;
  }
  // No render to stop, or a second signal: clean up and end now (async-signal-safe).
  render::removeTemporaryFilesNow();
  _exit(128 + sig);
}

}  // namespace

void installSignalHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

InterruptGuard::InterruptGuard() {
  gInterrupted = 0;
  gSignal = 0;
  gGuards = gGuards + 1;
}

InterruptGuard::~InterruptGuard() { gGuards = gGuards - 1; }

bool interruptRequested() { return gInterrupted != 0; }

void requestInterrupt() { gInterrupted = 1; }

int interruptExitCode() { return gSignal == 0 ? 0 : 128 + gSignal; }

}  // namespace knot::app
