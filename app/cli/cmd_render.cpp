// `knotbench render` and `knotbench export`: a knot to a PNG, an SVG or a mesh file
// (docs/rendering.md), through the same Session calls as the script commands `render`
// and `export`.
#include <iostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_args.hpp"
#include "app/exec/session.hpp"
#include "app/exec/values.hpp"
#include "app/exec/verbosity.hpp"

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

// The scene options that a format of `export` does not use: giving one is an error,
// not ignored. No export has a camera or pixels; an SVG is the diagram alone; a mesh or
// the JSON analysis has no diagram drawing.
std::optional<std::string> unusedByExport(const ArgList& args, ExportFormat format) {
  static const std::vector<std::string> camera = {"--samples", "--shadows", "--no-shadows", "--outline", "--no-outline",
                                                  "--azimuth", "--elevation", "--ortho", "--no-grid", "--axes", "--title"};
  static const std::vector<std::string> drawing = {"--size", "--cells", "--exterior", "--gradient", "--no-labels",
                                                   "--label-size", "--background", "--stroke-width"};
  static const std::vector<std::string> rope = {"--spheres", "--no-fingers", "--height-scale"};
  const bool svg = format == ExportFormat::Svg, json = format == ExportFormat::Json;
  std::vector<const std::vector<std::string>*> unused = {&camera};
  if (svg) unused.push_back(&rope);
  else unused.push_back(&drawing);
  if (json) unused.push_back(&rope);
  const std::string what = svg ? "an SVG (the diagram)" : json ? "the JSON analysis" : "a mesh";
  for (const auto* list : unused)
    for (const std::string& o : *list)
      if (args.given(o)) return "export: " + o + " does not apply to " + what;
  if (svg && args.given("--smooth")) return "export: --smooth does not apply to an SVG (the diagram)";
  return std::nullopt;
}

}  // namespace

int cmdRender(ArgList& args) {
  Session s;
  std::string output;
  if (int rc = readShared(args, s, output, true, "render"); rc >= 0) return rc;
  auto wrote = s.writeImage(output);
  if (!wrote) return reportKnotError(wrote.error(), s.knotArgs());
  noteStream() << wrote->summary << '\n';
  return kExitOk;
}

int cmdExport(ArgList& args) {
  Session s;
  std::string output;
  const std::optional<std::string> formatName = args.value("--format");
  if (int rc = readShared(args, s, output, false, "export"); rc >= 0) return rc;
  ExportArgs e;
  e.path = output;
  // The format: the file name's suffix, or --format for standard output (-o -).
  std::optional<ExportFormat> format;
  if (output == "-") {
    if (!formatName) return reportUsage("export: -o - needs --format svg|obj|glb|stl|ply|json");
    format = exportFormatFromName(*formatName);
    if (!format || *format == ExportFormat::Motion)
      return reportUsage("export: --format takes svg, obj, glb, stl, ply or json, not '" + shown(*formatName) + "'");
  } else {
    if (formatName) return reportUsage("export: --format applies to -o - only; the name '" + shown(output) + "' tells the format");
    format = exportFormatOfPath(output);
    if (!format) return reportUsage("export: '" + output + "': unknown format (use .svg, .obj, .glb, .stl, .ply or .json)");
  }
  if (auto unused = unusedByExport(args, *format)) return reportUsage(*unused);
  e.format = *format;
  auto wrote = s.exportFile(e);
  if (!wrote) return reportKnotError(wrote.error(), s.knotArgs());
  noteStream() << wrote->summary << '\n';
  return kExitOk;
}

}  // namespace knot::app
