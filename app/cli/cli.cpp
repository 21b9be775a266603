#include "app/cli/cli.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <new>
#include <sstream>
#include <stdexcept>

#include "app/exec/interrupt.hpp"
#include "app/exec/process_memory.hpp"
#include "app/exec/verbosity.hpp"
#include "core/base/suggest.hpp"

namespace knot::app {

int exitCodeFor(const core::Error& e) {
  return e.userSide() ? kExitUsage : kExitRuntime;
}

int reportError(const core::Error& e, const std::string& input) {
  std::cerr << "knotbench: error: " << core::printable(core::describe(e, input)) << '\n';
  return exitCodeFor(e);
}

int reportUsage(const std::string& message) {
  std::cerr << "knotbench: error: " << core::printable(message) << '\n';
  return kExitUsage;
}

void ArgList::note(const std::string& name) {
  if (!declared_.empty() && std::find(declared_.begin(), declared_.end(), name) == declared_.end())
    throw std::logic_error("the command reads option " + name + ", which its help does not list");
  if (std::find(queried_.begin(), queried_.end(), name) == queried_.end()) queried_.push_back(name);
}

bool ArgList::flag(const std::string& name) {
  note(name);
  auto it = std::find(args_.begin(), args_.end(), name);
  if (it == args_.end()) return false;
  args_.erase(it);
  if (std::find(args_.begin(), args_.end(), name) != args_.end()) {
    args_.erase(std::remove(args_.begin(), args_.end(), name), args_.end());
    if (error_.empty()) error_ = "option " + name + " given twice";
  }
  return true;
}

std::optional<std::string> ArgList::value(const std::string& name) {
  note(name);
  auto v = take(name);
  if (v && take(name) && error_.empty()) error_ = "option " + name + " given twice";
  return v;
}

std::optional<std::string> ArgList::take(const std::string& name) {
  for (std::size_t i = 0; i < args_.size(); ++i) {
    if (args_[i] == name) {
      if (i + 1 >= args_.size()) {
        error_ = "option " + name + " needs a value";
        args_.erase(args_.begin() + i);
        return std::nullopt;
      }
      std::string v = args_[i + 1];
      args_.erase(args_.begin() + i, args_.begin() + i + 2);
      return v;
    }
    if (args_[i].rfind(name + "=", 0) == 0) {
      std::string v = args_[i].substr(name.size() + 1);
      args_.erase(args_.begin() + i);
      return v;
    }
    // A short option takes its value attached too, as getopt does: -j4.
    if (name.size() == 2 && name[0] == '-' && name[1] != '-' && args_[i].size() > 2 && args_[i].rfind(name, 0) == 0) {
      std::string v = args_[i].substr(2);
      args_.erase(args_.begin() + i);
      return v;
    }
  }
  return std::nullopt;
}

std::optional<std::string> ArgList::optionalValue(const std::string& name, const std::vector<std::string>& choices) {
  note(name);
  for (std::size_t i = 0; i < args_.size(); ++i) {
    if (args_[i].rfind(name + "=", 0) == 0) {
      std::string v = args_[i].substr(name.size() + 1);
      args_.erase(args_.begin() + i);
      return v;
    }
    if (args_[i] != name) continue;
    const bool next = i + 1 < args_.size() && std::find(choices.begin(), choices.end(), args_[i + 1]) != choices.end();
    std::string v = next ? args_[i + 1] : "";
    args_.erase(args_.begin() + i, args_.begin() + i + (next ? 2 : 1));
    return v;
  }
  return std::nullopt;
}

std::vector<std::string> ArgList::values(const std::string& name) {
  note(name);
  std::vector<std::string> out;
  while (auto v = take(name)) out.push_back(*v);
  return out;
}

bool ArgList::given(const std::string& name) const {
  for (const std::string& a : given_)
    if (a == name || a.rfind(name + "=", 0) == 0) return true;
  return false;
}

std::vector<std::string> ArgList::positionals() {
  std::vector<std::string> out;
  for (const std::string& a : args_) {
    if (a.size() > 1 && a[0] == '-' && a != "-" && !(a.size() > 1 && std::isdigit(static_cast<unsigned char>(a[1])))) {
      if (error_.empty()) error_ = "unknown option '" + a + "'";
      continue;
    }
    out.push_back(a);
  }
  return out;
}


std::vector<std::string> OptionHelp::nameList() const {
  std::vector<std::string> out;
  std::istringstream in(names);
  for (std::string n; std::getline(in, n, ',');) {
    n.erase(0, n.find_first_not_of(' '));
    out.push_back(n);
  }
  return out;
}

std::vector<std::string> Subcommand::optionNames() const {
  std::vector<std::string> out;
  for (const auto* list : {&options, &commonOptions()})
    for (const OptionHelp& o : *list)
      for (const std::string& n : o.nameList()) out.push_back(n);
  return out;
}

const Subcommand* findSubcommand(const std::string& name) {
  for (const Subcommand& s : subcommands())
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

// Writes `text`'s lines, each after `indent`.
void indented(std::ostream& os, const std::string& text, std::size_t indent) {
  std::istringstream in(text);
  bool first = true;
  for (std::string line; std::getline(in, line); first = false) os << (first ? "" : std::string(indent, ' ')) << line << '\n';
}

void optionLines(std::ostream& os, const std::vector<OptionHelp>& options) {
  constexpr std::size_t kColumn = 20;
  for (const OptionHelp& o : options) {
    std::string left = "  " + o.names + (o.arg.empty() ? "" : o.arg[0] == '[' ? o.arg : " " + o.arg);
    left += left.size() + 1 < kColumn ? std::string(kColumn - left.size(), ' ') : std::string(" ");
    os << left;
    indented(os, o.text, kColumn);
  }
}

bool looksLikeOption(const std::string& a) {
  return a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.';
}

const OptionHelp* findOption(const Subcommand& s, const std::string& name) {
  for (const auto* list : {&s.options, &commonOptions()})
    for (const OptionHelp& o : *list)
      for (const std::string& n : o.nameList())
        if (n == name) return &o;
  return nullptr;
}

// The option a token names: "--size" and "--size=WxH" name --size, "-j4" names -j.
const OptionHelp* optionOf(const Subcommand& s, const std::string& token, bool& valueAttached) {
  const std::size_t eq = token.find('=');
  valueAttached = eq != std::string::npos;
  if (const OptionHelp* o = findOption(s, token.substr(0, eq))) return o;
  if (token.size() > 2 && token[1] != '-') {
    const OptionHelp* o = findOption(s, token.substr(0, 2));
    if (o && o->takesValue()) {
      valueAttached = true;
      return o;
    }
  }
  return nullptr;
}

std::string unknownCommandMessage(const std::string& cmd) {
  std::vector<std::string> names = {"help"};
  for (const Subcommand& s : subcommands()) names.push_back(s.name);
  const std::string near = core::closestMatch(cmd, names);
  return "unknown command '" + cmd + "'" + (near.empty() ? " (see 'knotbench --help')" : " (did you mean '" + near + "'?)");
}

const char* kTopHelp =
    "knotbench: a workbench for tying knots, rendered off-screen.\n"
    "\n"
    "usage: knotbench <command> [options]\n"
    "       knotbench help <command> | --help | --version\n"
    "\n"
    "KNOT is a name (overhand, 8_18, any prime knot to 10 crossings such as 10_165, m3_1 for\n"
    "a mirror image, 3_1#4_1 for a connected sum) or a quoted code in the paper's notation\n"
    "('1+ 2- 3+ 1- 2+ 3-'), O/U notation, KnotInfo signed integers, a DT or a PD code;\n"
    "@FILE reads it from a file and - from standard input.\n"
    "\n"
    "commands:\n";

}  // namespace

void printTopHelp(std::ostream& os) {
  os << kTopHelp;
  for (const Subcommand& s : subcommands()) {
    os << "  " << s.name << std::string(s.name.size() < 10 ? 10 - s.name.size() : 1, ' ') << s.summary << '\n';
  }
  os << "\noptions of every command:\n";
  optionLines(os, commonOptions());
  os << "\nRun 'knotbench help <command>' or 'knotbench <command> --help' for a command's options.\n"
        "Data (-o -, --json, reports) goes to standard output; messages go to standard error.\n"
        "Exit codes: 0 ok, 1 golden mismatch, 2 usage or input error, 3 runtime or internal error.\n";
}

std::string helpText(const Subcommand& s) {
  std::ostringstream os;
  os << "usage: knotbench ";
  indented(os, s.usage, 0);
  os << '\n' << s.description << '\n';
  if (!s.options.empty()) {
    os << "\noptions:\n";
    optionLines(os, s.options);
  }
  os << "\noptions of every command:\n";
  optionLines(os, commonOptions());
  if (!s.footer.empty()) os << '\n' << s.footer << '\n';
  return os.str();
}

std::string unknownOptionMessage(const Subcommand& s, const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (!looksLikeOption(a)) continue;
    bool attached = false;
    if (const OptionHelp* o = optionOf(s, a, attached)) {
      if (o->takesValue() && !attached) ++i;  // its value, whatever it looks like
      continue;
    }
    const std::string name = a.substr(0, a.find('='));
    const std::string near = core::closestMatch(name, s.optionNames());
    return s.name + ": unknown option '" + name + "'" +
           (near.empty() ? " (see 'knotbench " + s.name + " --help')" : " (did you mean '" + near + "'?)");
  }
  return {};
}

int runCli(int argc, char** argv) {
  // Before any thread allocates; a bad KNOT_LARGE_PAGES is an input error before any work.
  if (const ProcessMemory m = configureProcessMemory(); !m.error.empty()) return reportUsage(m.error);
  installSignalHandlers();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printTopHelp(std::cerr);
    return kExitUsage;
  }
  const std::string cmd = args[0];
  if (cmd == "--help" || cmd == "-h" || (cmd == "help" && args.size() == 1)) {
    printTopHelp(std::cout);
    return kExitOk;
  }
  if (cmd == "help") {
    if (args.size() > 2) return reportUsage("help takes one command (see 'knotbench --help')");
    const Subcommand* s = findSubcommand(args[1]);
    if (!s) return reportUsage(unknownCommandMessage(args[1]));
    std::cout << helpText(*s);
    return kExitOk;
  }
  if (cmd == "--version") {
    std::cout << versionText();
    return kExitOk;
  }
  const Subcommand* s = findSubcommand(cmd);
  if (!s) return reportUsage(unknownCommandMessage(cmd));
  // The common options, wherever they stand (not where an option's value is expected).
  std::vector<std::string> rest;
  bool help = false, quiet = false, verbose = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    bool attached = false;
    const OptionHelp* o = looksLikeOption(a) ? optionOf(*s, a, attached) : nullptr;
    if (a == "--help" || a == "-h") help = true;
    else if (a == "--quiet" || a == "-q") quiet = true;
    else if (a == "--verbose" || a == "-v") verbose = true;
    else rest.push_back(a);
    if (o && o->takesValue() && !attached && i + 1 < args.size()) rest.push_back(args[++i]);
  }
  if (help) {
    std::cout << helpText(*s);
    return kExitOk;
  }
  if (quiet && verbose) return reportUsage(cmd + ": give --quiet or --verbose, not both");
  setVerbosity(quiet ? Verbosity::Quiet : verbose ? Verbosity::Verbose : Verbosity::Normal);
  if (const std::string unknown = unknownOptionMessage(*s, rest); !unknown.empty()) return reportUsage(unknown);
  std::vector<std::string> declared;
  for (const OptionHelp& o : s->options)
    for (const std::string& n : o.nameList()) declared.push_back(n);
  ArgList list(std::move(rest), std::move(declared));
  try {
    const auto started = std::chrono::steady_clock::now();
    int rc = s->run(list);
    // A render stopped by SIGINT or SIGTERM exits as the signal asks (130, 143).
    if (const int signalled = interruptExitCode()) rc = signalled;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    char took[32];
    std::snprintf(took, sizeof took, "%.2f", seconds);
    verboseStream() << "knotbench: " << cmd << " took " << took << " s, exit " << rc << '\n';
    return rc;
  } catch (const std::bad_alloc&) {
    std::cerr << "knotbench: error: out of memory (the input needs more than this machine has)\n";
    return kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "knotbench: error: internal: " << e.what() << '\n';
    return kExitRuntime;
  }
}

}  // namespace knot::app
