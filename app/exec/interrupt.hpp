#pragma once
// SIGINT (Ctrl-C) and SIGTERM. Outside a long render the process ends at once, with exit
// code 130 or 143 (128 + the signal, as make and xargs expect), after removing every
// temporary output file. During a render (an InterruptGuard alive) the signal sets a flag
// checked between frames, so the render stops cleanly and removes its temporary files;
// the CLI then exits with the same code.

namespace knot::app {

// Installs the process's handlers for SIGINT and SIGTERM (once, at start-up).
void installSignalHandlers();

// While alive, a signal only sets the flag; a second signal ends the process at once.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// True once SIGINT or SIGTERM arrived under an InterruptGuard (cleared when a guard is made,
// and when the last guard ends).
bool interruptRequested();

// Sets the flag as a signal would (for tests and for callers that stop a render).
void requestInterrupt();

// 130 after SIGINT, 143 after SIGTERM, 0 if no signal arrived.
int interruptExitCode();

}  // namespace knot::app
