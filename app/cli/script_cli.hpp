#pragma once
// Helpers shared by the script subcommands (run, check, repl).

#include <string>

#include "app/cli/cli.hpp"
#include "app/exec/golden.hpp"
#include "app/exec/test_results.hpp"
#include "app/lang/evaluator.hpp"

namespace knot::app {

// Parses a --set NAME=VALUE argument: VALUE is a number if it reads as one, else a word.
bool parseSetOption(const std::string& arg, std::string& name, Value& value, std::string& error);
// Applies --set NAME=VALUE arguments as overrides; false (with `error`) on a malformed one.
bool applySetOptions(const std::vector<std::string>& sets, Evaluator& ev, std::string& error);
// Loads a script file, or stdin for "-" (at most kMaxScriptBytes either way).
core::Result<SourcePtr> loadScriptArg(const std::string& arg);
// Applies --set and reads the positional arguments: one SCRIPT if `wantScript` (loaded
// into `src`), else none. Returns 0, or the exit code of the usage error it reported.
// `sets`, if given, receives the --set arguments applied.
int readScriptArgs(ArgList& args, Evaluator& ev, const std::string& cmd, bool wantScript, SourcePtr& src,
                   std::vector<std::string>* sets = nullptr);
// Reads --update-goldens[=none|missing|all] (a bare --update-goldens means all). Returns 0,
// or the exit code of the usage error it reported.
int readUpdatePolicy(ArgList& args, UpdateGoldens& update);
// The checks a run of `src` would perform, in order (a `knotbench check` pass with the same
// --set values, printing nothing): the test cases a run that stops early skips.
std::vector<CheckResult> plannedChecks(const SourcePtr& src, const std::vector<std::string>& sets);
// Prints a diagnostic to stderr (file:line:col: error: …, source line, caret).
void printDiagnostic(const Diagnostic& d);

}  // namespace knot::app
