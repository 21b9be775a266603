#pragma once
// Ctrl-C (SIGINT) and SIGTERM during long renders: a flag set by the signal handler and
// checked between frames, so a render stops cleanly and removes its temporary files.

namespace knot::app {

// Installs the handler while alive and restores the previous ones after. The first signal
// sets the flag; a second one ends the process at once (the default action).
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// True once SIGINT or SIGTERM arrived under an InterruptGuard (cleared when a guard is made).
bool interruptRequested();

// Sets the flag as a signal would (for tests and for callers that stop a render).
void requestInterrupt();

}  // namespace knot::app
