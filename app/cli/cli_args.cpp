#include "app/cli/cli_args.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/exec/values.hpp"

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
    std::ostringstream text;
    if (pos[0] == "-") {
      text << std::cin.rdbuf();
      knot.source = "standard input";
    } else {
      const std::string path = pos[0].substr(1);
      std::ifstream in(path, std::ios::binary);
      if (!in) return "cannot read the knot file '" + path + "': " + std::strerror(errno);
      text << in.rdbuf();
      knot.source = path;
    }
    // Trailing blanks and newlines are dropped; leading ones are kept, so that the offsets
    // of errors count from the file's first byte.
    const std::string raw = text.str();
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
      if (!m) return std::string(name) + " takes auto, force or skip, not '" + *v + "'";
      *mode = *m;
    }
  }
  return std::nullopt;
}

int reportKnotError(const core::Error& e, const KnotArgs& knot) {
  const std::string& text = knot.spec.text;
  const bool aboutText = e.offset && *e.offset <= text.size() &&
                         (e.subject == core::ErrorSubject::Code || e.subject == core::ErrorSubject::UnknownToken);
  if (!aboutText || (!knot.source && text.size() <= 200)) return reportError(e, text);
  // Line and column of the offset, and the line around it.
  const std::size_t at = *e.offset;
  std::size_t lineStart = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
  lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
  std::size_t lineEnd = text.find('\n', at);
  if (lineEnd == std::string::npos) lineEnd = text.size();
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + lineStart, '\n'));
  const std::size_t column = at - lineStart + 1;
  const std::size_t from = at - lineStart > 60 ? at - 60 : lineStart;
  const std::size_t to = std::min(lineEnd, at + std::max<std::size_t>(e.length, 1) + 60);
  const std::string before = from > lineStart ? "..." : "", after = to < lineEnd ? "..." : "";
  // From a file: FILE:LINE:COLUMN; a long code on the command line: its column, as describe() says.
  const std::string where = knot.source ? *knot.source + ":" + std::to_string(line) + ":" + std::to_string(column)
                                        : "column " + std::to_string(at + 1);
  std::cerr << "knotbench: error: " << where << ": " << e.message << "\n  " << before << text.substr(from, to - from) << after << "\n  "
            << std::string(before.size() + (at - from), ' ') << '^'
            << (e.length > 1 ? std::string(e.length - 1, '~') : std::string()) << '\n';
  return exitCodeFor(e);
}

std::optional<std::string> readLayoutOption(ArgList& args, LayoutArgs& layout) {
  if (auto l = args.value("--layout")) {
    auto m = core::layoutMethodFromName(*l);
    if (!m) return "unknown layout '" + *l + "' (balanced or paper)";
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
    if (!v || *v <= 0) return "--label-size takes a positive glyph height in pixels, not '" + *l + "'";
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
