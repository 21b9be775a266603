// knotbench repl: an interactive session. Each entry runs through one Evaluator, so
// variables and the scene persist; an error is reported and the session goes on.

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/cli/cli.hpp"
#include "app/exec/verbosity.hpp"
#include "app/lang/interpreter.hpp"
#include "app/lang/parser.hpp"
#include "app/cli/script_cli.hpp"

#ifdef KNOT_HAVE_READLINE
#include <readline/history.h>
#include <readline/readline.h>
#endif

namespace knot::app {

namespace {

// Reads one line, with line editing and history on a terminal.
class LineReader {
 public:
  explicit LineReader(bool interactive) : interactive_(interactive) {
#ifdef KNOT_HAVE_READLINE
    if (interactive_) {
      if (const char* home = std::getenv("HOME")) historyFile_ = std::string(home) + "/.knotbench_history";
      if (!historyFile_.empty()) read_history(historyFile_.c_str());
    }
#endif
  }
  ~LineReader() {
#ifdef KNOT_HAVE_READLINE
    if (interactive_ && !historyFile_.empty()) write_history(historyFile_.c_str());
#endif
  }

  bool read(const char* prompt, std::string& line) {
#ifdef KNOT_HAVE_READLINE
    if (interactive_) {
      char* l = readline(prompt);
      if (!l) return false;
      line = l;
      std::free(l);
      return true;
    }
#endif
    if (interactive_) std::cout << prompt << std::flush;
    return static_cast<bool>(std::getline(std::cin, line));
  }

  void remember(const std::string& entry) {
#ifdef KNOT_HAVE_READLINE
    if (interactive_ && !entry.empty()) add_history(entry.c_str());
#else
    (void)entry;
#endif
  }

 private:
  bool interactive_;
  std::string historyFile_;
};

void printReplHelp(const std::string& topic) {
  if (!topic.empty()) {
    if (const CommandInfo* c = findScriptCommand(topic)) {
      std::cout << c->usage << "\n  " << c->summary << '\n';
      return;
    }
    std::cout << "no command '" << topic << "'" << didYouMean(topic, scriptCommandNames()) << '\n';
    return;
  }
  std::cout << "commands (docs/language.md has them all, with examples):\n";
  for (const CommandInfo& c : scriptCommands()) {
    std::string n = c.name;
    std::cout << "  " << n << std::string(n.size() < 8 ? 8 - n.size() : 1, ' ') << c.summary << '\n';
  }
  std::cout << "  set NAME = VALUE, for V in A..B [step S] { ... }, include \"FILE.kb\"\n"
               "  help [COMMAND], quit\n";
}

}  // namespace

int cmdRepl(ArgList& args) {
  InterpreterOptions opt;
  if (auto o = args.value("--out")) opt.outDir = *o;
  const bool noPreview = args.flag("--no-preview");
  std::string preview = "knotbench-preview.png";
  if (auto pv = args.value("--preview")) preview = *pv;
  Interpreter target(opt);
  Evaluator ev(target);
  SourcePtr none;
  if (int rc = readScriptArgs(args, ev, "repl", false, none)) return rc;
  const std::string previewPath = (std::filesystem::path(opt.outDir) / preview).lexically_normal().string();

  // On a terminal, a banner and the preview's path on standard output; from a pipe or a
  // file, no banner, and the path as a note on standard error.
  const bool interactive = isatty(0) != 0;
  if (interactive && verbosity() != Verbosity::Quiet)
    std::cout << "knotbench repl: type 'help' for commands, 'quit' to leave.\n";
  if (!noPreview)
    (interactive ? std::cout : noteStream())
        << "preview image: " << previewPath << " (re-rendered after each command that changes the scene)\n";
  std::cout << std::flush;
  // The exit code of a session read from a pipe: the worst of its commands'.
  int worst = kExitOk;

  bool dirty = false;
  ev.setDiagnosticHandler(printDiagnostic);
  ev.setCommandHandler([&](const CommandInfo& c) { dirty = dirty || c.changesScene; });
  LineReader reader(interactive);
  std::string line;
  while (reader.read("kb> ", line)) {
    EntryAssembler assembler;
    assembler.add(line);
    while (!assembler.complete() && reader.read("... ", line)) assembler.add(line);
    const std::string entry = assembler.text();
    reader.remember(entry);
    std::string word = entry.substr(0, entry.find_first_of(" \t"));
    if (word == "quit" || word == "exit") break;
    if (word == "help") {
      std::string rest = entry.size() > 4 ? entry.substr(5) : "";
      rest.erase(0, rest.find_first_not_of(" \t"));
      rest.erase(rest.find_last_not_of(" \t\r") + 1);
      printReplHelp(rest);
      continue;
    }
    ev.clearDiagnostics();
    ev.runSource(makeSource("<repl>", entry, "."));
    worst = std::max(worst, ev.exitCode());
    if (dirty && target.hasKnot() && !noPreview) {
      dirty = false;
      try {
        target.renderTo(preview, {});
      } catch (const ScriptError& e) {
        printDiagnostic(e.diagnostic());
        worst = std::max(worst, e.diagnostic().exitCode());
      }
    }
    std::cout << std::flush;
  }
  if (interactive) std::cout << '\n';
  return interactive ? kExitOk : worst;
}

}  // namespace knot::app
