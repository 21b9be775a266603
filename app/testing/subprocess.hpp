#pragma once
// Runs child processes in parallel, capturing what they print: `knotbench test` runs each
// script in a `knotbench run` of its own (one renderer per process, crash-isolated).

#include <functional>
#include <string>
#include <vector>

namespace knot::app {

// A command: argv[0] is the program (a path), the rest its arguments. It inherits the
// environment and the working folder; its stdin is empty.
struct ProcessSpec {
  std::vector<std::string> argv;
};

// How a command ended.
struct ProcessResult {
  int exitCode = -1;       // its exit status, or -1 if it did not exit normally
  int signal = 0;          // the signal that ended it, if one did
  std::string out;         // everything it wrote to stdout
  std::string err;         // and to stderr
  double seconds = 0;      // wall time from start to end
  std::string startError;  // why it could not be started ("" if it was)
};

// Runs every command, at most `jobs` (>= 1) at a time, starting them in the order given;
// returns their results in that order. `onDone`, if set, is called as each one ends. Once
// `stop` (if set) returns true, no further command starts (its startError says so) and
// those running are sent SIGTERM.
std::vector<ProcessResult> runProcesses(
    const std::vector<ProcessSpec>& specs, int jobs,
    const std::function<void(std::size_t, const ProcessResult&)>& onDone = {},
    const std::function<bool()>& stop = {});

// The executable of this process (to run knotbench itself).
std::string selfExecutable();

}  // namespace knot::app
