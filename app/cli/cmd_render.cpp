// `knotbench render` and `knotbench export`: the one-shot path from a knot to a PNG, an
// SVG or a mesh file (docs/rendering.md). The script language exposes the same controls.
#include <iostream>
#include <sstream>

#include "app/exec/analyze_report.hpp"
#include "app/cli/cli.hpp"
#include "core/codes/catalog.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/lift.hpp"
#include "render/mesh_export.hpp"
#include "render/renderer.hpp"
#include "render/svg_export.hpp"
#include "render/views.hpp"

namespace knot::app {

namespace {

// Parses "WxH" (each 1 … 16384).
bool parseSize(const std::string& s, int& w, int& h) {
  const auto x = s.find_first_of("xX");
  if (x == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    w = std::stoi(s.substr(0, x), &a);
    h = std::stoi(s.substr(x + 1), &b);
    if (a != x || b != s.size() - x - 1) return false;
  } catch (...) {
    return false;
  }
  return w >= 1 && h >= 1 && w <= 16384 && h <= 16384;
}

// Parses "RRGGBB" or "#RRGGBB".
bool parseColor(std::string s, render::Color& c) {
  if (!s.empty() && s[0] == '#') s.erase(0, 1);
  if (s.size() != 6 || s.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) return false;
  c = render::Color::hex(static_cast<unsigned>(std::stoul(s, nullptr, 16)));
  return true;
}

bool parseNumber(const std::string& s, double& v) {
  try {
    std::size_t n = 0;
    v = std::stod(s, &n);
    return n == s.size();
  } catch (...) {
    return false;
  }
}

// Options shared by render and export.
struct KnotArgs {
  std::string knot, output, layout = "balanced";
  std::size_t cut = 0;
  bool smooth = false;
  render::ViewOptions view;
};

// Reads the shared options; returns an error message, empty if fine.
std::string readShared(ArgList& args, KnotArgs& k) {
  if (auto o = args.value("-o")) k.output = *o;
  if (auto o = args.value("--output")) k.output = *o;
  if (auto l = args.value("--layout")) k.layout = *l;
  if (auto c = args.value("--cut")) {
    double v = 0;
    if (!parseNumber(*c, v) || v < 0 || v != static_cast<long>(v)) return "--cut takes a pass index (0, 1, ...)";
    k.cut = static_cast<std::size_t>(v);
  }
  if (auto s = args.value("--size"))
    if (!parseSize(*s, k.view.width, k.view.height)) return "--size takes WxH, e.g. 1280x720 (1 … 16384 each)";
  if (auto b = args.value("--background"))
    if (!parseColor(*b, k.view.background)) return "--background takes a colour RRGGBB, e.g. ffffff";
  k.smooth = args.flag("--smooth");
  k.view.smoothRope = k.smooth;
  if (args.flag("--spheres")) k.view.fingerShape = render::FingerShape::Sphere;
  if (args.flag("--no-fingers")) k.view.fingers = false;
  if (args.flag("--no-grid")) k.view.grid = false;
  if (args.flag("--axes")) k.view.axes = true;
  if (args.flag("--cells")) k.view.diagramStyle.cellLabels = true;
  if (args.flag("--exterior")) k.view.diagramStyle.highlightExterior = true;
  if (args.flag("--gradient")) k.view.diagramStyle.gradient = true;
  if (args.flag("--no-labels")) k.view.diagramStyle.crossingLabels = false;
  if (args.flag("--ortho")) k.view.projection = render::Projection::Orthographic;
  if (auto a = args.value("--azimuth"))
    if (!parseNumber(*a, k.view.azimuthDeg)) return "--azimuth takes degrees";
  if (auto e = args.value("--elevation"))
    if (!parseNumber(*e, k.view.elevationDeg) || k.view.elevationDeg < -90 || k.view.elevationDeg > 90)
      return "--elevation takes degrees between -90 and 90";
  if (auto h = args.value("--height-scale"))
    if (!parseNumber(*h, k.view.heightScale) || k.view.heightScale <= 0)
      return "--height-scale takes a positive factor (1 = true heights)";
  if (auto s = args.value("--samples")) {
    double v = 0;
    if (!parseNumber(*s, v) || v < 1 || v > 16 || v != static_cast<int>(v)) return "--samples takes 1 … 16";
    k.view.samples = static_cast<int>(v);
  }
  auto pos = args.positionals();
  if (!args.error().empty()) return args.error();
  if (pos.size() != 1) return "takes one KNOT";
  k.knot = pos[0];
  if (k.output.empty()) return "needs an output file: -o FILE";
  return {};
}

// The certified diagram and lift of the knot, as the paper builds them (§3).
struct Built {
  core::Diagram diagram;
  core::Lift lift;
};

core::Result<Built> build(const KnotArgs& k, const core::GaussCode& code) {
  auto layout = layoutByMethod(code, k.layout);
  if (!layout) return layout.error();
  // Nothing uncertified is ever drawn.
  auto diagram = core::certifyDiagram(code, layout->vertices, layout->method);
  if (!diagram) return diagram.error();
  auto lift = k.smooth ? core::liftSmooth(*diagram) : core::liftPolygonal(*diagram);
  if (!lift) return lift.error();
  return Built{std::move(diagram).value(), std::move(lift).value()};
}

}  // namespace

int cmdRender(ArgList& args) {
  KnotArgs k;
  std::string view = "both";
  if (auto v = args.value("--view")) view = *v;
  if (const std::string err = readShared(args, k); !err.empty()) return reportUsage("render: " + err);
  auto v = render::parseView(view);
  if (!v) return reportError(v.error());
  auto backend = render::backendFromEnvironment();
  if (!backend) return reportError(backend.error());
  auto knot = core::resolveKnot(k.knot, k.cut);
  if (!knot) return reportError(knot.error(), k.knot);
  auto renderer = render::Renderer::create(*backend);
  if (!renderer) return reportError(renderer.error());
  auto built = build(k, knot->code.open);
  if (!built) return reportError(built.error(), k.knot);
  auto image = render::renderView(**renderer, *v, built->diagram, &built->lift, k.view);
  if (!image) return reportError(image.error());
  if (auto ok = render::writePng(*image, k.output); !ok) return reportError(ok.error());
  std::cout << "wrote " << k.output << " (" << image->width << "x" << image->height << ", view "
            << render::viewName(*v) << ", " << built->diagram.method << " layout, "
            << built->diagram.code.crossingCount() << " crossings)\n";
  return kExitOk;
}

int cmdExport(ArgList& args) {
  KnotArgs k;
  k.view.width = k.view.height = 800;
  k.view.heightScale = 1;  // meshes keep the lift's true heights unless asked
  if (const std::string err = readShared(args, k); !err.empty()) return reportUsage("export: " + err);
  const auto dot = k.output.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : k.output.substr(dot + 1);
  const bool svg = ext == "svg" || ext == "SVG";
  std::optional<render::MeshFormat> format;
  if (!svg) {
    auto f = render::meshFormatFromPath(k.output);
    if (!f) return reportUsage("export: '" + k.output + "': unknown format (use .svg, .obj, .glb, .stl or .ply)");
    format = *f;
  }
  auto knot = core::resolveKnot(k.knot, k.cut);
  if (!knot) return reportError(knot.error(), k.knot);
  auto built = build(k, knot->code.open);
  if (!built) return reportError(built.error(), k.knot);
  if (svg) {
    render::SvgOptions so;
    so.width = k.view.width;
    so.height = k.view.height;
    so.background = k.view.background;
    if (auto ok = render::writeDiagramSvg(built->diagram, k.view.diagramStyle, k.output, so); !ok)
      return reportError(ok.error());
    std::cout << "wrote " << k.output << " (SVG diagram, " << built->diagram.code.crossingCount() << " crossings)\n";
    return kExitOk;
  }
  const render::Scene scene = render::liftScene(built->lift, k.view);
  auto stats = render::exportMeshes(scene, k.output, *format);
  if (!stats) return reportError(stats.error());
  std::cout << "wrote " << k.output << " (" << stats->meshes << " mesh" << (stats->meshes == 1 ? "" : "es") << ", "
            << stats->vertices << " vertices, " << stats->faces << " triangles)\n";
  return kExitOk;
}

}  // namespace knot::app
