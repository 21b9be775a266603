// knotbench run and knotbench check: run or validate a script in batch mode.

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <sstream>

#include "app/lang/check_target.hpp"
#include "app/cli/cli.hpp"
#include "app/lang/evaluator.hpp"
#include "app/lang/interpreter.hpp"
#include "app/cli/script_cli.hpp"
#include "app/exec/values.hpp"
#include "app/exec/verbosity.hpp"
#include "core/base/plural.hpp"
#include "core/base/file.hpp"
#include "app/testing/junit.hpp"

namespace knot::app {

bool parseSetOption(const std::string& arg, std::string& name, Value& value, std::string& error) {
  std::size_t eq = arg.find('=');
  name = arg.substr(0, eq);
  bool okName = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
  for (char c : name) okName = okName && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (eq == std::string::npos || !okName) {
    error = "--set takes NAME=VALUE with a variable name of letters, digits and _ (got '" + arg + "')";
    return false;
  }
  std::string text = arg.substr(eq + 1);
  char* end = nullptr;
  double d = text.empty() ? 0 : std::strtod(text.c_str(), &end);
  if (!text.empty() && end && *end == '\0' && !std::isspace(static_cast<unsigned char>(text[0])))
    value = Value::makeNumber(d);
  else
    value = Value::makeWord(text);
  // "--set frames=out/%04d.png" is a template, as the same text in a script would be.
  value.isTemplate = value.isText() && text.find('%') != std::string::npos;
  return true;
}

bool applySetOptions(const std::vector<std::string>& sets, Evaluator& ev, std::string& error) {
  for (const std::string& s : sets) {
    std::string name;
    Value v;
    if (!parseSetOption(s, name, v, error)) return false;
    ev.overrideVariable(name, v);
  }
  return true;
}

core::Result<SourcePtr> loadScriptArg(const std::string& arg) {
  if (arg == "-") {
    auto text = core::readBoundedFile("/dev/stdin", kMaxScriptBytes);
    if (!text) return text.error();
    return makeSource("<stdin>", std::move(text).value(), ".");
  }
  return loadSourceFile(arg);
}

void printDiagnostic(const Diagnostic& d) { std::cerr << formatDiagnostic(d); }

int readScriptArgs(ArgList& args, Evaluator& ev, const std::string& cmd, bool wantScript, SourcePtr& src,
                   std::vector<std::string>* sets) {
  std::string error;
  const std::vector<std::string> given = args.values("--set");
  if (!applySetOptions(given, ev, error)) return reportUsage(error);
  if (sets) *sets = given;
  auto pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  const std::string help = "see 'knotbench " + cmd + " --help'";
  if (!wantScript) return pos.empty() ? 0 : reportUsage(cmd + " takes no arguments (" + help + ")");
  if (pos.size() != 1) return reportUsage(cmd + " takes one SCRIPT (a .kb file, or - for stdin); " + help);
  auto loaded = loadScriptArg(pos[0]);
  if (!loaded) return reportError(loaded.error().prefixed("cannot read the script: "));
  src = *loaded;
  ev.setDiagnosticHandler(printDiagnostic);
  return 0;
}

int readUpdatePolicy(ArgList& args, UpdateGoldens& update) {
  const std::vector<std::string> names = {"none", "missing", "all"};
  const auto u = args.optionalValue("--update-goldens", names);
  if (!u) return 0;
  if (u->empty() || *u == "all") update = UpdateGoldens::All;
  else if (*u == "missing") update = UpdateGoldens::Missing;
  else if (*u == "none") update = UpdateGoldens::None;
  else return reportUsage("--update-goldens takes none, missing or all (got '" + *u + "'); alone it means all");
  return 0;
}

std::vector<CheckResult> plannedChecks(const SourcePtr& src, const std::vector<std::string>& sets) {
  CheckTarget target;
  EvalOptions eo;
  eo.keepGoing = true;
  Evaluator ev(target, eo);
  std::string error;  // already reported by the run
  applySetOptions(sets, ev, error);
  ev.runSource(src);
  return target.plannedChecks();
}

int cmdRun(ArgList& args) {
  InterpreterOptions opt;
  const std::optional<std::string> out = args.value("--out");
  const std::optional<std::string> goldenDir = args.value("--golden-dir");
  const std::optional<std::string> junit = args.value("--junit");
  if (out) opt.outDir = *out;
  if (goldenDir) opt.goldenDir = *goldenDir;
  if (int rc = readUpdatePolicy(args, opt.update)) return rc;
  Interpreter target(opt);
  Evaluator ev(target);
  SourcePtr src;
  std::vector<std::string> sets;
  if (int rc = readScriptArgs(args, ev, "run", true, src, &sets)) return rc;
  ev.setDiagnosticHandler([&target](const Diagnostic& d) {
    printDiagnostic(d);
    target.noteDiagnostic(d);
  });
  const auto started = std::chrono::steady_clock::now();
  ev.runSource(src);
  int code = ev.exitCode();
  // Goldens the update policy accepted are written only if the script completed: no script
  // or runtime error, and no value expectation failed.
  if (target.hasPendingGoldens()) {
    const bool valueFailed = std::any_of(target.checks().begin(), target.checks().end(), [](const CheckResult& c) {
      return c.kind != CheckKind::Golden && c.status != CheckStatus::Passed;
    });
    const bool completed = code != kExitUsage && code != kExitRuntime && !valueFailed;
    auto lines = target.finishGoldens(completed);
    if (!lines) return reportError(lines.error());
    // Notes on standard error: "wrote golden ...", or why nothing was written.
    for (const std::string& l : *lines) (completed ? noteStream() : std::cerr) << (completed ? "" : "note: ") << l << '\n';
  }
  std::size_t failed = 0;
  for (const CheckResult& c : target.checks()) failed += c.status == CheckStatus::Failed;
  if (code == kExitOk && failed) code = kExitGoldenMismatch;
  if (code == kExitGoldenMismatch)
    std::cerr << "knotbench: " << core::counted(static_cast<long long>(failed), "expectation") << " failed in "
              << src->name << '\n';
  if (junit) {
    ScriptResult r;
    r.script = src->name;
    r.exitCode = code;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    r.checks = target.checks();
    if (code == kExitUsage || code == kExitRuntime) appendSkipped(r, plannedChecks(src, sets));
    std::string again = "knotbench run " + shellWord(src->name);
    if (goldenDir) again += " --golden-dir " + shellWord(*goldenDir);
    if (out) again += " --out " + shellWord(*out);
    for (const std::string& s : sets) again += " --set " + shellWord(s);
    setUpdateCommands(r, again);
    if (auto w = writeJUnit(*junit, {r}); !w) return reportError(w.error());
  }
  return code;
}

int cmdCheck(ArgList& args) {
  CheckTarget target;
  EvalOptions eo;
  eo.keepGoing = true;
  Evaluator ev(target, eo);
  SourcePtr src;
  if (int rc = readScriptArgs(args, ev, "check", true, src)) return rc;
  ev.runSource(src);
  const std::size_t errors = ev.diagnostics().size();
  if (errors == 0) {
    std::cout << src->name << ": ok (" << target.commandCount() << " commands checked)\n";
    return kExitOk;
  }
  std::cerr << "knotbench: " << errors << " error" << (errors == 1 ? "" : "s") << " in " << src->name << '\n';
  return ev.exitCode();
}

}  // namespace knot::app
