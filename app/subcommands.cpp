#include "app/cli.hpp"

namespace knot::app {

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> list = {
      {"info", "describe a knot: normalised code, crossings, knot units, closed code, Jones polynomial",
       "usage: knotbench info KNOT [--cut N] [--json]\n"
       "\n"
       "Prints the normalised open-string code, the crossing count k, the knot units,\n"
       "the closed code and the Jones polynomial of the closure.\n"
       "  --cut N   for closed codes (DT, signed, catalog): cut before pass N (default 0)\n"
       "  --json    machine-readable output (docs/json.md)\n",
       cmdInfo},
      {"list", "list the built-in knot catalog",
       "usage: knotbench list [--json]\n\nLists every catalog name, its aliases and its code.\n", cmdList},
  };
  return list;
}

}  // namespace knot::app
