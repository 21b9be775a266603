#pragma once
// Documents made from the subcommands' help (app/cli/subcommands.cpp), so that none can
// drift from `--help`: the man page, the bash and zsh completions and docs/cli.md's table
// of every command with its options. Written by knotbench-docgen at build time
// (app/docgen.cpp) and installed with the binary.

#include <string>
#include <vector>

namespace knot::app {

// knotbench(1) in man(7) markup: every command, its usage, text and options.
std::string manPage();
// A bash completion script: commands, then each command's options.
std::string bashCompletion();
// A zsh completion script (#compdef knotbench), each option with its text.
std::string zshCompletion();
// The Markdown table of docs/cli.md: a row per command, its options and what it does.
std::string commandTable();

// The environment variables knotbench reads, for the man page's ENVIRONMENT section and
// docs/cli.md's "Environment" (help_docs_test checks that both name every one).
struct EnvironmentVariable {
  std::string name;
  std::string text;
};
const std::vector<EnvironmentVariable>& environmentVariables();

}  // namespace knot::app
