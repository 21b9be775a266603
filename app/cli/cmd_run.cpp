// knotbench run and knotbench check: run or validate a script in batch mode.

#include <cctype>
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
#include "core/base/file.hpp"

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

bool applySetOptions(ArgList& args, Evaluator& ev, std::string& error) {
  for (const std::string& s : args.values("--set")) {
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

int readScriptArgs(ArgList& args, Evaluator& ev, const std::string& cmd, bool wantScript, SourcePtr& src) {
  std::string error;
  if (!applySetOptions(args, ev, error)) return reportUsage(error);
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

namespace {

bool parseUpdatePolicy(const std::string& s, UpdateGoldens& u) {
  if (s == "none") u = UpdateGoldens::None;
  else if (s == "missing") u = UpdateGoldens::Missing;
  else if (s == "all") u = UpdateGoldens::All;
  else return false;
  return true;
}

}  // namespace

int cmdRun(ArgList& args) {
  InterpreterOptions opt;
  if (auto o = args.value("--out")) opt.outDir = *o;
  if (auto g = args.value("--golden-dir")) opt.goldenDir = *g;
  if (auto u = args.value("--update-goldens")) {
    if (!parseUpdatePolicy(*u, opt.update)) return reportUsage("--update-goldens takes none, missing or all (got '" + *u + "')");
  }
  Interpreter target(opt);
  Evaluator ev(target);
  SourcePtr src;
  if (int rc = readScriptArgs(args, ev, "run", true, src)) return rc;
  ev.runSource(src);
  int code = ev.exitCode();
  std::size_t mismatches = 0;
  for (const Diagnostic& d : ev.diagnostics()) mismatches += d.kind == DiagnosticKind::Mismatch;
  if (code == kExitGoldenMismatch)
    std::cerr << "knotbench: " << mismatches << " expectation" << (mismatches == 1 ? "" : "s") << " failed in "
              << src->name << '\n';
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
