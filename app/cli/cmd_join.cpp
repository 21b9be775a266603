// knotbench join: joins the MP4/WebM parts of a split render by stream copy.
#include <iostream>

#include "app/cli/cli.hpp"
#include "app/exec/verbosity.hpp"
#include "render/video_join.hpp"
#include "core/base/plural.hpp"
#include "render/output_file.hpp"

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
  noteStream() << "wrote " << render::outputName(*out) << " (" << core::counted(*n, "frame") << " from "
               << core::counted(static_cast<long long>(parts.size()), "part") << ")\n";
  return kExitOk;
}

}  // namespace knot::app
