#include "app/cli/cli.hpp"

#include <new>

#include "app/exec/interrupt.hpp"

#include <algorithm>
#include <iostream>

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

bool ArgList::flag(const std::string& name) {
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
  std::vector<std::string> out;
  while (auto v = take(name)) out.push_back(*v);
  return out;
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


namespace {

const char* kTopHelp =
    "knotbench: a workbench for tying knots, rendered off-screen.\n"
    "\n"
    "usage: knotbench <command> [options]\n"
    "       knotbench --help | --version\n"
    "\n"
    "KNOT is a name (overhand, 8_18, any prime knot to 10 crossings such as 10_165, m3_1 for\n"
    "a mirror image, 3_1#4_1 for a connected sum) or a quoted code in the paper's notation\n"
    "('1+ 2- 3+ 1- 2+ 3-'), O/U notation, KnotInfo signed integers, a DT or a PD code;\n"
    "@FILE reads it from a file and - from standard input.\n"
    "\n"
    "commands:\n";

void printTopHelp(std::ostream& os) {
  os << kTopHelp;
  for (const Subcommand& s : subcommands()) {
    os << "  " << s.name << std::string(s.name.size() < 10 ? 10 - s.name.size() : 1, ' ') << s.summary << '\n';
  }
  os << "\nRun 'knotbench <command> --help' for a command's options.\n"
        "Exit codes: 0 ok, 1 golden mismatch, 2 usage or input error, 3 runtime or internal error.\n";
}

}  // namespace

int runCli(int argc, char** argv) {
  installSignalHandlers();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printTopHelp(std::cerr);
    return kExitUsage;
  }
  const std::string cmd = args[0];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    printTopHelp(std::cout);
    return kExitOk;
  }
  if (cmd == "--version") {
    std::cout << "knotbench " << KNOTBENCH_VERSION << '\n';
    return kExitOk;
  }
  for (const Subcommand& s : subcommands()) {
    if (s.name != cmd) continue;
    ArgList rest(std::vector<std::string>(args.begin() + 1, args.end()));
    if (rest.flag("--help") || rest.flag("-h")) {
      std::cout << s.help;
      return kExitOk;
    }
    try {
      const int rc = s.run(rest);
      // A render stopped by SIGINT or SIGTERM exits as the signal asks (130, 143).
      if (const int signalled = interruptExitCode()) return signalled;
      return rc;
    } catch (const std::bad_alloc&) {
      std::cerr << "knotbench: error: out of memory (the input needs more than this machine has)\n";
      return kExitRuntime;
    } catch (const std::exception& e) {
      std::cerr << "knotbench: error: internal: " << e.what() << '\n';
      return kExitRuntime;
    }
  }
  return reportUsage("unknown command '" + cmd + "' (see 'knotbench --help')");
}

}  // namespace knot::app
