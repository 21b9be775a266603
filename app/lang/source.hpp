#pragma once
// Script sources, source locations and located diagnostics (file:line:col: error: …).

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/result.hpp"
#include "core/base/suggest.hpp"

namespace knot::app {

// The text of one script and the name diagnostics call it by.
struct SourceFile {
  std::string name;  // as the user wrote it ("scene.kb", "<stdin>", "<repl>")
  std::string dir;   // folder that relative includes and goldens resolve against
  std::string text;

  // Line n (1-based) without its newline; empty if out of range.
  std::string_view line(int n) const;
};

// Shared ownership: tokens and diagnostics keep their file alive.
using SourcePtr = std::shared_ptr<const SourceFile>;

// Reads a script from disk, at most kMaxScriptBytes (app/exec/values.hpp); a leading
// UTF-8 byte-order mark is dropped. Errors: a folder, a larger file (input), a file that
// cannot be read (runtime).
core::Result<SourcePtr> loadSourceFile(const std::string& path);
// Wraps text (stdin, a REPL line, a test) as a source called `name`; a leading UTF-8
// byte-order mark is dropped.
SourcePtr makeSource(std::string name, std::string text, std::string dir = ".");

// A position in a script: file, 1-based line and column (in characters), and the
// length of the construct it points at, for the caret line.
struct SourceLoc {
  SourcePtr file;
  int line = 0;
  int col = 0;
  std::size_t offset = 0;  // byte offset in file->text
  std::size_t length = 1;  // bytes underlined

  bool valid() const { return file != nullptr && line > 0; }
  // "file:line:col", or "<unknown>" without a file.
  std::string str() const;
};

// What failed, and the exit code it earns (docs/cli.md).
enum class DiagnosticKind {
  Script,    // a script or usage error: exit 2
  Runtime,   // a render, file or internal error: exit 3
  Mismatch,  // a failed expectation (golden frame): exit 1
};

// One located message, with notes such as "included from …" or "in loop iteration …".
struct Diagnostic {
  DiagnosticKind kind = DiagnosticKind::Script;
  SourceLoc loc;
  std::string message;
  std::vector<std::pair<SourceLoc, std::string>> notes;

  // The process exit code for this kind: 2, 3 or 1.
  int exitCode() const;
};

// Formats "file:line:col: error: message", the source line and a caret under the
// offending text, then the notes in the same form.
std::string formatDiagnostic(const Diagnostic& d);

// Thrown inside the language layer to unwind to the statement being run; the
// evaluator turns it back into a Diagnostic value. It never leaves knot_app.
class ScriptError : public std::runtime_error {
 public:
  explicit ScriptError(Diagnostic d) : std::runtime_error(d.message), diag_(std::move(d)) {}
  ScriptError(const SourceLoc& loc, std::string message, DiagnosticKind kind = DiagnosticKind::Script)
      : ScriptError(Diagnostic{kind, loc, std::move(message), {}}) {}
  const Diagnostic& diagnostic() const { return diag_; }
  Diagnostic& diagnostic() { return diag_; }

 private:
  Diagnostic diag_;
};

// "Did you mean" (core/base/suggest.hpp), shared with the CLI and the catalog.
using core::closestMatch;
using core::didYouMean;
using core::editDistance;

}  // namespace knot::app
