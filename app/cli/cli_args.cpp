#include "app/cli/cli_args.hpp"

#include <algorithm>
#include <iostream>

#include "app/exec/values.hpp"
#include "core/base/file.hpp"

namespace knot::app {

std::optional<std::string> readKnotOptions(ArgList& args, KnotArgs& knot) {
  if (auto c = args.value("--cut")) {
    auto cut = parseInteger(*c, 0, 1000000);
    if (!cut) return "--cut takes a pass index (0, 1, ...), not '" + *c + "'";
    knot.spec.cut = static_cast<std::size_t>(*cut);
  }
  knot.table = args.value("--table");
  knot.column = args.value("--column");
  if (knot.column && !knot.table) return std::string("--column needs --table FILE");
  return std::nullopt;
}

std::optional<std::string> readKnotPositional(ArgList& args, KnotArgs& knot, const std::string& command) {
  auto pos = args.positionals();
  if (!args.error().empty()) return args.error();
  if (pos.size() != 1) return "takes one KNOT (see 'knotbench " + command + " --help')";
  knot.spec.text = pos[0];
  if (pos[0] == "-" || (pos[0].size() > 1 && pos[0][0] == '@')) {
    // Read whole with the scripts' bound (kMaxScriptBytes): a folder, an unreadable file or
    // one past the limit is an input error naming it.
    const bool stdinText = pos[0] == "-";
    const std::string path = stdinText ? "/dev/stdin" : pos[0].substr(1);
    auto text = core::readBoundedFile(path, kMaxScriptBytes);
    if (!text) return (stdinText ? "standard input: " : "the knot file: ") + text.error().message;
    knot.source = stdinText ? "standard input" : path;
    // Trailing blanks and newlines are dropped; leading ones are kept, so that the offsets
    // of errors count from the file's first byte.
    const std::string& raw = text.value();
    const std::size_t last = raw.find_last_not_of(" \t\r\n");
    if (last == std::string::npos) return "the knot in " + *knot.source + " is empty";
    knot.spec.text = raw.substr(0, last + 1);
  }
  return std::nullopt;
}

std::optional<std::string> readInvariantOptions(ArgList& args, core::InvariantOptions& options) {
  for (auto [name, mode] : {std::pair<const char*, core::InvariantMode*>{"--jones", &options.jones},
                            std::pair<const char*, core::InvariantMode*>{"--invariants", &options.exact}}) {
    if (auto v = args.value(name)) {
      auto m = core::invariantModeFromName(*v);
      if (!m) return std::string(name) + " takes auto, force or skip, not '" + shown(*v) + "'";
      *mode = *m;
    }
  }
  return std::nullopt;
}

int reportKnotError(const core::Error& e, const KnotArgs& knot) {
  const std::string& text = knot.spec.text;
  const bool aboutText = e.offset && *e.offset <= text.size() &&
                         (e.subject == core::ErrorSubject::Code || e.subject == core::ErrorSubject::UnknownToken);
  // On the command line: its column, and an excerpt around it (core::describe).
  if (!aboutText || !knot.source) return reportError(e, text);
  // From a file or standard input: SOURCE:LINE:COLUMN, and the line around it.
  const std::size_t at = *e.offset;
  std::size_t lineStart = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
  lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
  std::size_t lineEnd = text.find('\n', at);
  if (lineEnd == std::string::npos) lineEnd = text.size();
  if (lineEnd > at && text[lineEnd - 1] == '\r') --lineEnd;  // a CRLF line end
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + lineStart, '\n'));
  const std::size_t column = at - lineStart + 1;
  std::cerr << "knotbench: error: " << core::printable(*knot.source) << ':' << line << ':' << column << ": "
            << core::printable(e.message) << '\n'
            << core::caretExcerpt(std::string_view(text).substr(lineStart, lineEnd - lineStart), at - lineStart, e.length)
            << '\n';
  return exitCodeFor(e);
}

std::optional<NamedKnot> readNamedKnot(ArgList& args, const std::string& command, KnotArgs& knot, int& exitCode) {
  core::InvariantOptions invariants;
  std::optional<std::string> err = readKnotOptions(args, knot);
  if (!err) err = readInvariantOptions(args, invariants);
  if (!err) err = readKnotPositional(args, knot, command);
  if (err) {
    exitCode = reportUsage(command + ": " + *err);
    return std::nullopt;
  }
  invariants.jonesProgress = terminalJonesProgress();
  auto named = nameKnotArgs(knot, invariants);
  if (!named) {
    exitCode = reportKnotError(named.error(), knot);
    return std::nullopt;
  }
  return std::move(named).value();
}

std::optional<std::string> readLayoutOption(ArgList& args, LayoutArgs& layout) {
  if (auto l = args.value("--layout")) {
    auto m = core::layoutMethodFromName(*l);
    if (!m) return "unknown layout '" + *l + "' (balanced, paper, compact or minimal)";
    layout.layout.method = *m;
  }
  return std::nullopt;
}

void readLiftOption(ArgList& args, core::LiftSpec& lift) {
  if (args.flag("--smooth")) lift.kind = core::LiftKind::Smooth;
}

std::optional<std::string> readSceneOptions(ArgList& args, render::SceneSpec& scene, bool withView) {
  using render::ScenePart;
  if (withView)
    if (auto v = args.value("--view")) {
      auto view = render::parseView(*v);
      if (!view) return view.error().message;
      scene.view = *view;
    }
  if (auto s = args.value("--size")) {
    auto size = parseImageSize(*s);
    if (!size) return "--size: " + size.error().message;
    scene.width = size->width;
    scene.height = size->height;
  }
  if (auto s = args.value("--samples")) {
    const auto n = parseInteger(*s, 0, 16);
    if (!n || !checkSamples(*n)) return "--samples takes 0 or 1 (none), 2, 4, 8 or 16, not '" + *s + "'";
    scene.samples = checkSamples(*n).value();
  }
  if (auto b = args.value("--background")) {
    auto c = parseColour(*b);
    if (!c) return "--background takes a colour: #rrggbb, #rrggbbaa, rrggbb or a name such as white, not '" + *b + "'";
    scene.style.background = *c;
  }
  if (args.flag("--spheres")) scene.style.fingerShape = render::FingerShape::Sphere;
  if (args.flag("--no-fingers")) scene.parts[ScenePart::Fingers] = false;
  if (args.flag("--no-grid")) scene.parts[ScenePart::Grid] = false;
  if (args.flag("--axes")) scene.parts[ScenePart::Axes] = true;
  if (args.flag("--cells")) scene.parts[ScenePart::Cells] = true;
  if (args.flag("--exterior")) scene.parts[ScenePart::Exterior] = true;
  if (args.flag("--gradient")) scene.style.gradient = true;
  if (args.flag("--no-labels")) scene.parts[ScenePart::Labels] = false;
  if (args.flag("--ortho")) scene.camera.projection = render::Projection::Orthographic;
  if (auto a = args.value("--azimuth")) {
    auto v = parseNumber(*a);
    if (!v) return "--azimuth takes degrees, not '" + *a + "'";
    scene.camera.azimuth = *v;
  }
  if (auto e = args.value("--elevation")) {
    auto v = parseNumber(*e);
    if (!v || *v < -90 || *v > 90) return "--elevation takes degrees between -90 and 90, not '" + *e + "'";
    scene.camera.elevation = *v;
  }
  if (auto h = args.value("--height-scale")) {
    auto v = parseNumber(*h);
    if (!v || *v <= 0) return "--height-scale takes a positive factor (1 = true heights), not '" + *h + "'";
    scene.style.heightScale = *v;
  }
  if (auto l = args.value("--label-size")) {
    auto v = parseNumber(*l);
    if (!v || !checkLabelSize(*v))
      return "--label-size takes a glyph height in pixels, 0 < PX <= " + std::to_string(int(kMaxLabelPixels)) + ", not '" +
             shown(*l) + "'";
    scene.style.labelSize = *v;
  }
  return std::nullopt;
}

std::vector<std::string> readOutputs(ArgList& args) {
  std::vector<std::string> out = args.values("-o");
  for (const std::string& o : args.values("--output")) out.push_back(o);
  return out;
}

}  // namespace knot::app
