// knotbench encode: a PNG frame sequence (the PNG parts of a split render) into a video.
#include <iostream>

#include "app/cli/cli.hpp"
#include "app/exec/verbosity.hpp"
#include "app/exec/values.hpp"
#include "render/frame_sequence.hpp"
#include "core/base/plural.hpp"
#include "render/output_file.hpp"

namespace knot::app {

int cmdEncode(ArgList& args) {
  auto out = args.value("-o");
  if (!out) out = args.value("--output");
  auto fpsText = args.value("--fps");
  auto framesText = args.value("--frames");
  auto preset = args.value("--preset");
  std::vector<std::string> pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (!out) return reportUsage("encode needs -o OUT.mp4|.gif|.webm (see 'knotbench encode --help')");
  if (pos.size() != 1) return reportUsage("encode needs one frame template, e.g. 'frames/%04d.png'");
  render::VideoOptions options;
  if (fpsText) {
    const auto fps = parseNumber(*fpsText);
    if (!fps || !checkFps(*fps)) return reportUsage("encode: --fps takes frames per second (0 < F <= 1000), not '" + shown(*fpsText) + "'");
    options.fps = *fps;
  }
  if (preset) options.h264Preset = *preset;  // checked when the MP4 is opened
  std::optional<core::FrameRange> range;
  if (framesText) {
    auto r = core::parseFrameRange(*framesText);
    if (!r) return reportError(r.error());
    range = *r;
  }
  auto n = render::encodeSequence(pos[0], range, *out, options);
  if (!n) return reportError(n.error());
  noteStream() << "wrote " << render::outputName(*out) << " (" << core::counted(*n, "frame") << ", " << options.fps << " fps)\n";
  return kExitOk;
}

}  // namespace knot::app
