#include "app/cli/cli.hpp"

namespace knot::app {

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> list = {
      {"info", "describe a knot: code, crossings, knot units, invariants (Jones, Alexander, signature) and its name",
       "usage: knotbench info KNOT [--cut N] [--table FILE [--column NAME]] [--jones=auto|force|skip]\n"
       "                      [--invariants=auto|force|skip] [--json]\n"
       "\n"
       "Prints the normalised open-string code, the crossing count k, the knot units,\n"
       "the closed code, the invariants of the closure (the Jones polynomial, the Alexander\n"
       "polynomial and determinant, the signature) and which knot it is (see 'identify').\n"
       "KNOT is a name (the 249 prime knots to 10 crossings, catalog names such as overhand,\n"
       "m3_1 for a mirror image, 3_1#4_1 for a connected sum), a name in --table, or a code:\n"
       "paper, O/U, signed, DT or PD (docs/notation.md); @FILE reads it from a file, - from\n"
       "standard input. A Gauss or DT code fixes the Jones polynomial and the signature only\n"
       "up to mirror image; a PD code or a name fixes them exactly.\n"
       "  --cut N        for closed codes (DT, signed, PD, names): cut before pass N (default 0)\n"
       "  --table FILE   also look KNOT up, and compare it, in a CSV/TSV knot table in KnotInfo's style\n"
       "  --column NAME  the table's code column (default: pd_notation, gauss_notation, dt_notation)\n"
       "  --jones M      auto (default): computed if its estimated work is within the budget (about\n"
       "                 a second), else skipped, saying so; force: whatever it costs; skip: never\n"
       "  --invariants M the same for the Alexander polynomial and the signature\n"
       "  --json         machine-readable output (docs/json.md)\n",
       cmdInfo},
      {"identify", "name a knot from its code: simplify, compute invariants, look them up in the table",
       "usage: knotbench identify KNOT [--cut N] [--table FILE [--column NAME]] [--jones=auto|force|skip]\n"
       "                          [--invariants=auto|force|skip] [--json]\n"
       "\n"
       "Simplifies the closure of KNOT by Reidemeister moves (kinks, bigons, and III moves that\n"
       "lead to more), splits it into its diagram factors and names each from its diagram or\n"
       "its invariants (Jones, Alexander, determinant, signature), against the built-in table\n"
       "of the 249 prime knots to 10 crossings (KnotInfo) and --table. Says unknot for a code\n"
       "that simplifies to no crossings; lists the candidates when the invariants do not tell\n"
       "them apart; says whether the knot is the table's chirality, its mirror image (named\n"
       "m3_1), or undetermined: a Gauss or DT code fixes no handedness, a PD code does. A\n"
       "composite knot is named as a sum (3_1#4_1), and each knot unit of the code on its own.\n"
       "The code given is not changed: simplification is for naming only (docs/notation.md).\n"
       "KNOT as for info: a name, a code, @FILE or - (standard input).\n"
       "  --cut N, --table FILE, --column NAME, --jones M, --invariants M   as for info\n"
       "  --json         machine-readable output (docs/json.md)\n",
       cmdIdentify},
      {"motion", "plan and certify a tying motion (fold-sliding, fold-fixed, weave, untangle), export it as JSON",
       "usage: knotbench motion KNOT [--motion fold-sliding|fold-fixed|weave|untangle] [--layout balanced|paper|compact|minimal]\n"
       "                        [--cut N] [--table FILE [--column NAME]] [--fps F] [-o motion.json] [--json]\n"
       "\n"
       "Plans the motion from a straight string to the certified lift (folding, paper §4),\n"
       "to the aligned configuration (weaving, §5), or from it to a straight string\n"
       "(untangling, §6), certifies it (continuous collision check, constant length, the\n"
       "final knot in exact arithmetic) and reports links, fingers and re-grasps beside the\n"
       "paper's bounds. -o writes every frame (docs/json.md); --json also lists every try of the\n"
       "planner (layout, ALIGN result, what it changed: flattened, spread, spread around the\n"
       "failing pair, rope). Where a try's certificate fails the planner changes the target\n"
       "there and tries again; a motion it cannot find is exit 2, naming the reason and the\n"
       "last try's failure (frame, segments, phase). --json also names the knot the final\n"
       "frame ties (final_knot), read from that frame's projection with its crossing signs.\n"
       "KNOT is a name, a code, @FILE or - (standard input), as for info.\n"
       "  --layout M   the target's layout: balanced (the default of every command), paper\n"
       "               (Algorithms 1-3, the paper's figures), compact (within 2k - 1 segments,\n"
       "               readable) or minimal (k <= 10: fewer segments still); without it, a motion\n"
       "               that does not certify on the balanced layout is planned on the paper's,\n"
       "               and fold-fixed keeps the fewest links of minimal, compact, balanced, paper\n"
       "  --cut N      for closed codes: cut before pass N (default 0)\n"
       "  --table FILE also look KNOT up in a CSV/TSV knot table in KnotInfo's style\n"
       "  --fps F      the certificate's frame rate (default 30; at most 1000)\n",
       cmdMotion},
      {"list", "list the built-in knots: the 249 prime knots to 10 crossings and the catalog's names",
       "usage: knotbench list [--crossings N] [--table FILE [--column NAME]] [--json]\n\n"
       "Lists the built-in table of the prime knots to 10 crossings (KnotInfo's names, with the\n"
       "catalog's descriptions and aliases), then the catalog's other entries (the paper's codes,\n"
       "the granny and square knots); with --table, the table's knots.\n"
       "  --crossings N  only the knots of N crossings\n",
       cmdList},
      {"analyze", "certified layout, Theorem 11 lift and the grasp/fold bounds of a knot (paper §3)",
       "usage: knotbench analyze KNOT [--layout balanced|paper|compact|minimal] [--cut N] [--table FILE [--column NAME]] [--json]\n"
       "\n"
       "Decides whether the open code has a diagram with both ends outside (exit 2,\n"
       "'no planar diagram: ...', if not), lays it out with straight segments, certifies the\n"
       "layout in exact arithmetic, lifts it to 3D (Theorem 11, certified too) and prints the\n"
       "quality figures and the paper's bounds beside what the layout uses. A failed\n"
       "certificate is a bug: exit 3. KNOT is a name, a code, @FILE or - (standard input).\n"
       "  --layout M  balanced (default), paper (Algorithms 1-3 and Lemma 9), compact (within\n"
       "              2k - 1 segments, readable) or minimal (k <= 10: fewer segments still)\n"
       "  --cut N     for closed codes (DT, signed, catalog): cut before pass N (default 0)\n"
       "  --table FILE  also look KNOT up in a CSV/TSV knot table in KnotInfo's style\n"
       "  --json      machine-readable output (docs/json.md)\n",
       cmdAnalyze},
      {"weave", "weaving sequences, warp and weft, re-grasps m and the best cut (paper §5, Algorithm 4)",
       "usage: knotbench weave KNOT [--cut N] [--table FILE [--column NAME]] [--layout balanced|paper|compact|minimal] [--plain]\n"
       "                       [--json]\n"
       "\n"
       "Runs Algorithm 4 (WEAVE) from the right and the left end of the open code and\n"
       "prints the weaving sequences (labels in removal order), the weft and warp crossings,\n"
       "m (re-grasps), the Lemma 20 warp check, the Lemma 16 verification and the counts of\n"
       "Lemma 18 and Theorem 19. For closed codes (DT, signed, catalog) it also finds the\n"
       "best cut. Then it aligns the first weaving sequence of the better end on one\n"
       "straight line in a certified layout (Algorithm 5). docs/weaving.md explains all.\n"
       "KNOT is a name, a code, @FILE or - (standard input), as for info.\n"
       "  --cut N      for closed codes: cut before pass N (default 0)\n"
       "  --table FILE also look KNOT up in a CSV/TSV knot table in KnotInfo's style\n"
       "  --layout M   the layout ALIGN starts from: balanced (default), paper, compact or minimal\n"
       "  --plain      ALIGN's plain result, as the tying motions use it (default: relaxed\n"
       "               for reading)\n"
       "  --json       machine-readable output (docs/json.md)\n",
       cmdWeave},
      {"animate", "render an animation of a knot (camera orbits, or a certified tying motion) to MP4, GIF, WebM or PNG frames",
       "usage: knotbench animate KNOT --motion orbit -o out.mp4 [-o more.gif ...] [--frames N|A-B]\n"
       "                         [--fps F] [--duration S] [--size WxH] [--progress=auto|bar|json|none]\n"
       "\n"
       "Renders the knot's certified lift (paper §3) while the camera moves, or ties the\n"
       "knot from a straight string with a motion certified before any frame is drawn\n"
       "(paper §4-§6), sampling t = n / fps, and encodes in process. Outputs: .mp4 (H.264,\n"
       "even sizes), .gif, .webm (VP9) or a PNG template such as 'frames/%04d.png';\n"
       "written atomically. KNOT is a name, a code, @FILE or - (standard input).\n"
       "  --motion M        camera: orbit (default), elevation, zoom, keys, still;\n"
       "                    tying: fold-sliding, fold-fixed, weave, untangle (docs/motions.md)\n"
       "  --frames N|A-B    N frames, or only frames A..B of the whole animation (split renders)\n"
       "  --fps F           frames per second (default 30)\n"
       "  --duration S      seconds (default 4, or the motion's own length)\n"
       "  --hold S          tying: seconds the final state stays (default 1);\n"
       "                    --angle DEG turns the camera while it ties (default 0);\n"
       "                    --motion-json m.json writes the certified motion (docs/json.md);\n"
       "                    --framing follow (default: each frame shows the whole string)\n"
       "                    or stage (one camera on the knot; the straight string runs out)\n"
       "  --easing E        linear (default), ease-in, ease-out, ease-in-out\n"
       "  --loop, --no-loop whether the last frame leads back to the first (full orbits loop)\n"
       "  --angle DEG       orbit: degrees to turn (default 360)\n"
       "  --elevation-to D  orbit: rise or sink to this elevation;  --zoom F  orbit: zoom by F\n"
       "  --from D --to D   elevation: the sweep (default 10 to 80)\n"
       "  --factor F        zoom: distance factor (default 0.5 = twice as close)\n"
       "  --key T:AZ:EL[:DIST]  keys: a camera key (repeat); --interpolation smooth|linear\n"
       "  --caption T:TEXT  a named keyframe at T seconds, drawn as a caption (repeat)\n"
       "  --no-captions     do not draw captions\n"
       "  --size WxH        image size (default 1280x720; each side at most 8192)\n"
       "  --azimuth DEG --elevation DEG  the starting camera direction (default -60, 35)\n"
       "  --samples N       MSAA samples (default 4)   --background COLOUR (#rrggbb, a name, ...)\n"
       "  --layout balanced|paper|compact|minimal (default balanced)   --cut N   --table FILE   --smooth\n"
       "  --spheres   --no-fingers   --no-grid   --axes   --ortho   --height-scale S\n"
       "  --crf N           H.264 quality (default 18)\n"
       "  --progress MODE   auto: a bar if stderr is a terminal; json: one JSON line per frame\n"
       "Ctrl-C stops between frames and leaves no partial video. Exit 0 ok, 2 usage, 3 runtime.\n"
       "See docs/animation.md.\n",
       cmdAnimate},
      {"render", "render a knot's diagram and lift to a PNG (off-screen, OSMesa)",
       "usage: knotbench render KNOT -o OUT.png [--view diagram|lift|both|top] [--size WxH]\n"
       "                        [--layout balanced|paper|compact|minimal] [--cut N] [--table FILE] [options]\n"
       "\n"
       "Lays the knot out (certified), lifts it (Theorem 11) and draws it off screen with\n"
       "4x MSAA (docs/rendering.md). The PNG is written atomically. KNOT is a name, a code,\n"
       "@FILE or - (standard input), as for info.\n"
       "  --view V         lift (default), diagram, both (side by side) or top (lift from above,\n"
       "                   diagram beneath)\n"
       "  --size WxH       image size (default 1280x720; each side at most 8192)\n"
       "  --layout M       balanced (default), paper, compact or minimal (docs/diagrams.md)\n"
       "  --cut N          for closed codes: cut before pass N (default 0)\n"
       "  --table FILE     also look KNOT up in a CSV/TSV knot table (--column NAME: its column)\n"
       "  --background C   colour: #rrggbb, #rrggbbaa, rrggbb or a name (default white)\n"
       "  --label-size PX  crossing label height in pixels (default 18)\n"
       "  --smooth         smoothed rope (smooth lift) instead of sharp bends\n"
       "  --spheres        plain spheres instead of fingertips; --no-fingers for none\n"
       "  --cells          letter the interior cells (paper §2.2); --exterior highlights the\n"
       "                   exterior crossings and knot paths; --gradient colours the diagram\n"
       "                   along the string; --no-labels drops the crossing numbers\n"
       "  --azimuth D, --elevation D, --ortho   the lift camera (default -60, 35, perspective)\n"
       "  --height-scale S scale the lift's heights for display (default: shrink so the lift\n"
       "                   is at most 35 % as tall as it is wide; 1 = true heights)\n"
       "  --no-grid, --axes, --samples N (MSAA samples: 1, 2, 4 (default), 8 or 16)\n"
       "Exit 3 if no GL context can be created (the message says why).\n",
       cmdRender},
      {"export", "export a knot as SVG (diagram) or OBJ/GLB/STL/PLY (rope and fingers)",
       "usage: knotbench export KNOT -o FILE.{svg,obj,glb,stl,ply,json} [--layout balanced|paper|compact|minimal] [--cut N]\n"
       "                        [--table FILE] [options]\n"
       "\n"
       "SVG: the diagram with gaps at under-crossings and crossing numbers, for teaching\n"
       "documents (--size WxH, default 1280x720; --cells, --exterior, --gradient,\n"
       "--no-labels, --label-size, --background as for render). Meshes (through assimp): the\n"
       "rope tube and a fingertip at each grasp vertex, in world units at true heights\n"
       "(--height-scale S to change them), for Blender and 3D printing (--smooth, --spheres,\n"
       "--no-fingers). STL and PLY hold one merged mesh. JSON: the analysis (docs/json.md).\n"
       "KNOT is a name, a code, @FILE or - (standard input), as for info.\n",
       cmdExport},
      {"join", "join the MP4/WebM parts of a split animation render without re-encoding",
       "usage: knotbench join PART... -o OUT.mp4\n"
       "\n"
       "Copies the packets of each part, in the order given, into one file (libavformat's\n"
       "concat demuxer; no re-encoding). The parts must share codec, size and frame rate,\n"
       "as the parts of one 'knotbench animate --frames A-B' job do. Written atomically.\n"
       "See docs/animation.md, \"Splitting a long render\".\n",
       cmdJoin},
      {"encode", "encode a PNG frame sequence (e.g. the PNG parts of a split render) as MP4, GIF or WebM",
       "usage: knotbench encode 'frames/%04d.png' -o OUT.mp4|.gif|.webm [--fps F] [--frames A-B]\n"
       "\n"
       "Reads the frames of the template in order (all present frames, or A..B; a missing\n"
       "frame is an error) and encodes them in process, as 'animate' would (docs/animation.md).\n"
       "  --fps F        frames per second (default 30)\n"
       "  --frames A-B   only these frames\n",
       cmdEncode},
      {"run", "run a .kb script: render, export, print and check golden frames",
       "usage: knotbench run SCRIPT|- [--out DIR] [--set NAME=VALUE]... [--update-goldens[=none|missing|all]]\n"
       "                     [--golden-dir DIR] [--junit FILE.xml]\n"
       "\n"
       "Runs a script of the command language (docs/language.md); '-' reads it from stdin.\n"
       "Stops at the first error. Every file is written atomically.\n"
       "  --out DIR              relative output paths resolve in DIR (default: the current folder)\n"
       "  --set NAME=VALUE       defines $NAME; the script's own 'set NAME' does not change it\n"
       "  --update-goldens[=none|missing|all]\n"
       "                         none (default, and in CI): goldens are only read; missing: write\n"
       "                         goldens that do not exist; all (also a bare --update-goldens): also\n"
       "                         rewrite goldens that differ. Written only if the script completes.\n"
       "  --golden-dir DIR       relative golden paths resolve in DIR (default: the script's folder)\n"
       "  --junit FILE           a JUnit XML report of the script's checks (docs/cli.md)\n"
       "Exit codes: 0 ok, 1 a golden frame did not match, 2 script or usage error, 3 render or\n"
       "runtime error (docs/cli.md).\n",
       cmdRun},
      {"test", "run a suite of .kb scripts as golden-frame tests: parallel, JUnit and HTML reports, shards",
       "usage: knotbench test [PATH...] [-j N] [--junit FILE.xml] [--report FILE.html] [--shard i/n]\n"
       "                      [--update-goldens[=missing|all|none]] [--golden-dir DIR] [--out DIR]\n"
       "                      [--set NAME=VALUE]... [--durations REPORT.xml] [--config FILE]\n"
       "       knotbench test --merge-reports REPORT.xml|DIR... [--junit FILE.xml] [--report FILE.html]\n"
       "\n"
       "Runs every .kb script under the files and folders given (default: the 'scripts' of the\n"
       "knotbench.conf found in this folder or above, else tests/scripts/), each in a 'knotbench\n"
       "run' of its own, several at a time. Every 'expect' is a test case. Prints one line per\n"
       "failure and then 'N passed, N failed' (', N skipped', ', N errors'). docs/cli.md.\n"
       "  -j N                 scripts at a time (default: the number of cores)\n"
       "  --junit FILE         a JUnit XML report: a testsuite per script, a testcase per check\n"
       "  --report FILE        a self-contained HTML report: expected, actual and diff of each\n"
       "                       failure, a slider and blink toggle, the tolerance, the command to accept\n"
       "  --shard i/n          run only shard i of n (a deterministic partition of the scripts, by\n"
       "                       count, or by the durations of --durations REPORT.xml)\n"
       "  --merge-reports      combine the JUnit reports of the shards (and print their summary)\n"
       "  --update-goldens[=M] missing: write goldens that do not exist; all (alone means all):\n"
       "                       also rewrite those that differ; never from a script that failed\n"
       "  --golden-dir DIR     relative golden paths resolve in DIR (default: each script's folder)\n"
       "  --out DIR            each script writes in DIR/NAME/ (default: test-results)\n"
       "  --config FILE        the suite's config (default: knotbench.conf here or above)\n"
       "Exit codes: 0 all passed, 1 a check failed, 2 a script or usage error, 3 a runtime error.\n",
       cmdTest},
      {"check", "parse and validate a .kb script without rendering",
       "usage: knotbench check SCRIPT|- [--set NAME=VALUE]...\n"
       "\n"
       "Checks every command of a script (names, options, values, knot codes, includes) as\n"
       "'run' would, without computing layouts or writing files, and reports every error.\n"
       "Exit codes: 0 ok, 2 errors found.\n",
       cmdCheck},
      {"repl", "an interactive session of the command language, with a live preview image",
       "usage: knotbench repl [--out DIR] [--preview FILE.png] [--no-preview] [--set NAME=VALUE]...\n"
       "\n"
       "Reads commands one entry at a time (a '{' block continues over lines). After each\n"
       "command that changes the scene the preview image is rendered again; its path is\n"
       "printed at the start (default: knotbench-preview.png in the --out folder). An error\n"
       "is reported and the session goes on. 'help [COMMAND]' lists commands, 'quit' ends.\n"
       "On a terminal, line editing and history (~/.knotbench_history) come from readline.\n",
       cmdRepl},
      {"compare", "compare two PNG images with the layered golden-frame tolerance",
       "usage: knotbench compare ACTUAL.png EXPECTED.png [--tolerance exact|strict|default] [--channel N]\n"
       "                         [--max-pixels N] [--max-ratio R] [--diff DIFF.png]\n"
       "\n"
       "Compares in layers: identical pixels pass; images of different sizes fail; a pixel\n"
       "differs only if a channel moves by more than --channel levels; at most --max-pixels\n"
       "pixels and at most --max-ratio of all pixels may differ (docs/cli.md).\n"
       "  --tolerance P    preset: exact (0, 0, 0), strict (1, 0, 0), default (3, 400, 0.001)\n"
       "  --channel N      per-channel delta ignored (overrides the preset)\n"
       "  --max-pixels N   differing pixels allowed\n"
       "  --max-ratio R    share of differing pixels allowed, 0..1\n"
       "  --diff FILE      write the diff image: the expected image in grey, differences in red\n"
       "Prints the metric and the thresholds. Exit codes: 0 match, 1 mismatch, 2 unreadable\n"
       "image or usage error.\n",
       cmdCompare},
  };
  return list;
}

}  // namespace knot::app
