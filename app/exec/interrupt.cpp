#include "app/exec/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>

#include "render/output_file.hpp"

namespace knot::app {

namespace {

// Atomic: the handler writes them, and every rendering thread reads the flag. Lock-free
// atomics are async-signal-safe.
static_assert(std::atomic<int>::is_always_lock_free);
std::atomic<int> gInterrupted{0};
std::atomic<int> gSignal{0};
std::atomic<int> gGuards{0};

extern "C" void onSignal(int sig) {
  gSignal = sig;
  int clear = 0;
  // The first signal under a guard: the render stops between frames and cleans up.
  if (gGuards > 0 && gInterrupted.compare_exchange_strong(clear, 1)) return;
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
  ++gGuards;
}

// The last guard ends the interrupt it saw (its render has stopped), so that a later render
// in the same process starts clean; the signal stays for interruptExitCode().
InterruptGuard::~InterruptGuard() {
  if (--gGuards == 0) gInterrupted = 0;
}

bool interruptRequested() { return gInterrupted != 0; }

void requestInterrupt() { gInterrupted = 1; }

int interruptExitCode() { return gSignal == 0 ? 0 : 128 + gSignal; }

}  // namespace knot::app
