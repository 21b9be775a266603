#include "app/cli/help_docs.hpp"

#include <sstream>

#include "app/cli/cli.hpp"

namespace knot::app {

namespace {

// Escapes text for man(7): backslashes, and a leading dot or quote.
std::string roff(const std::string& text) {
  std::string out;
  bool lineStart = true;
  for (char c : text) {
    if (lineStart && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
    lineStart = c == '\n';
  }
  return out;
}

// A help text's lines joined into one paragraph.
std::string oneLine(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line.erase(0, line.find_first_not_of(' '));
    if (!out.empty()) out += ' ';
    out += line;
  }
  return out;
}

std::string optionLabel(const OptionHelp& o) {
  return o.names + (o.arg.empty() ? "" : o.arg[0] == '[' ? o.arg : " " + o.arg);
}

void manOptions(std::ostream& os, const std::vector<OptionHelp>& options) {
  for (const OptionHelp& o : options) os << ".TP\n.B " << roff(optionLabel(o)) << '\n' << roff(oneLine(o.text)) << '\n';
}

// Markdown table cells: no pipes, no line breaks.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : oneLine(text)) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string shellWords(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// Single-quoted for zsh, with [ ] and : escaped as _arguments wants them.
std::string zshText(const std::string& text) {
  std::string out;
  for (char c : oneLine(text)) {
    if (c == '\'') out += "'\\''";
    else if (c == '[' || c == ']' || c == ':') out += std::string("\\") + c;
    else out += c;
  }
  return out;
}

}  // namespace

const std::vector<EnvironmentVariable>& environmentVariables() {
  static const std::vector<EnvironmentVariable> vars = {
      {"KNOT_RENDER_THREADS",
       "1 or 2: the threads that render an animation (default: 2 where the machine has two cores or more; "
       "the frames are the same bytes either way)."},
      {"KNOT_LARGE_PAGES",
       "0 or 1: 0 keeps the C library's allocator settings; 1, the default, puts frame buffers in one heap "
       "advised for transparent huge pages (the same bytes, fewer page faults)."},
      {"KNOT_GL_BACKEND",
       "osmesa (the default), egl (EGL surfaceless) or recording (no GL: each frame's draw list is recorded "
       "instead of drawn)."},
      {"KNOT_RECORD", "With KNOT_GL_BACKEND=recording: the file each frame's record is appended to, as a JSON line."},
      {"HOME", "knotbench repl keeps its line history in $HOME/.knotbench_history (with readline)."},
      {"LP_NUM_THREADS",
       "Mesa's llvmpipe: its rasterizer threads. Pictures and videos are the same bytes for any value."},
  };
  return vars;
}

std::string manPage() {
  std::ostringstream os;
  os << ".TH KNOTBENCH 1 \"\" \"knotbench " << KNOTBENCH_VERSION << "\" \"User Commands\"\n"
     << ".SH NAME\nknotbench \\- a workbench for tying knots, rendered off\\-screen\n"
     << ".SH SYNOPSIS\n.B knotbench\n.I command\n[options]\n.br\n.B knotbench help\n.I command\n"
     << ".SH DESCRIPTION\n"
     << roff("knotbench lays knots out, lifts them to 3D, plans and certifies tying motions (the paper "
             "\"Knot grasping, folding, and re-grasping\"), and renders them off screen. KNOT is a name "
             "(overhand, 8_18, m3_1, 3_1#4_1) or a code (paper, O/U, signed, DT or PD); @FILE reads it from a "
             "file and - from standard input. -o - writes a single-file output to standard output; messages go "
             "to standard error.")
     << "\n.SH COMMANDS\n";
  for (const Subcommand& s : subcommands()) {
    os << ".SS " << s.name << "\n" << roff(s.summary) << "\n.PP\n.nf\nknotbench " << roff(s.usage) << "\n.fi\n.PP\n"
       << roff(oneLine(s.description)) << '\n';
    manOptions(os, s.options);
    if (!s.footer.empty()) os << ".PP\n" << roff(oneLine(s.footer)) << '\n';
  }
  os << ".SH OPTIONS OF EVERY COMMAND\n";
  manOptions(os, commonOptions());
  os << ".SH EXIT STATUS\n"
     << roff("0 ok; 1 a golden frame did not match; 2 a usage or input error; 3 a runtime or internal "
             "error; 130 and 143 after SIGINT and SIGTERM.")
     << "\n.SH ENVIRONMENT\n";
  for (const EnvironmentVariable& v : environmentVariables())
    os << ".TP\n.B " << v.name << "\n" << roff(v.text) << '\n';
  os << ".SH SEE ALSO\n"
     << roff("The documentation installed with knotbench (docs/cli.md, docs/language.md, docs/notation.md).")
     << '\n';
  return os.str();
}

std::string bashCompletion() {
  std::ostringstream os;
  std::vector<std::string> names = {"help"};
  for (const Subcommand& s : subcommands()) names.push_back(s.name);
  os << "# bash completion for knotbench (generated from its help: knotbench-docgen bash)\n"
     << "_knotbench() {\n"
     << "  local cur=${COMP_WORDS[COMP_CWORD]}\n"
     << "  if [ \"$COMP_CWORD\" -eq 1 ]; then\n"
     << "    COMPREPLY=($(compgen -W \"" << shellWords(names) << " --help --version\" -- \"$cur\"))\n"
     << "    return\n"
     << "  fi\n"
     << "  local opts\n"
     << "  case ${COMP_WORDS[1]} in\n";
  for (const Subcommand& s : subcommands()) os << "    " << s.name << ") opts=\"" << shellWords(s.optionNames()) << "\" ;;\n";
  os << "    help) COMPREPLY=($(compgen -W \"" << shellWords(names) << "\" -- \"$cur\")); return ;;\n"
     << "    *) return ;;\n"
     << "  esac\n"
     << "  if [[ $cur == -* ]]; then\n"
     << "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
     << "  else\n"
     << "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
     << "  fi\n"
     << "}\n"
     << "complete -o filenames -F _knotbench knotbench\n";
  return os.str();
}

std::string zshCompletion() {
  std::ostringstream os;
  os << "#compdef knotbench\n# zsh completion for knotbench (generated from its help: knotbench-docgen zsh)\n\n"
     << "_knotbench() {\n"
     << "  local -a commands\n"
     << "  commands=(\n";
  os << "    'help:print the help of a command'\n";
  for (const Subcommand& s : subcommands()) os << "    '" << s.name << ":" << zshText(s.summary) << "'\n";
  os << "  )\n"
     << "  if (( CURRENT == 2 )); then\n"
     << "    _describe command commands\n"
     << "    return\n"
     << "  fi\n"
     << "  case $words[2] in\n";
  for (const Subcommand& s : subcommands()) {
    os << "    " << s.name << ")\n      _arguments";
    for (const auto* list : {&s.options, &commonOptions()})
      for (const OptionHelp& o : *list)
        for (const std::string& n : o.nameList())
          os << " \\\n        '*" << n << (o.takesValue() ? "=" : "") << "[" << zshText(o.text) << "]"
             << (o.takesValue() ? ":" + zshText(o.arg) + ":_files" : "") << "'";
    os << " \\\n        '*:file:_files'\n      ;;\n";
  }
  os << "    help) _describe command commands ;;\n"
     << "  esac\n"
     << "}\n\n"
     << "_knotbench \"$@\"\n";
  return os.str();
}

std::string commandTable() {
  std::ostringstream os;
  os << "| command | options | what it does |\n| --- | --- | --- |\n";
  for (const Subcommand& s : subcommands()) {
    std::string opts;
    for (const OptionHelp& o : s.options) opts += (opts.empty() ? "" : ", ") + ("`" + optionLabel(o) + "`");
    os << "| `" << s.name << "` | " << cell(opts) << " | " << cell(s.summary) << " |\n";
  }
  std::string common;
  for (const OptionHelp& o : commonOptions()) common += (common.empty() ? "" : ", ") + ("`" + optionLabel(o) + "`");
  os << "| every command | " << cell(common) << " | " << cell("the options every command takes") << " |\n";
  return os.str();
}

}  // namespace knot::app
