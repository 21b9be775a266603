#pragma once
// The knotbench command-line interface: subcommand dispatch and shared helpers.

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace knot::app {

// Documented exit codes (docs/cli.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitGoldenMismatch = 1,
  kExitUsage = 2,    // usage, input or script error
  kExitRuntime = 3,  // render, runtime or internal error (a failed certificate is a bug)
};

// Maps a core error to its exit code.
int exitCodeFor(const core::Error& e);

// Prints "knotbench: error: …" to stderr and returns the exit code for `e`.
int reportError(const core::Error& e, const std::string& input = {});
int reportUsage(const std::string& message);

// Simple option scanner for subcommands: flags and `--name value` / `--name=value`.
class ArgList {
 public:
  ArgList(std::vector<std::string> args) : args_(std::move(args)) {}
  // True (and consumed) if --name is present; sets error() if it is given twice.
  bool flag(const std::string& name);
  // The value of --name (consumed), if present; sets error() if the value is missing or
  // the option is given twice.
  std::optional<std::string> value(const std::string& name);
  // The value of an option whose value may be left out: --name=V, or --name V when V is
  // one of `choices`; "" for a bare --name; nullopt if absent. Consumed.
  std::optional<std::string> optionalValue(const std::string& name, const std::vector<std::string>& choices);
  // Every value of a repeatable option.
  std::vector<std::string> values(const std::string& name);
  // Remaining positional arguments; an unknown --option left over is an error.
  std::vector<std::string> positionals();
  const std::string& error() const { return error_; }

 private:
  std::optional<std::string> take(const std::string& name);
  std::vector<std::string> args_;
  std::string error_;
};


// One subcommand: name, one-line summary, full help text and its entry point.
struct Subcommand {
  std::string name;
  std::string summary;
  std::string help;
  std::function<int(ArgList&)> run;
};

// Registry of subcommands, in listing order.
const std::vector<Subcommand>& subcommands();

// Entry point used by main().
int runCli(int argc, char** argv);

// Subcommand entry points, one file each (app/cmd_*.cpp).
int cmdInfo(ArgList& args);
int cmdIdentify(ArgList& args);  // app/cli/cmd_identify.cpp
int cmdList(ArgList& args);
int cmdMotion(ArgList& args);
// `knotbench render` and `knotbench export` (app/cli/cmd_render.cpp).
int cmdRender(ArgList& args);
int cmdExport(ArgList& args);
int cmdWeave(ArgList& args);
int cmdJoin(ArgList& args);
int cmdAnimate(ArgList& args);
int cmdEncode(ArgList& args);
int cmdRun(ArgList& args);      // app/cli/cmd_run.cpp
int cmdCheck(ArgList& args);    // app/cli/cmd_run.cpp
int cmdRepl(ArgList& args);     // app/cli/cmd_repl.cpp
int cmdCompare(ArgList& args);  // app/cli/cmd_compare.cpp
int cmdAnalyze(ArgList& args);  // app/cli/cmd_analyze.cpp
int cmdTest(ArgList& args);     // app/cli/cmd_test.cpp

}  // namespace knot::app
