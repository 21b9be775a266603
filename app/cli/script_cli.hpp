#pragma once
// Helpers shared by the script subcommands (run, check, repl).

#include <string>

#include "app/cli/cli.hpp"
#include "app/lang/evaluator.hpp"

namespace knot::app {

// Parses a --set NAME=VALUE argument: VALUE is a number if it reads as one, else a word.
bool parseSetOption(const std::string& arg, std::string& name, Value& value, std::string& error);
// Applies every --set of `args` as an override; false (with `error`) on a malformed one.
bool applySetOptions(ArgList& args, Evaluator& ev, std::string& error);
// Loads a script file, or stdin for "-" (at most kMaxScriptBytes either way).
core::Result<SourcePtr> loadScriptArg(const std::string& arg);
// Applies --set and reads the positional arguments: one SCRIPT if `wantScript` (loaded
// into `src`), else none. Returns 0, or the exit code of the usage error it reported.
int readScriptArgs(ArgList& args, Evaluator& ev, const std::string& cmd, bool wantScript, SourcePtr& src);
// Prints a diagnostic to stderr (file:line:col: error: …, source line, caret).
void printDiagnostic(const Diagnostic& d);

}  // namespace knot::app
