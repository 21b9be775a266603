#pragma once
// The evaluator: walks a parsed script, keeps variables, runs loops and includes,
// evaluates arguments into ParamDicts and calls a ScriptTarget. Errors become located
// Diagnostics; a run stops at the first error unless it is only checking.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "app/lang/parser.hpp"
#include "app/lang/script_target.hpp"

namespace knot::app {

// How the evaluator reacts to errors.
struct EvalOptions {
  bool keepGoing = false;      // report every error (check mode) instead of stopping at the first
  std::size_t maxErrors = 20;  // with keepGoing: stop after this many
  std::size_t maxIterations = 1000000;  // per loop, against runaway ranges
  bool includes = true;        // false: `include` is an error (the fuzzers read no files)
};

// Runs scripts against a target. One evaluator keeps its variables across runs (the
// REPL runs each entry through the same one).
class Evaluator {
 public:
  explicit Evaluator(ScriptTarget& target, EvalOptions options = {});

  // Defines a variable that the script's own `set` does not change (--set name=value).
  void overrideVariable(const std::string& name, Value v);
  // Defines or changes a variable.
  void setVariable(const std::string& name, Value v);
  // The variable's value, or nullptr.
  const Value* variable(const std::string& name) const;

  // Runs a script file (path as given by the user). False if an error was recorded.
  bool runFile(const std::string& path);
  // Runs parsed-on-the-spot source text (stdin, a REPL entry, a test).
  bool runSource(const SourcePtr& source);

  // Every diagnostic recorded so far, in order.
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }
  void clearDiagnostics();
  // The exit code the diagnostics earn: 0 if none, else the code of the first error
  // that stopped the run, or 1 if only expectations failed.
  int exitCode() const;
  // Called with each diagnostic as it is recorded, e.g. to print it at once.
  void setDiagnosticHandler(std::function<void(const Diagnostic&)> f) { onDiag_ = std::move(f); }
  // Called after each command that ran without error.
  void setCommandHandler(std::function<void(const CommandInfo&)> f) { onCommand_ = std::move(f); }

  // Formats a printf-style template ("frames/%04d.png") with values; throws ScriptError
  // at `loc` if the template asks for more values than given or for a bad conversion.
  static std::string formatTemplate(const std::string& tmpl, const std::vector<Value>& values, const SourceLoc& loc);

 private:
  struct Context {
    SourceLoc loc;
    std::string note;
  };

  void runBlock(const Block& b);
  void runStatement(const Statement& s);
  void runCommand(const Statement& s);
  void runFor(const Statement& s);
  void runInclude(const Statement& s);
  bool runScript(const SourcePtr& src, const SourceLoc& includedFrom);

  Value evalTop(const Expr& e);
  // As evalTop, but a template keeps its conversions (frame templates of `animate`).
  Value evalKeepingTemplate(const Expr& e);
  Value eval(const Expr& e);
  Value evalString(const Expr& e);
  Value evalBinary(const Expr& e);
  Value evalCall(const Expr& e);
  Value lookupVariable(const std::string& name, const SourceLoc& loc) const;

  void record(Diagnostic d);
  bool shouldStop() const;

  ScriptTarget& target_;
  EvalOptions opt_;
  std::map<std::string, Value> vars_;
  std::map<std::string, Value> overrides_;
  std::vector<Value> loopValues_;         // enclosing loop variables, outermost first
  std::vector<std::string> includeStack_;  // canonical paths of the files being run
  std::vector<Context> context_;
  std::vector<Diagnostic> diags_;
  bool stopped_ = false;
  int stopCode_ = 0;
  std::function<void(const Diagnostic&)> onDiag_;
  std::function<void(const CommandInfo&)> onCommand_;
};

}  // namespace knot::app
