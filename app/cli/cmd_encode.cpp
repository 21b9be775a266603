// knotbench encode: a PNG frame sequence (the PNG parts of a split render) into a video.
#include <iostream>

#include "app/cli/cli.hpp"
#include "render/frame_sequence.hpp"

namespace knot::app {

int cmdEncode(ArgList& args) {
  auto out = args.value("-o");
  if (!out) out = args.value("--output");
  auto fpsText = args.value("--fps");
  auto framesText = args.value("--frames");
  std::vector<std::string> pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (!out) return reportUsage("encode needs -o OUT.mp4|.gif|.webm (see 'knotbench encode --help')");
  if (pos.size() != 1) return reportUsage("encode needs one frame template, e.g. 'frames/%04d.png'");
  render::VideoOptions options;
  if (fpsText) {
    try {
      std::size_t used = 0;
      options.fps = std::stod(*fpsText, &used);
      if (used != fpsText->size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      return reportUsage("--fps '" + *fpsText + "' is not a number");
    }
  }
  std::optional<core::FrameRange> range;
  if (framesText) {
    auto r = core::parseFrameRange(*framesText);
    if (!r) return reportError(r.error());
    range = *r;
  }
  auto n = render::encodeSequence(pos[0], range, *out, options);
  if (!n) return reportError(n.error());
  std::cout << "wrote " << *out << " (" << *n << " frames, " << options.fps << " fps)\n";
  return kExitOk;
}

}  // namespace knot::app
