// `knotbench render` and `knotbench export`: a knot to a PNG, an SVG or a mesh file
// (docs/rendering.md), through the same Session calls as the script commands `render`
// and `export`.
#include <iostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_args.hpp"
#include "app/exec/session.hpp"

namespace knot::app {

namespace {

// Reads the knot, layout, lift and scene of render and export into the session, and
// the one output file. Returns an exit code, or -1 when the command can go on.
int readShared(ArgList& args, Session& s, std::string& output, bool withView, const std::string& command) {
  KnotArgs knot;
  LayoutArgs layout;
  core::LiftSpec lift;
  std::optional<std::string> err = readKnotOptions(args, knot);
  if (!err) err = readLayoutOption(args, layout);
  readLiftOption(args, lift);
  if (!err) err = readSceneOptions(args, s.scene(), withView);
  const std::vector<std::string> outputs = readOutputs(args);
  if (!err) err = readKnotPositional(args, knot, command);
  if (!err && outputs.empty()) err = "needs an output file: -o FILE";
  if (!err && outputs.size() > 1) err = "writes one file: give -o once";
  if (err) return reportUsage(command + ": " + *err);
  output = outputs.front();
  s.setLayout(layout);
  s.setLift(lift);
  if (auto ok = s.setKnot(knot); !ok) return reportKnotError(ok.error(), knot);
  return -1;
}

}  // namespace

int cmdRender(ArgList& args) {
  Session s;
  std::string output;
  if (int rc = readShared(args, s, output, true, "render"); rc >= 0) return rc;
  auto wrote = s.writeImage(output);
  if (!wrote) return reportKnotError(wrote.error(), s.knotArgs());
  std::cout << wrote->summary << '\n';
  return kExitOk;
}

int cmdExport(ArgList& args) {
  Session s;
  std::string output;
  if (int rc = readShared(args, s, output, false, "export"); rc >= 0) return rc;
  ExportArgs e;
  e.path = output;
  const auto format = exportFormatOfPath(output);
  if (!format) return reportUsage("export: '" + output + "': unknown format (use .svg, .obj, .glb, .stl, .ply or .json)");
  e.format = *format;
  auto wrote = s.exportFile(e);
  if (!wrote) return reportKnotError(wrote.error(), s.knotArgs());
  std::cout << wrote->summary << '\n';
  return kExitOk;
}

}  // namespace knot::app
