#pragma once
// The results of golden-frame testing as plain data: each `expect` of a script is a
// check (a test case), and a script's run is its checks plus the error that stopped it.
// `knotbench run --junit` and `knotbench test` write them as JUnit XML and HTML
// (app/testing/); `knotbench test --merge-reports` reads them back.

#include <cstddef>
#include <string>
#include <vector>

namespace knot::app {

// How a check ended.
enum class CheckStatus {
  Passed,   // matched (or the update policy wrote its golden)
  Failed,   // a golden did not match or is missing, or a value differs
  Error,    // the script itself failed (an error outside any check, or inside one)
  Skipped,  // never reached: the script stopped at an error before it
};

// The word for a status: passed, failed, error, skipped.
const char* checkStatusName(CheckStatus s);

// What kind of `expect` a check is.
enum class CheckKind {
  Golden,  // expect golden "NAME.png"
  Value,   // expect QUERY=VALUE...
  Script,  // not an expect: the error that stopped the script
};

// One check of a script: a test case.
struct CheckResult {
  CheckKind kind = CheckKind::Golden;
  std::string name;  // the golden as the script names it ("overhand_lift.png"), or "crossings=3"
  CheckStatus status = CheckStatus::Passed;
  std::string location;  // file:line:col of the expect (or of the error)
  int line = 0;          // its line, 0 if unknown
  std::string message;   // one line: what matched, what did not, why it was skipped
  std::string detail;    // the full diagnostic (source line, caret, notes) of a failure or error
  std::vector<std::string> notes;
  std::string golden;    // the golden file compared with
  std::string measured;  // "2242 pixels differ (5.19 %), max channel delta 164"
  std::string allowed;   // "channel delta > 3 on at most 400 pixels and 0.1 % (tolerance default)"
  std::string actual, expected, diff, candidate;  // images the check left in the out folder
  std::string written;                            // the golden the update policy wrote ("" if none)
  std::string update;                             // the command that accepts this check's image as its golden
  double seconds = 0;
};

// One script's run.
struct ScriptResult {
  std::string script;  // its path, as run
  int exitCode = 0;    // of `knotbench run`: 0, 1, 2 or 3 (docs/cli.md)
  double seconds = 0;
  std::vector<CheckResult> checks;  // in the order the script runs them
  std::string output;               // what the run printed on stdout
  std::string errors;               // and on stderr
};

// Counts over test cases.
struct TestTotals {
  std::size_t passed = 0, failed = 0, errors = 0, skipped = 0, written = 0;
  std::size_t tests() const { return passed + failed + errors + skipped; }
};

// The totals of some scripts.
TestTotals totals(const std::vector<ScriptResult>& scripts);
// "3 passed, 1 failed", then ", 2 skipped" and ", 1 error" when there are any.
std::string summaryLine(const TestTotals& t);
// One line per check that did not pass, in order: "FAILED file:line:col: message",
// "ERROR file:line:col: message".
std::vector<std::string> failureLines(const std::vector<ScriptResult>& scripts);
// The exit code of a whole run: the highest of its scripts' (0 all passed, 1 a check
// failed, 2 a script error, 3 a runtime error).
int runExitCode(const std::vector<ScriptResult>& scripts);
// Sorts scripts by path, the order every report lists them in.
void sortScripts(std::vector<ScriptResult>& scripts);

// For a script that stopped at an error: appends the checks of `planned` (every check a
// complete run performs, in order) that it never reached, as skipped.
void appendSkipped(ScriptResult& script, const std::vector<CheckResult>& planned);
// Sets the command that accepts each failed golden of `script`: `prefix` (a command that
// runs the script, e.g. "knotbench test tests/scripts/x.kb") with --update-goldens=missing
// for a missing golden, or --update-goldens (all) for one that differs.
void setUpdateCommands(ScriptResult& script, const std::string& prefix);
// `s` as one word of a POSIX shell command: unchanged if plain, else in single quotes.
std::string shellWord(const std::string& s);

}  // namespace knot::app
