// The subcommands and their help: one source for `--help`, `knotbench help CMD`, the
// check of unknown options, the man page, the shell completions and docs/cli.md's table
// (app/cli/help_docs.cpp).
#include "app/cli/cli.hpp"

namespace knot::app {

namespace {

// Options several commands share, with one text each.
OptionHelp cutOption() { return {"--cut", "N", "for closed codes (DT, signed, PD, names): cut before pass N (default 0)"}; }
OptionHelp tableOption() {
  return {"--table", "FILE", "also look KNOT up, and compare it, in a CSV/TSV knot table in KnotInfo's style"};
}
OptionHelp columnOption() {
  return {"--column", "NAME", "the table's code column (default: pd_notation, gauss_notation, dt_notation)"};
}
OptionHelp layoutOption(const std::string& text) { return {"--layout", "M", text}; }
OptionHelp jsonOption() { return {"--json", "", "machine-readable output on standard output (docs/json.md)"}; }
OptionHelp jonesOption() {
  return {"--jones", "M",
          "auto (default): computed if its estimated work is within the budget (about\n"
          "a second), else skipped, saying so; force: whatever it costs; skip: never"};
}
OptionHelp invariantsOption() { return {"--invariants", "M", "the same for the Alexander polynomial and the signature"}; }
OptionHelp smoothOption() { return {"--smooth", "", "smoothed rope (the smooth lift) instead of sharp bends"}; }
OptionHelp setOption() { return {"--set", "NAME=VALUE", "defines $NAME; the script's own 'set NAME' does not change it (repeat)"}; }

const std::string kLayoutText =
    "balanced (default), paper (Algorithms 1-3 and Lemma 9), compact (within\n"
    "2k - 1 segments, readable) or minimal (k <= 10: fewer segments still)";

// What an image shows: render, export and animate (readSceneOptions).
std::vector<OptionHelp> sceneOptions(bool withView) {
  std::vector<OptionHelp> o;
  if (withView)
    o.push_back({"--view", "V", "lift (default), diagram, both (side by side) or top (lift from above,\ndiagram beneath)"});
  o.insert(o.end(), {
      {"--size", "WxH", "image size (default 1280x720; each side at most 8192)"},
      {"--samples", "N", "MSAA samples: 0 or 1 (none), 2, 4 (default), 8 or 16"},
      {"--background", "C", "colour: #rrggbb, #rrggbbaa, rrggbb or a name (default white)"},
      {"--spheres", "", "plain spheres instead of fingertips"},
      {"--no-fingers", "", "draw no fingers"},
      {"--no-grid", "", "draw no ground grid"},
      {"--axes", "", "draw the axes"},
      {"--cells", "", "letter the interior cells (paper §2.2)"},
      {"--exterior", "", "highlight the exterior crossings and knot paths"},
      {"--gradient", "", "colour the diagram along the string"},
      {"--no-labels", "", "drop the crossing numbers"},
      {"--ortho", "", "orthographic lift camera (default: perspective)"},
      {"--azimuth", "D", "the lift camera's azimuth in degrees (default -60)"},
      {"--elevation", "D", "the lift camera's elevation in degrees, -90 to 90 (default 35; tying motions 20)"},
      {"--height-scale", "S", "scale the lift's heights for display (default: shrink so the lift\n"
                              "is at most 35 % as tall as it is wide; 1 = true heights)"},
      {"--label-size", "PX", "crossing label height in pixels (default 18)"},
      {"--stroke-width", "W", "diagram stroke width in diagram units (default 1.4 % of its size)"},
      {"--title", "TEXT", "a title in a band at the top of the image"},
      {"--shadows", "", "shadows on the ground and contact darkening (default: on for tying\n"
                        "motions, off otherwise)"},
      {"--no-shadows", "", "no shadows or contact darkening"},
      {"--outline", "", "a dark line along the rope's silhouette, for print"},
      {"--no-outline", "", "no outline"},
  });
  return o;
}

std::vector<OptionHelp> joined(std::vector<OptionHelp> a, const std::vector<OptionHelp>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

const std::vector<OptionHelp>& commonOptions() {
  static const std::vector<OptionHelp> list = {
      {"-q, --quiet", "", "print only errors and the data asked for (no 'wrote', no progress bar)"},
      {"-v, --verbose", "", "also report the command's time and exit status on standard error"},
      {"-h, --help", "", "print this help"},
  };
  return list;
}

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> list = {
      {"info", "describe a knot: code, crossings, knot units, invariants (Jones, Alexander, signature) and its name",
       "info KNOT [--cut N] [--table FILE [--column NAME]] [--jones=auto|force|skip]\n"
       "          [--invariants=auto|force|skip] [--json]",
       "Prints the normalised open-string code, the crossing count k, the knot units,\n"
       "the closed code, the invariants of the closure (the Jones polynomial, the Alexander\n"
       "polynomial and determinant, the signature) and which knot it is (see 'identify').\n"
       "KNOT is a name (the 249 prime knots to 10 crossings, catalog names such as overhand,\n"
       "m3_1 for a mirror image, 3_1#4_1 for a connected sum), a name in --table, or a code:\n"
       "paper, O/U, signed, DT or PD (docs/notation.md); @FILE reads it from a file, - from\n"
       "standard input. A Gauss or DT code fixes the Jones polynomial and the signature only\n"
       "up to mirror image; a PD code or a name fixes them exactly. A code with no planar\n"
       "diagram is described as far as it can be, and the exit code is 2.",
       {cutOption(), tableOption(), columnOption(), jonesOption(), invariantsOption(), jsonOption()},
       "",
       cmdInfo},
      {"identify", "name a knot from its code: simplify, compute invariants, look them up in the table",
       "identify KNOT [--cut N] [--table FILE [--column NAME]] [--jones=auto|force|skip]\n"
       "              [--invariants=auto|force|skip] [--json]",
       "Simplifies the closure of KNOT by Reidemeister moves (kinks, bigons, and III moves that\n"
       "lead to more), splits it into its diagram factors and names each from its diagram or\n"
       "its invariants (Jones, Alexander, determinant, signature), against the built-in table\n"
       "of the 249 prime knots to 10 crossings (KnotInfo) and --table. Says unknot for a code\n"
       "that simplifies to no crossings; lists the candidates when the invariants do not tell\n"
       "them apart; says whether the knot is the table's chirality, its mirror image (named\n"
       "m3_1), or undetermined: a Gauss or DT code fixes no handedness, a PD code does. A\n"
       "composite knot is named as a sum (3_1#4_1), and each knot unit of the code on its own.\n"
       "The code given is not changed: simplification is for naming only (docs/notation.md).\n"
       "KNOT as for info: a name, a code, @FILE or - (standard input).",
       {cutOption(), tableOption(), columnOption(), jonesOption(), invariantsOption(), jsonOption()},
       "",
       cmdIdentify},
      {"motion", "plan and certify a tying motion (fold-sliding, fold-fixed, weave, untangle), export it as JSON",
       "motion KNOT [--motion fold-sliding|fold-fixed|weave|untangle] [--layout balanced|paper|compact|minimal]\n"
       "            [--cut N] [--table FILE [--column NAME]] [--fps F] [-o motion.json] [--json]",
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
       "KNOT is a name, a code, @FILE or - (standard input), as for info.",
       {{"--motion", "M", "fold-sliding (default), fold-fixed, weave or untangle (docs/motions.md)"},
        layoutOption("the target's layout: balanced (the default of every command), paper\n"
                     "(Algorithms 1-3, the paper's figures), compact (within 2k - 1 segments,\n"
                     "readable) or minimal (k <= 10: fewer segments still); without it, a motion\n"
                     "that does not certify on the balanced layout is planned on the paper's,\n"
                     "and fold-fixed keeps the fewest links of minimal, compact, balanced, paper"),
        cutOption(), tableOption(), columnOption(),
        {"--fps", "F", "the certificate's frame rate (default 30; at most 1000)"},
        {"-o, --output", "FILE", "write every frame of the motion as JSON (- for standard output)"},
        jsonOption()},
       "",
       cmdMotion},
      {"list", "list the built-in knots: the 249 prime knots to 10 crossings and the catalog's names",
       "list [--crossings N] [--table FILE [--column NAME]] [--json]",
       "Lists the built-in table of the prime knots to 10 crossings (KnotInfo's names, with the\n"
       "catalog's descriptions and aliases), then the catalog's other entries (the paper's codes,\n"
       "the granny and square knots), a line each: the name and its description (with its\n"
       "aliases). With --table, the table's knots: name, crossings and code. --json also gives\n"
       "each knot's code.",
       {{"--crossings", "N", "only the knots of N crossings"}, {"--table", "FILE", "list the knots of this CSV/TSV table"},
        columnOption(), jsonOption()},
       "",
       cmdList},
      {"analyze", "certified layout, Theorem 11 lift and the grasp/fold bounds of a knot (paper §3)",
       "analyze KNOT [--layout balanced|paper|compact|minimal] [--cut N] [--table FILE [--column NAME]] [--json]",
       "Decides whether the open code has a diagram with both ends outside (exit 2,\n"
       "'no planar diagram: ...', if not), lays it out with straight segments, certifies the\n"
       "layout in exact arithmetic, lifts it to 3D (Theorem 11, certified too) and prints the\n"
       "quality figures and the paper's bounds beside what the layout uses. A failed\n"
       "certificate is a bug: exit 3. KNOT is a name, a code, @FILE or - (standard input).",
       {layoutOption(kLayoutText), cutOption(), tableOption(), columnOption(), jsonOption()},
       "",
       cmdAnalyze},
      {"weave", "weaving sequences, warp and weft, re-grasps m and the best cut (paper §5, Algorithm 4)",
       "weave KNOT [--cut N] [--table FILE [--column NAME]] [--layout balanced|paper|compact|minimal] [--plain]\n"
       "           [--json]",
       "Runs Algorithm 4 (WEAVE) from the right and the left end of the open code and\n"
       "prints the weaving sequences (labels in removal order), the weft and warp crossings,\n"
       "m (re-grasps), the Lemma 20 warp check, the Lemma 16 verification and the counts of\n"
       "Lemma 18 and Theorem 19. For closed codes (DT, signed, catalog) it also finds the\n"
       "best cut; --cut applies to closed codes only. Then it aligns the first weaving\n"
       "sequence of the better end on one straight line in a certified layout (Algorithm 5).\n"
       "Sequences and passes are numbered from 1, crossings by their labels, in the text and\n"
       "in the JSON alike. docs/weaving.md explains all. KNOT is a name, a code, @FILE or -\n"
       "(standard input), as for info.",
       {cutOption(), tableOption(), columnOption(),
        layoutOption("the layout ALIGN starts from: balanced (default), paper, compact or minimal"),
        {"--plain", "", "ALIGN's plain result, as the tying motions use it (default: relaxed\nfor reading)"},
        jsonOption()},
       "",
       cmdWeave},
      {"animate", "render an animation of a knot (camera orbits, or a certified tying motion) to MP4, GIF, WebM or PNG frames",
       "animate KNOT --motion orbit -o out.mp4 [-o more.gif ...] [--frames N|A-B]\n"
       "             [--fps F] [--duration S] [--size WxH] [--progress=auto|bar|json|none]",
       "Renders the knot's certified lift (paper §3) while the camera moves, or ties the\n"
       "knot from a straight string with a motion certified before any frame is drawn\n"
       "(paper §4-§6), sampling t = n / fps, and encodes in process. Outputs: .mp4 (H.264,\n"
       "even sizes), .gif, .webm (VP9) or a PNG template such as 'frames/%04d.png';\n"
       "written atomically, missing folders created. -o - writes the video to standard output\n"
       "(MP4 as fragmented MP4; --format names the container when the name has no suffix).\n"
       "A GIF alone is 640 wide at 15 fps unless --size or --fps is given.\n"
       "KNOT is a name, a code, @FILE or - (standard input).",
       joined({{"-o, --output", "FILE", "an output: .mp4, .gif, .webm, a PNG template, or - (repeat)"},
               {"--format", "F", "the container of -o -: mp4 (default), gif or webm"},
               {"--motion", "M", "camera: orbit (default), elevation, zoom, keys, still;\n"
                                 "tying: fold-sliding, fold-fixed, weave, untangle (docs/motions.md)"},
               {"--frames", "N|A-B", "N frames, or only frames A..B of the whole animation (split renders)"},
               {"--fps", "F", "frames per second (default 30)"},
               {"--duration", "S", "seconds (default 4, or the motion's own length)"},
               {"--easing", "E", "linear (default), ease-in, ease-out, ease-in-out"},
               {"--loop", "", "the last frame leads back to the first (full orbits loop)"},
               {"--no-loop", "", "the last frame does not lead back to the first"},
               {"--angle", "DEG", "degrees the camera turns over the animation: orbit (default 360),\n"
                                  "tying motions (default 0)"},
               {"--elevation-to", "D", "orbit: rise or sink to this elevation"},
               {"--zoom", "F", "orbit: zoom by F"},
               {"--from", "D", "elevation: the sweep's start (default 10)"},
               {"--to", "D", "elevation: the sweep's end (default 80)"},
               {"--factor", "F", "zoom: distance factor (default 0.5 = twice as close)"},
               {"--key", "T:AZ:EL[:DIST]", "keys: a camera key (repeat)"},
               {"--interpolation", "I", "keys: smooth (default) or linear"},
               {"--hold", "S", "tying: seconds the final state stays (default 1)"},
               {"--motion-json", "FILE", "tying: write the certified motion (docs/json.md)"},
               {"--framing", "F", "tying: work (default: each frame keeps the part being tied large),\n"
                                  "follow (each frame shows the whole string) or stage (one camera on\n"
                                  "the knot; the straight string runs out)"},
               {"--closing", "S", "tying: seconds of the closing shot, the knot beside its labelled\n"
                                  "diagram (default 2.5)"},
               {"--no-closing", "", "tying: no closing shot"},
               {"--caption", "T:TEXT", "a named keyframe at T seconds, drawn as a caption (repeat)"},
               {"--no-captions", "", "do not draw captions"},
               {"--crf", "N", "H.264 quality, 0 to 51 (default 18)"},
               {"--preset", "NAME", "x264 preset: ultrafast ... placebo (default superfast; docs/animation.md)"},
               {"--progress", "MODE", "auto (default): a bar if stderr is a terminal and not --quiet; bar;\n"
                                      "json: one JSON line per event on stderr, and no other note; none"},
               layoutOption(kLayoutText), cutOption(), tableOption(), columnOption(), smoothOption()},
              sceneOptions(false)),
       "Ctrl-C stops between frames and leaves no partial video. See docs/animation.md.",
       cmdAnimate},
      {"render", "render a knot's diagram and lift to a PNG (off-screen, OSMesa)",
       "render KNOT -o OUT.png [--view diagram|lift|both|top] [--size WxH]\n"
       "            [--layout balanced|paper|compact|minimal] [--cut N] [--table FILE] [options]",
       "Lays the knot out (certified), lifts it (Theorem 11) and draws it off screen with\n"
       "4x MSAA (docs/rendering.md). The PNG is written atomically, missing folders created;\n"
       "-o - writes it to standard output. KNOT is a name, a code, @FILE or - (standard\n"
       "input), as for info.",
       joined({{"-o, --output", "FILE", "the PNG to write (- for standard output)"}, layoutOption(kLayoutText),
               cutOption(), tableOption(), columnOption(), smoothOption()},
              sceneOptions(true)),
       "Exit 3 if no GL context can be created (the message says why).",
       cmdRender},
      {"export", "export a knot as SVG (diagram) or OBJ/GLB/STL/PLY (rope and fingers)",
       "export KNOT -o FILE.{svg,obj,glb,stl,ply,json} [--layout balanced|paper|compact|minimal] [--cut N]\n"
       "            [--table FILE] [options]",
       "SVG: the diagram with gaps at under-crossings and crossing numbers, for teaching\n"
       "documents (--size, --cells, --exterior, --gradient, --no-labels, --label-size,\n"
       "--background as for render). Meshes (through assimp): the rope tube and a fingertip at\n"
       "each grasp vertex, in world units at true heights (--height-scale S to change them),\n"
       "for Blender and 3D printing (--smooth, --spheres, --no-fingers). STL and PLY hold one\n"
       "merged mesh. JSON: the analysis (docs/json.md). Written atomically, missing folders\n"
       "created; -o - writes to standard output, in the format --format names.\n"
       "KNOT is a name, a code, @FILE or - (standard input), as for info.",
       joined({{"-o, --output", "FILE", "the file to write: .svg, .obj, .glb, .stl, .ply or .json (- for\nstandard output)"},
               {"--format", "F", "the format of -o -: svg, obj, glb, stl, ply or json"},
               layoutOption(kLayoutText), cutOption(), tableOption(), columnOption(), smoothOption()},
              sceneOptions(false)),
       "",
       cmdExport},
      {"join", "join the MP4/WebM parts of a split animation render without re-encoding",
       "join PART... -o OUT.mp4",
       "Copies the packets of each part, in the order given, into one file (libavformat's\n"
       "concat demuxer; no re-encoding). The parts must share codec, size and frame rate,\n"
       "as the parts of one 'knotbench animate --frames A-B' job do. Written atomically.\n"
       "See docs/animation.md, \"Splitting a long render\".",
       {{"-o, --output", "FILE", "the joined video"}},
       "",
       cmdJoin},
      {"encode", "encode a PNG frame sequence (e.g. the PNG parts of a split render) as MP4, GIF or WebM",
       "encode 'frames/%04d.png' -o OUT.mp4|.gif|.webm [--fps F] [--frames A-B]",
       "Reads the frames of the template in order (all present frames, or A..B; a missing\n"
       "frame is an error) and encodes them in process, as 'animate' would (docs/animation.md).",
       {{"-o, --output", "FILE", "the video to write: .mp4, .gif or .webm"},
        {"--fps", "F", "frames per second (default 30)"},
        {"--frames", "A-B", "only these frames"},
        {"--preset", "NAME", "x264 preset of an MP4 (as animate's --preset)"}},
       "",
       cmdEncode},
      {"run", "run a .kb script: render, export, print and check golden frames",
       "run SCRIPT|- [--out DIR] [--set NAME=VALUE]... [--update-goldens[=none|missing|all]]\n"
       "            [--golden-dir DIR] [--junit FILE.xml]",
       "Runs a script of the command language (docs/language.md); '-' reads it from stdin.\n"
       "Stops at the first error. Every file is written atomically, missing folders created,\n"
       "and named on standard error ('wrote FILE').",
       {{"--out", "DIR", "relative output paths resolve in DIR (default: the current folder)"},
        setOption(),
        {"--update-goldens", "[=M]", "none (default, and in CI): goldens are only read; missing: write\n"
                                     "goldens that do not exist; all (also a bare --update-goldens): also\n"
                                     "rewrite goldens that differ. Written only if the script completes."},
        {"--golden-dir", "DIR", "relative golden paths resolve in DIR (default: the script's folder)"},
        {"--junit", "FILE", "a JUnit XML report of the script's checks (docs/cli.md)"}},
       "Exit codes: 0 ok, 1 a golden frame did not match, 2 script or usage error, 3 render or\n"
       "runtime error (docs/cli.md).",
       cmdRun},
      {"test", "run a suite of .kb scripts as golden-frame tests: parallel, JUnit and HTML reports, shards",
       "test [PATH...] [-j N] [--junit FILE.xml] [--report FILE.html] [--shard i/n]\n"
       "             [--update-goldens[=missing|all|none]] [--golden-dir DIR] [--out DIR]\n"
       "             [--set NAME=VALUE]... [--durations REPORT.xml] [--config FILE]\n"
       "       knotbench test --merge-reports REPORT.xml|DIR... [--junit FILE.xml] [--report FILE.html]",
       "Runs every .kb script under the files and folders given (default: the 'scripts' of the\n"
       "knotbench.conf found in this folder or above, else tests/scripts/), each in a 'knotbench\n"
       "run' of its own, several at a time. Every 'expect' is a test case. Prints one line per\n"
       "failure and then 'N passed, N failed' (', N skipped', ', N errors'). docs/cli.md.",
       {{"-j, --jobs", "N", "scripts at a time (default: the number of cores)"},
        {"--junit", "FILE", "a JUnit XML report: a testsuite per script, a testcase per check"},
        {"--report", "FILE", "a self-contained HTML report: expected, actual and diff of each\n"
                             "failure, a slider and blink toggle, the tolerance, the command to accept"},
        {"--shard", "i/n", "run only shard i of n (a deterministic partition of the scripts, by\n"
                           "count, or by the durations of --durations REPORT.xml)"},
        {"--durations", "REPORT", "a JUnit report whose script durations balance the shards"},
        {"--merge-reports", "", "combine the JUnit reports of the shards (and print their summary)"},
        {"--update-goldens", "[=M]", "missing: write goldens that do not exist; all (alone means all):\n"
                                     "also rewrite those that differ; never from a script that failed"},
        {"--golden-dir", "DIR", "relative golden paths resolve in DIR (default: each script's folder)"},
        {"--out", "DIR", "each script writes in DIR/NAME/ (default: test-results)"},
        setOption(),
        {"--config", "FILE", "the suite's config (default: knotbench.conf here or above)"}},
       "Exit codes: 0 all passed, 1 a check failed, 2 a script or usage error, 3 a runtime error.",
       cmdTest},
      {"check", "parse and validate a .kb script without rendering",
       "check SCRIPT|- [--set NAME=VALUE]...",
       "Checks every command of a script (names, options, values, knot codes, includes) as\n"
       "'run' would, without computing layouts or writing files, and reports every error.",
       {setOption()},
       "Exit codes: 0 ok, 2 errors found.",
       cmdCheck},
      {"repl", "an interactive session of the command language, with a live preview image",
       "repl [--out DIR] [--preview FILE.png] [--no-preview] [--set NAME=VALUE]...",
       "Reads commands one entry at a time (a '{' block continues over lines). After each\n"
       "command that changes the scene the preview image is rendered again; its path is\n"
       "printed at the start (default: knotbench-preview.png in the --out folder). An error\n"
       "is reported and the session goes on. 'help [COMMAND]' lists commands, 'quit' ends.\n"
       "On a terminal, line editing and history (~/.knotbench_history) come from readline.\n"
       "When standard input is not a terminal (a pipe, a file) there is no banner, and the\n"
       "exit code is the worst of its commands' (0 ok, 1 golden mismatch, 2, 3).",
       {{"--out", "DIR", "relative output paths resolve in DIR (default: the current folder)"},
        {"--preview", "FILE", "the preview image (default knotbench-preview.png)"},
        {"--no-preview", "", "render no preview image"},
        setOption()},
       "",
       cmdRepl},
      {"compare", "compare two PNG images with the layered golden-frame tolerance",
       "compare ACTUAL.png EXPECTED.png [--tolerance exact|strict|default] [--channel N]\n"
       "                [--max-pixels N] [--max-ratio R] [--diff DIFF.png]",
       "Compares in layers: identical pixels pass; images of different sizes fail; a pixel\n"
       "differs only if a channel moves by more than --channel levels; at most --max-pixels\n"
       "pixels and at most --max-ratio of all pixels may differ (docs/cli.md).\n"
       "Prints the metric and the thresholds.",
       {{"--tolerance", "P", "preset: exact (0, 0, 0), strict (1, 0, 0), default (3, 400, 0.001)"},
        {"--channel", "N", "per-channel delta ignored (overrides the preset)"},
        {"--max-pixels", "N", "differing pixels allowed"},
        {"--max-ratio", "R", "share of differing pixels allowed, 0..1"},
        {"--diff", "FILE", "write the diff image: the expected image in grey, differences in red"}},
       "Exit codes: 0 match, 1 mismatch, 2 unreadable image or usage error.",
       cmdCompare},
  };
  return list;
}

}  // namespace knot::app
