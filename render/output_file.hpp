#pragma once
// Writing output files safely, for every writer (PNG, SVG, meshes, JSON, videos, joins):
// the target must be a regular file or absent, never a device, FIFO, socket or folder,
// and never a read-only file; the bytes go to a temporary file beside it (a hidden name
// that fits the file system's name limit), renamed into place only when complete, with
// the replaced file's mode kept. Temporary files are registered so that a signal handler
// can remove them (removeTemporaryFilesNow). The name "-" is standard output: the bytes go
// to a temporary file in the temporary folder, copied to standard output when complete, so
// that a pipe never receives half a file.

#include <string>

#include "core/base/result.hpp"

namespace knot::render {

// The output name "-": standard output.
bool isStandardOutput(const std::string& path);
// How messages name an output: its path, or "standard output" for "-".
std::string outputName(const std::string& path);

// Whether `path` may be written: Error::input naming why not (a device, a FIFO, a
// socket, a folder, a read-only file).
core::Result<void> checkOutputTarget(const std::string& path);

// A new empty temporary file beside `path` (same folder), after checkOutputTarget; its
// mode is the replaced file's, or 0666 less the umask. Registered until committed or
// discarded. Error::runtime if the folder is missing or not writable.
core::Result<std::string> makeTempPathBeside(const std::string& path);

// Renames a finished temporary file onto `path` and forgets it; on failure removes it.
core::Result<void> commitTempFile(const std::string& temp, const std::string& path);

// Removes an abandoned temporary file and forgets it.
void discardTempFile(const std::string& temp);

// Removes every registered temporary file. Async-signal-safe: for signal handlers.
void removeTemporaryFilesNow();

}  // namespace knot::render
