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
  ArgList(std::vector<std::string> args) : args_(std::move(args)), given_(args_) {}
  // `declared`: every option name the command's help lists; reading another is a bug
  // (std::logic_error: the help and the parsing must agree).
  ArgList(std::vector<std::string> args, std::vector<std::string> declared)
      : args_(std::move(args)), given_(args_), declared_(std::move(declared)) {}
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
  // Whether --name was on the command line (as --name or --name=V), read or not.
  bool given(const std::string& name) const;
  // Every option name the command asked for, in the order first asked.
  const std::vector<std::string>& queried() const { return queried_; }

 private:
  void note(const std::string& name);
  std::optional<std::string> take(const std::string& name);
  std::vector<std::string> args_;
  std::vector<std::string> given_;  // the arguments as given
  std::vector<std::string> declared_;
  std::vector<std::string> queried_;
  std::string error_;
};

// One option in a command's help: its names ("--cut", or "-o, --output"), its value
// ("N", "FILE"; "" for a flag; "[=M]" for a value that may be left out) and its text
// (lines joined by '\n').
struct OptionHelp {
  std::string names;
  std::string arg;
  std::string text;
  // The names one by one: {"-o", "--output"}.
  std::vector<std::string> nameList() const;
  bool takesValue() const { return !arg.empty() && arg[0] != '['; }
};

// One subcommand: name, one-line summary, usage (after "usage: knotbench "), description,
// options, a closing paragraph and its entry point. Its help text, the man page, the shell
// completions and docs/cli.md's table are all made from these (app/cli/help_docs.cpp).
struct Subcommand {
  std::string name;
  std::string summary;
  std::string usage;
  std::string description;
  std::vector<OptionHelp> options;
  std::string footer;
  std::function<int(ArgList&)> run;
  // The option names of this command, then the common ones (commonOptions).
  std::vector<std::string> optionNames() const;
};

// The options every command takes (--quiet, --verbose, --help), read by runCli.
const std::vector<OptionHelp>& commonOptions();

// `knotbench CMD --help` and `knotbench help CMD`.
std::string helpText(const Subcommand& s);

// The subcommand named `name`, or nullptr.
const Subcommand* findSubcommand(const std::string& name);

// The first argument of `args` that is not an option of `s` (nor the value of one), as a
// usage message naming the closest option; "" if every option is known.
std::string unknownOptionMessage(const Subcommand& s, const std::vector<std::string>& args);

// Registry of subcommands, in listing order.
const std::vector<Subcommand>& subcommands();

// "knotbench VERSION (commit HASH)\n" (app/cli/version.cpp).
std::string versionText();

// The general help: the commands, the common options, the exit codes.
void printTopHelp(std::ostream& os);

// Entry point used by main(). Sets the process up first: the allocator
// (configureProcessMemory, app/exec/process_memory.hpp) and the signal handlers.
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
