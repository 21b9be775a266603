// knotbench join: joins the MP4/WebM parts of a split render by stream copy.
#include <iostream>

#include "app/cli/cli.hpp"
#include "render/video_join.hpp"

namespace knot::app {

int cmdJoin(ArgList& args) {
  auto out = args.value("-o");
  if (!out) out = args.value("--output");
  std::vector<std::string> parts = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (!out) return reportUsage("join needs -o OUT.mp4 (see 'knotbench join --help')");
  if (parts.empty()) return reportUsage("join needs the parts to join, in order");
  auto n = render::joinVideos(parts, *out);
  if (!n) return reportError(n.error());
  std::cout << "wrote " << *out << " (" << *n << " frames from " << parts.size() << " parts)\n";
  return kExitOk;
}

}  // namespace knot::app
