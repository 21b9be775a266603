#pragma once
// The typed arguments of the commands both front ends run. A script command and a CLI
// subcommand decode into the same structs (app/lang/commands.hpp from a ParamDict,
// app/cli/cli_args.hpp from argv) and hand them to the same Session (session.hpp).

#include <optional>
#include <string>
#include <vector>

#include "app/exec/motions.hpp"
#include "app/exec/progress.hpp"
#include "core/pipeline/build_spec.hpp"
#include "render/construction_scene.hpp"
#include "render/video_writer.hpp"

namespace knot::app {

// knot NAME|CODE [cut=N] [table=FILE] [column=NAME]: which knot.
struct KnotArgs {
  core::KnotSpec spec;                // text, notation and cut; the table is loaded from `table`
  std::optional<std::string> table;   // a CSV/TSV table in KnotInfo's style, looked up first
  std::optional<std::string> column;  // the table's code column (default: its first code column)
  // Where spec.text was read from, when not from the command line itself: a file's name
  // (KNOT given as @FILE) or "standard input" (KNOT given as -).
  std::optional<std::string> source;
  // The cut was given (--cut, cut=): then it must apply, so the knot may not be an open
  // code typed as one (paper or O/U notation), which is cut already.
  bool cutGiven = false;
};

// layout balanced|paper|compact|minimal|aligned [...]: how the diagram is laid out.
struct LayoutArgs {
  core::LayoutSpec layout;                       // the method and its options
  std::optional<core::AlignSpec> align;          // layout aligned: ALIGN on top of the layout
  std::optional<render::ConstructionStep> step;  // layout paper step=…: draw that step
};

// The name a layout is reported by: "balanced", "paper", "compact", "minimal", or
// "aligned" (on top of one).
std::string layoutName(const LayoutArgs& l);

// What `export` writes.
enum class ExportFormat { Svg, Obj, Glb, Stl, Ply, Json, Motion };

// export [svg|obj|glb|stl|ply|json] "FILE", export motion KIND "FILE" [fps=F].
struct ExportArgs {
  ExportFormat format = ExportFormat::Svg;
  std::string path;
  core::MotionSpec motion;  // export motion: the motion and its certificate's frame rate
};

// The export format of a file name's extension (svg, obj, glb, stl, ply, json), if any.
std::optional<ExportFormat> exportFormatOfPath(const std::string& path);
// The formats' names, for messages: "svg", "obj", "glb", "stl", "ply", "json".
const std::vector<std::string>& exportFormatNames();
std::optional<ExportFormat> exportFormatFromName(const std::string& name);

// The values `print` and `expect` know.
enum class Query {
  Name, Code, Closed, Crossings, Units, Layout, Segments, Vertices, Fingers, Bounds, Used, Quality, Certified,
  Exterior, Lift, View, Size, Camera, Aligned,
};
const std::vector<std::string>& queryNames();
std::optional<Query> queryFromName(const std::string& name);
// False for the queries about settings (view, size, camera), which need no knot.
bool queryNeedsKnot(Query q);

// animate MOTION OUT... / knotbench animate KNOT --motion M -o OUT...
struct AnimateArgs {
  AnimateOptions options;                 // motion, timeline, parameters, camera keys, keyframes
  std::vector<std::string> outputs;       // .mp4, .gif, .webm or a PNG template frames/%04d.png
  std::optional<std::string> motionJson;  // a tying motion: also write it as JSON (docs/json.md)
  bool captions = true;                   // draw the active keyframe's caption
  ProgressMode progress = ProgressMode::Auto;
  int crf = 18;                           // H.264 quality
  // What the output "-" (standard output) holds: MP4 (fragmented), GIF or WebM.
  render::VideoKind standardOutputKind = render::VideoKind::Mp4;
  std::string preset;                     // x264 preset (empty: render::VideoOptions' default)
  bool overlapEncoding = true;            // AnimationJob::overlapEncoding (false: the sequential path)
  int renderThreads = 0;                  // AnimationJob::renderThreads, 1 or 2 (0: KNOT_RENDER_THREADS, else 2 on two cores)
};

}  // namespace knot::app
