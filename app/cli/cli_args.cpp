#include "app/cli/cli_args.hpp"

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
  return std::nullopt;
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
    scene.sizeGiven = true;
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
  if (args.flag("--shadows")) scene.style.shadows = true;
  if (args.flag("--no-shadows")) scene.style.shadows = false;
  if (args.flag("--outline")) scene.style.outline = true;
  if (args.flag("--no-outline")) scene.style.outline = false;
  if (auto t = args.value("--title")) {
    if (auto ok = checkTitle(*t); !ok) return "--title: " + ok.error().message;
    scene.title = *t;
  }
  if (auto w = args.value("--stroke-width")) {
    auto v = parseNumber(*w);
    if (!v) return "--stroke-width takes a positive width in diagram units, not '" + shown(*w) + "'";
    auto ok = checkStrokeWidth(*v);
    if (!ok) return "--stroke-width: " + ok.error().message;
    scene.style.stroke = *v;
  }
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
