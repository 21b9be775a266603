// knotbench-docgen: writes the documents made from knotbench's help (app/cli/help_docs.hpp)
// to standard output, or to FILE: `knotbench-docgen man|bash|zsh|table [FILE]`. Run by the
// build to make
// the man page and the completions that `cmake --install` installs, and by a test that
// checks docs/cli.md's table.
#include <fstream>
#include <iostream>
#include <string>

#include "app/cli/help_docs.hpp"

int main(int argc, char** argv) {
  const std::string what = argc >= 2 ? argv[1] : "";
  std::string text;
  if (what == "man") text = knot::app::manPage();
  else if (what == "bash") text = knot::app::bashCompletion();
  else if (what == "zsh") text = knot::app::zshCompletion();
  else if (what == "table") text = knot::app::commandTable();
  if (text.empty() || argc > 3) {
    std::cerr << "usage: knotbench-docgen man|bash|zsh|table [FILE]\n";
    return 2;
  }
  if (argc == 2) return std::cout << text << std::flush ? 0 : 3;
  std::ofstream out(argv[2], std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    std::cerr << "knotbench-docgen: cannot write " << argv[2] << '\n';
    return 3;
  }
  return 0;
}
