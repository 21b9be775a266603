#pragma once
// How much a command says on standard error: --quiet, the default, --verbose (every
// command; docs/cli.md). Quiet drops the notes ("wrote FILE") and the progress bar,
// never an error or a warning, nor data asked for (--json, -o -); verbose adds what is
// being done and how long it took.

#include <iosfwd>

namespace knot::app {

enum class Verbosity { Quiet, Normal, Verbose };

// Set once by the CLI from --quiet / --verbose (default Normal).
void setVerbosity(Verbosity v);
Verbosity verbosity();

// Standard error for a note ("wrote FILE"), or a stream that drops it under --quiet.
std::ostream& noteStream();
// Standard error under --verbose, else a stream that drops what is written.
std::ostream& verboseStream();

}  // namespace knot::app
