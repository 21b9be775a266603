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
      {"weave", "weaving sequences, warp and weft, re-grasps m and the best cut (paper §5, Algorithm 4)",
       "usage: knotbench weave KNOT [--cut N] [--json]\n"
       "\n"
       "Runs Algorithm 4 (WEAVE) from the right and the left end of the open code and\n"
       "prints the weaving sequences (labels in removal order), the weft and warp crossings,\n"
       "m (re-grasps), the Lemma 20 warp check, the Lemma 16 verification and the counts of\n"
       "Lemma 18 and Theorem 19. For closed codes (DT, signed, catalog) it also finds the\n"
       "best cut. docs/weaving.md explains the reading of the algorithm.\n"
       "  --cut N   for closed codes: cut before pass N (default 0)\n"
       "  --json    machine-readable output (docs/json.md)\n",
       cmdWeave},
      {"join", "join the MP4/WebM parts of a split animation render without re-encoding",
       "usage: knotbench join PART... -o OUT.mp4\n"
       "\n"
       "Copies the packets of each part, in the order given, into one file (libavformat's\n"
       "concat demuxer; no re-encoding). The parts must share codec, size and frame rate,\n"
       "as the parts of one 'knotbench animate --frames A-B' job do. Written atomically.\n"
       "See docs/animation.md, \"Splitting a long render\".\n",
       cmdJoin},
  };
  return list;
}

}  // namespace knot::app
