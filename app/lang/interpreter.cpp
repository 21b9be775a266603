#include "app/lang/interpreter.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/exec/analyze_report.hpp"
#include "app/exec/animate_render.hpp"
#include "app/exec/construction_scene.hpp"
#include "app/exec/interrupt.hpp"
#include "app/exec/tying.hpp"
#include "core/weave/align.hpp"
#include "core/diagram/bounds.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/lift.hpp"
#include "core/motion/motion_plan.hpp"
#include "core/diagram/planar_embedding.hpp"
#include "core/weave/weaving.hpp"
#include "render/diagram_geometry.hpp"
#include "render/mesh_export.hpp"
#include "render/renderer.hpp"
#include "render/svg_export.hpp"
#include "render/tessellate.hpp"

namespace knot::app {

namespace fs = std::filesystem;

Interpreter::Interpreter(InterpreterOptions options) : opt_(std::move(options)) {}

Interpreter::~Interpreter() = default;

std::ostream& Interpreter::out() const { return opt_.out ? *opt_.out : std::cout; }

std::string Interpreter::outputPath(const std::string& path) const {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(opt_.outDir) / p;
  return p.lexically_normal().string();
}

std::string Interpreter::goldenPath(const std::string& path, const SourceLoc& loc) const {
  fs::path p(path);
  if (p.is_relative()) {
    std::string base = opt_.goldenDir;
    if (base.empty()) base = loc.file ? loc.file->dir : ".";
    p = fs::path(base) / p;
  }
  return p.lexically_normal().string();
}

void Interpreter::needKnot(const ParamDict& p) const {
  if (!knot_) throw ScriptError(p.loc(), "'" + p.command() + "' needs a knot first (e.g. knot overhand)");
}

namespace {

std::string fmt(double x, const char* spec = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, x);
  return buf;
}

render::Color colourOf(const Rgba& c) { return {c[0], c[1], c[2], c[3]}; }

// Creates the folders above `path`; throws a runtime error at `loc` if it cannot.
void makeParents(const std::string& path, const SourceLoc& loc) {
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw ScriptError(loc, "cannot create folder '" + parent.string() + "': " + ec.message(), DiagnosticKind::Runtime);
}

// Runs a core writer and turns its error into a located runtime error.
template <class T>
void check(const core::Result<T>& r, const SourceLoc& loc) {
  if (!r) throwCoreError(r.error(), loc);
}

// The node called `name` among the root's children, or nullptr.
render::Node* childNamed(render::Scene& s, const std::string& name) {
  for (render::Node& n : s.root.children)
    if (n.name == name) return &n;
  return nullptr;
}

// Colour of the tip-drag line and its crossings.
const render::Color kDragLineColor = render::Color::hex(0x0f8b8d);

// The radius of the rings round the aligned crossings at `centres`: `ring`, or half the
// distance to the nearest other ring less the tube (of radius `tube`), at least 2 tubes.
double dragRingRadius(const std::vector<Eigen::Vector3d>& centres, double tube, double ring) {
  double r = ring;
  for (std::size_t i = 0; i < centres.size(); ++i)
    for (std::size_t j = i + 1; j < centres.size(); ++j) r = std::min(r, 0.5 * (centres[i] - centres[j]).norm() - 1.5 * tube);
  return std::max(r, 2 * tube);
}

// The aligned crossings' points in the diagram plane.
std::vector<Eigen::Vector3d> alignedCrossingPoints(const core::AlignedDiagram& a) {
  std::vector<Eigen::Vector3d> out;
  for (int label : a.aligned) {
    const Eigen::Vector2d c = a.diagram.passPoint(a.diagram.code.overPosition(label));
    out.emplace_back(c.x(), c.y(), 0);
  }
  return out;
}

// The two ends of the drawn drag line, in the diagram plane: the stretch's line, reaching
// past both of its ends by 0.12 of the diagram's diameter.
std::pair<Eigen::Vector3d, Eigen::Vector3d> dragLineEnds(const core::AlignedDiagram& a) {
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& v : a.diagram.vertices) box.extend(v);
  const Eigen::Vector3d p0(a.line[0].x(), a.line[0].y(), 0), p1(a.line[1].x(), a.line[1].y(), 0);
  const Eigen::Vector3d u = (p1 - p0).normalized();
  const double reach = 0.12 * box.diagonal().norm();
  return {p0 - reach * u, p1 + reach * u};
}

// The line of the tip drag (ALIGN, Algorithm 5): a thin tube of radius `radius` along the
// aligned stretch, reaching past both of its ends, and a ring (a tube too, so it scales
// with the image) round each aligned crossing: flat in the diagram view (flat = true), a
// collar round the rope in 3D. A ring's radius is `ring`, or less where crossings on the
// line are closer, so that neighbouring rings do not touch. Heights are scaled by zScale
// (the lift's display scale) and lifted by zLift (to lie on a flat diagram).
render::Node dragLineNode(const core::AlignedDiagram& a, double zScale, double zLift, double radius, double ring,
                          bool flat) {
  auto place = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(p.x(), p.y(), p.z() * zScale + zLift); };
  const auto [p0, p1] = dragLineEnds(a);
  const Eigen::Vector3d u = (p1 - p0).normalized();
  render::Node group = render::makeNode("dragline", render::GroupNode{});
  render::RopeNode line;
  line.points = {place(p0), place(p1)};
  line.radius = radius;
  line.gradient = false;
  render::Material m;
  m.color = kDragLineColor;
  group.add(render::makeNode("dragline-line", line, m));
  std::vector<Eigen::Vector3d> centres = alignedCrossingPoints(a);
  for (Eigen::Vector3d& c : centres) c = place(c);
  const double r = dragRingRadius(centres, radius, ring);
  // The ring's plane: the diagram's (flat) or across the line (a collar).
  const Eigen::Vector3d e1 = flat ? Eigen::Vector3d(u.x(), u.y(), 0).normalized() : u.unitOrthogonal();
  const Eigen::Vector3d e2 = flat ? Eigen::Vector3d(-e1.y(), e1.x(), 0) : u.cross(e1);
  render::Node rings = render::makeNode("dragline-crossings", render::GroupNode{});
  for (const Eigen::Vector3d& c : centres) {
    render::RopeNode circle;
    for (int k = 0; k <= 32; ++k) {
      const double t = 2 * M_PI * k / 32;
      circle.points.push_back(c + r * (std::cos(t) * e1 + std::sin(t) * e2));
    }
    circle.radius = radius;
    circle.gradient = false;
    circle.smooth = true;
    rings.add(render::makeNode("dragline-ring", circle, m));
  }
  group.add(std::move(rings));
  return group;
}

}  // namespace

KnotState Interpreter::compute(const core::ResolvedKnot& knot, const SourceLoc& loc) const {
  KnotState st;
  st.knot = knot;
  const core::GaussCode& code = knot.code.open;
  core::Result<core::Diagram> diagram = core::Error::internal("no layout");
  const std::string base = layout_.method == "aligned" ? layout_.from : layout_.method;
  if (base == "paper") {
    core::PaperLayoutOptions po;
    po.rerouting = layout_.looseRerouting ? core::PaperRerouting::Loose : core::PaperRerouting::Tight;
    core::PaperLayoutTrace trace;
    diagram = core::layoutPaper(code, po, &trace);
    st.trace = std::move(trace);
  } else {
    core::BalancedOptions bo;
    if (layout_.relax) bo.relaxIterations = static_cast<int>(*layout_.relax);
    if (layout_.removeBends) bo.removeBends = *layout_.removeBends;
    if (layout_.tail) bo.tailLength = *layout_.tail;
    diagram = core::layoutBalanced(code, bo);
  }
  if (!diagram) throwCoreError(diagram.error(), loc);
  st.diagram = std::move(diagram).value();
  if (!st.diagram.certified) throw ScriptError(loc, "the " + base + " layout returned an uncertified diagram", DiagnosticKind::Runtime);
  if (layout_.method == "aligned") {
    // Algorithm 4 from the better end, then ALIGN (Algorithm 5) of the chosen sequence; the
    // aligned diagram comes with its own certified lift (step 5: the weft crossings on a line).
    const core::WeaveResult weave = core::weaveBest(code);
    if (weave.regrasps() == 0) throw ScriptError(layout_.loc, "no weaving sequence to align (m = 0)");
    if (layout_.sequence > weave.regrasps())
      throw ScriptError(layout_.loc, "sequence=" + std::to_string(layout_.sequence) + " but the better end has " +
                                         std::to_string(weave.regrasps()) + " weaving sequence(s)");
    if (lift_.method == "smooth")
      throw ScriptError(lift_.loc, "the aligned layout has its own lift (Algorithm 5, step 5); use 'lift polygonal'");
    core::AlignOptions ao;
    ao.sequence = static_cast<int>(layout_.sequence - 1);
    ao.readable = true;
    auto aligned = core::alignDiagram(st.diagram, weave, ao);
    if (!aligned) throwCoreError(aligned.error(), loc);
    st.diagram = aligned->diagram;
    st.grasp = st.lift = aligned->lift;
    st.aligned = std::move(aligned).value();
    return st;
  }
  auto grasp = core::liftPolygonal(st.diagram);
  if (!grasp) throwCoreError(grasp.error(), loc);
  st.grasp = std::move(grasp).value();
  if (lift_.method == "smooth") {
    auto smooth = core::liftSmooth(st.diagram, static_cast<int>(lift_.samples.value_or(8)));
    if (!smooth) throwCoreError(smooth.error(), loc);
    st.lift = std::move(smooth).value();
  } else {
    st.lift = st.grasp;
  }
  if (!st.lift.certified) throw ScriptError(loc, "the " + lift_.method + " lift is not certified", DiagnosticKind::Runtime);
  return st;
}

void Interpreter::knot(ParamDict& p) {
  KnotArgs k = decodeKnot(p);
  core::ResolvedKnot knot = resolveKnotArgs(k);
  // Realizability now (Lemma 6: both ends in the outer face), whatever the layout.
  if (auto embedding = core::embedDiagram(knot.code.open); !embedding) throwCoreError(embedding.error(), k.spec);
  knot_ = std::move(knot);
  knotLoc_ = k.spec.loc;
  state_.reset();
}

const KnotState& Interpreter::state(const SourceLoc& loc) {
  if (!knot_) throw ScriptError(loc, "this needs a knot first (e.g. knot overhand)");
  if (!state_) {
    try {
      state_ = compute(*knot_, loc);
    } catch (ScriptError& e) {
      e.diagnostic().notes.emplace_back(knotLoc_, "the knot was chosen here");
      if (layout_.loc.valid()) e.diagnostic().notes.emplace_back(layout_.loc, "the " + layout_.method + " layout was chosen here");
      if (lift_.loc.valid()) e.diagnostic().notes.emplace_back(lift_.loc, "the " + lift_.method + " lift was chosen here");
      throw;
    }
  }
  return *state_;
}

void Interpreter::layout(ParamDict& p) {
  layout_ = decodeLayout(p);
  state_.reset();
}

void Interpreter::lift(ParamDict& p) {
  lift_ = decodeLift(p);
  state_.reset();
}

void Interpreter::view(ParamDict& p) { settings_.view = decodeView(p); }

void Interpreter::show(ParamDict& p) {
  for (const std::string& part : decodeParts(p)) settings_.parts[part] = true;
}

void Interpreter::hide(ParamDict& p) {
  for (const std::string& part : decodeParts(p)) settings_.parts[part] = false;
}

void Interpreter::camera(ParamDict& p) { settings_.apply(decodeCamera(p)); }

void Interpreter::style(ParamDict& p) { settings_.apply(decodeStyle(p)); }

void Interpreter::size(ParamDict& p) {
  SizeArgs s = decodeSize(p);
  settings_.width = s.width;
  settings_.height = s.height;
}

void Interpreter::msaa(ParamDict& p) { settings_.msaa = decodeMsaa(p); }

// ---- rendering ----

render::Renderer& Interpreter::renderer(const SourceLoc& loc) {
  if (!renderer_) {
    auto backend = render::backendFromEnvironment();
    if (!backend) throwCoreError(backend.error(), loc);
    auto r = render::Renderer::create(backend.value());
    if (!r) throw ScriptError(loc, "cannot render: " + r.error().message, DiagnosticKind::Runtime);
    renderer_ = std::move(r).value();
  }
  return *renderer_;
}

const render::RendererInfo& Interpreter::rendererInfo(const SourceLoc& loc) { return renderer(loc).info(); }

render::ViewOptions Interpreter::viewOptions() const {
  render::ViewOptions o;
  const StyleArgs& st = settings_.style;
  o.width = settings_.width;
  o.height = settings_.height;
  o.samples = settings_.msaa;
  if (auto it = st.colours.find("background"); it != st.colours.end()) o.background = colourOf(it->second);
  render::DiagramStyle& ds = o.diagramStyle;
  ds.crossingLabels = settings_.shown("labels", true);
  ds.cellLabels = settings_.shown("cells", false);
  ds.highlightExterior = settings_.shown("exterior", false);
  ds.endMarkers = settings_.shown("ends", true);
  if (st.gradient) ds.gradient = *st.gradient;
  auto colour = [&](const char* name, render::Color& dst) {
    if (auto it = st.colours.find(name); it != st.colours.end()) dst = colourOf(it->second);
  };
  colour("diagram", ds.strokeColor);
  colour("start", ds.startColor);
  colour("end", ds.endColor);
  colour("exterior", ds.exteriorColor);
  colour("labels", ds.labelColor);
  auto number = [&](const char* name) -> std::optional<double> {
    auto it = st.numbers.find(name);
    return it == st.numbers.end() ? std::nullopt : std::optional<double>(it->second);
  };
  if (auto w = number("stroke")) ds.strokeWidth = *w;
  if (auto g = number("gap")) ds.gapMargin = *g;
  if (auto l = number("label_size")) ds.labelPixelSize = static_cast<float>(*l);
  o.smoothRope = lift_.method == "smooth";
  o.ropeGradient = st.gradient.value_or(true);
  if (st.fingerShape) o.fingerShape = *st.fingerShape == "sphere" ? render::FingerShape::Sphere : render::FingerShape::Fingertip;
  const bool top = settings_.view == "top";
  o.fingers = settings_.shown("fingers", !top);
  o.grid = settings_.shown("grid", !top);
  o.axes = settings_.shown("axes", false);
  const CameraArgs& cam = settings_.camera;
  if (cam.orbit) o.azimuthDeg = *cam.orbit;
  if (cam.elevation) o.elevationDeg = *cam.elevation;
  if (cam.ortho) o.projection = *cam.ortho ? render::Projection::Orthographic : render::Projection::Perspective;
  return o;
}

render::Scene Interpreter::sceneFor(render::View view, const render::ViewOptions& o) const {
  const KnotState& st = *state_;  // callers made it current with state()
  const StyleArgs& style = settings_.style;
  if (view == render::View::Diagram && layout_.step && st.trace) {
    ConstructionStep step = ConstructionStep::Final;
    parseConstructionStep(*layout_.step, step);
    return constructionScene(*st.trace, st.knot.code.open, step, o.diagramStyle);
  }
  if (view == render::View::Diagram) {
    const bool dragline = st.aligned && settings_.shown("dragline", false);
    const double stroke = render::diagramStrokeWidth(st.diagram, o.diagramStyle);
    render::ViewOptions withRings = o;
    if (dragline) {
      // Crossing numbers keep clear of the rings as of the strokes.
      const std::vector<Eigen::Vector3d> centres = alignedCrossingPoints(*st.aligned);
      const double r = dragRingRadius(centres, 0.3 * stroke, 2.5 * stroke) + 0.3 * stroke;
      for (const Eigen::Vector3d& c : centres) withRings.diagramStyle.labelAvoid.push_back({c.head<2>(), Eigen::Vector2d(r, r)});
      // ... and of the line where it reaches past the string: boxes a stroke apart along it.
      const auto [p0, p1] = dragLineEnds(*st.aligned);
      const int n = static_cast<int>(std::ceil((p1 - p0).norm() / stroke));
      for (int i = 0; i <= n; ++i) {
        const Eigen::Vector3d q = p0 + (p1 - p0) * (static_cast<double>(i) / std::max(n, 1));
        withRings.diagramStyle.labelAvoid.push_back({q.head<2>(), Eigen::Vector2d::Constant(0.6 * stroke)});
      }
    }
    render::Scene s = render::diagramScene(st.diagram, withRings);
    if (render::Node* d = childNamed(s, "diagram")) d->visible = settings_.shown("diagram", true);
    if (settings_.shown("vertices", false)) {
      // The polygon's vertices: where fingers grasp it (paper §3).
      render::MarkersNode m;
      for (const Eigen::Vector2d& v : st.diagram.vertices) m.points.emplace_back(v.x(), v.y(), 0);
      m.pixelRadius = 5;
      m.color = render::Color::hex(0xe08a00);
      if (auto it = style.colours.find("fingers"); it != style.colours.end()) m.color = colourOf(it->second);
      s.root.add(render::makeNode("vertices", m));
    }
    if (dragline) s.root.add(dragLineNode(*st.aligned, 0.0, 2 * stroke, 0.3 * stroke, 2.5 * stroke, true));
    return s;
  }
  render::ViewOptions noFingers = o;
  noFingers.fingers = false;
  render::Scene s = render::liftScene(st.lift, noFingers);
  // Fingers grasp the vertices of Theorem 11's chain, also when the rope is smoothed.
  if (o.fingers) {
    render::ViewOptions onlyFingers = o;
    onlyFingers.grid = onlyFingers.axes = false;
    render::Scene g = render::liftScene(st.grasp, onlyFingers);
    if (render::Node* f = childNamed(g, "fingers")) {
      if (st.lift.method == "smooth") {
        // Put each fingertip on the smoothed rope: same x and y, the smooth lift's height.
        auto& fn = std::get<render::FingersNode>(f->kind);
        for (std::size_t i = 0; i < fn.tips.size() && i < st.grasp.vertices.size(); ++i) {
          const Eigen::Vector3d& v = st.grasp.vertices[i];
          for (const Eigen::Vector3d& w : st.lift.vertices)
            if (w.x() == v.x() && w.y() == v.y()) {
              fn.tips[i].z() += w.z() - v.z();
              break;
            }
        }
      }
      s.root.add(*f);
    }
  }
  const bool diagramDefault = view == render::View::Top;
  if (settings_.shown("diagram", diagramDefault)) {
    render::Scene t = render::topScene(st.diagram, st.lift, o);
    if (render::Node* d = childNamed(t, "diagram")) s.root.add(*d);
  }
  if (render::Node* rope = childNamed(s, "rope")) {
    rope->visible = settings_.shown("rope", true);
    auto& rn = std::get<render::RopeNode>(rope->kind);
    if (auto it = style.colours.find("rope"); it != style.colours.end()) {
      rope->material.color = colourOf(it->second);
      rn.gradient = style.gradient.value_or(false);
    }
    if (auto it = style.colours.find("start"); it != style.colours.end()) rn.startColor = colourOf(it->second);
    if (auto it = style.colours.find("end"); it != style.colours.end()) rn.endColor = colourOf(it->second);
    if (auto it = style.numbers.find("radius"); it != style.numbers.end()) rn.radius = it->second;
  }
  if (render::Node* f = childNamed(s, "fingers")) {
    auto& fn = std::get<render::FingersNode>(f->kind);
    if (auto it = style.colours.find("fingers"); it != style.colours.end()) f->material.color = colourOf(it->second);
    if (auto it = style.numbers.find("finger_size"); it != style.numbers.end()) fn.size = it->second;
  }
  if (st.aligned && settings_.shown("dragline", false)) {
    double radius = 0;
    if (const render::Node* rope = childNamed(s, "rope")) radius = render::ropeRadius(std::get<render::RopeNode>(rope->kind));
    s.root.add(dragLineNode(*st.aligned, render::liftHeightScale(st.lift, o), 0.0, 0.4 * radius, 2.2 * radius, false));
  }
  return s;
}

render::Camera Interpreter::cameraFor(const render::Scene& scene, const render::ViewOptions& o, double aspect) const {
  const CameraArgs& cam = settings_.camera;
  render::Camera c;
  if (settings_.view == "top") {
    c.projection = render::Projection::Orthographic;
    c.azimuthDeg = -90;
    c.elevationDeg = 90;
    return render::fitToScene(c, scene, aspect, 1.16);
  }
  c.projection = o.projection;
  c.azimuthDeg = o.azimuthDeg;
  c.elevationDeg = o.elevationDeg;
  if (cam.fov) c.fovYDeg = *cam.fov;
  c = render::fitToScene(c, scene, aspect, 1.08);
  if (cam.distance) c.distance = *cam.distance;
  if (cam.height) c.orthoHeight = *cam.height;
  return c;
}

render::Image Interpreter::renderView(render::View view, const SourceLoc& loc, const render::Camera* camera) {
  state(loc);
  render::Renderer& r = renderer(loc);
  const render::ViewOptions o = viewOptions();
  render::RenderSettings rs;
  rs.background = o.background;
  rs.samples = o.samples;
  auto one = [&](render::View v, int w, int h) {
    rs.width = w;
    rs.height = h;
    render::Scene s = sceneFor(v, o);
    const double aspect = double(w) / std::max(1, h);
    render::Camera c = v == render::View::Diagram ? render::diagramCamera(s, o, aspect)
                                                  : (camera ? *camera : cameraFor(s, o, aspect));
    auto img = r.render(s, c, rs);
    if (!img) throw ScriptError(loc, "cannot render: " + img.error().message, DiagnosticKind::Runtime);
    return std::move(img).value();
  };
  if (view != render::View::Both) return one(view, o.width, o.height);
  if (o.width < 2) throw ScriptError(loc, "the both view needs an image at least 2 pixels wide");
  const int wl = o.width / 2;
  render::Image left = one(render::View::Diagram, wl, o.height);
  render::Image right = one(render::View::Lift, o.width - wl, o.height);
  render::Image img(o.width, o.height);
  render::blitImage(img, left, 0, 0);
  render::blitImage(img, right, wl, 0);
  return img;
}

render::Image Interpreter::renderImage(const SourceLoc& loc) {
  auto view = render::parseView(settings_.view);
  if (!view) throwCoreError(view.error(), loc);
  if (layout_.step && view.value() != render::View::Diagram)
    throw ScriptError(loc, "'layout paper step=" + *layout_.step + "' draws a construction step, which only view "
                           "diagram shows (or drop step= for the finished layout)");
  return renderView(view.value(), loc, nullptr);
}

render::Image Interpreter::renderImage(const SourceLoc& loc, const render::Camera& camera) {
  auto view = render::parseView(settings_.view);
  if (!view) throwCoreError(view.error(), loc);
  return renderView(view.value(), loc, &camera);
}

render::Camera Interpreter::liftCamera(const SourceLoc& loc) {
  if (!knot_) throw ScriptError(loc, "the camera needs a knot first (e.g. knot overhand)");
  state(loc);
  const render::ViewOptions o = viewOptions();
  render::Scene s = sceneFor(render::View::Lift, o);
  int w = settings_.view == "both" ? o.width - o.width / 2 : o.width;
  return cameraFor(s, o, double(w) / std::max(1, o.height));
}

void Interpreter::written(const std::string& path) { written_.push_back(path); }

void Interpreter::renderTo(const std::string& path, const SourceLoc& loc) {
  render::Image img = renderImage(loc);
  makeParents(path, loc);
  check(render::writePng(img, path), loc);
  written(path);
}

void Interpreter::render(ParamDict& p) {
  OutputArgs o = decodeRender(p);
  needKnot(p);
  renderTo(outputPath(o.path), o.loc);
}

void Interpreter::exportScene(ParamDict& p) {
  ExportArgs e = decodeExport(p);
  needKnot(p);
  const std::string path = outputPath(e.path);
  const KnotState& st = state(p.loc());
  makeParents(path, e.loc);
  if (!e.motion.empty()) {
    // The tying motion, planned and certified for the current diagram (docs/json.md).
    auto kind = core::parseMotionKind(e.motion);
    if (!kind) throwCoreError(kind.error(), e.loc);
    auto planned = core::planMotion(*kind, st.diagram, e.fps);
    if (!planned) throwCoreError(planned.error(), e.loc);
    check(render::writeFileAtomic(path, core::motionJson(*planned).dump() + "\n"), e.loc);
  } else if (e.format == "svg") {
    const render::ViewOptions o = viewOptions();
    render::SvgOptions so;
    so.width = o.width;
    so.height = o.height;
    so.background = o.background;
    check(render::writeDiagramSvg(st.diagram, o.diagramStyle, path, so), e.loc);
  } else if (e.format == "json") {
    AnalyzeReport r;
    r.code = st.knot.code.open;
    r.diagram = st.diagram;
    r.lift = st.grasp;
    r.bounds = core::graspBounds(r.code.crossingCount());
    r.used = core::graspUse(r.diagram);
    check(render::writeFileAtomic(path, analyzeJson(r).dump() + "\n"), e.loc);
  } else {
    auto format = render::meshFormatFromPath(path);
    if (!format) throwCoreError(format.error(), e.loc);
    render::ViewOptions o = viewOptions();
    o.grid = o.axes = false;
    check(render::exportMeshes(sceneFor(render::View::Lift, o), path, format.value()), e.loc);
  }
  written(path);
}

// ---- print ----

std::string Interpreter::query(const std::string& name, const SourceLoc& loc) {
  if (name == "view") return settings_.view;
  if (name == "size") return std::to_string(settings_.width) + "x" + std::to_string(settings_.height);
  if (name == "camera") {
    const CameraArgs& c = settings_.camera;
    const render::ViewOptions o = viewOptions();
    std::string s = "orbit=" + fmt(o.azimuthDeg) + " elevation=" + fmt(o.elevationDeg);
    if (c.distance) s += " distance=" + fmt(*c.distance);
    if (c.height) s += " height=" + fmt(*c.height);
    if (!c.distance && !c.height) s += " fit";
    if (c.fov) s += " fov=" + fmt(*c.fov);
    s += o.projection == render::Projection::Orthographic ? " ortho" : " persp";
    return s;
  }
  if (!knot_) throw ScriptError(loc, "'print " + name + "' needs a knot first (e.g. knot overhand)");
  const core::GaussCode& code = knot_->code.open;
  if (name == "name") return knot_->name.empty() ? "(code)" : knot_->name;
  if (name == "code") return code.toString();
  if (name == "closed") return code.closure().toString(core::Notation::Signed);
  if (name == "crossings") return std::to_string(code.crossingCount());
  if (name == "units") return std::to_string(code.knotUnits().size());
  const KnotState& st = state(loc);
  if (name == "layout") return st.diagram.method;
  if (name == "segments") return std::to_string(st.diagram.segmentCount());
  if (name == "vertices") return std::to_string(st.diagram.vertices.size());
  if (name == "fingers") return std::to_string(core::graspUse(st.diagram).fingers);
  if (name == "bounds") {
    const core::GraspBounds b = core::graspBounds(code.crossingCount());
    return "segments=" + std::to_string(b.segmentsLower) + ".." + std::to_string(b.segmentsUpper) +
           " fingers=" + std::to_string(b.fingersLower) + ".." + std::to_string(b.fingersUpper) +
           " fold_links=" + std::to_string(b.foldLinks) + " fold_fingers=" + std::to_string(b.foldFingers) +
           " sliding_fingers=" + std::to_string(b.slidingFingers);
  }
  if (name == "used") {
    const core::GraspUse u = core::graspUse(st.diagram);
    return "segments=" + std::to_string(u.segments) + " fingers=" + std::to_string(u.fingers) +
           " within_bounds=" + (u.segmentsWithinBounds && u.fingersWithinBounds ? "yes" : "no");
  }
  if (name == "quality")
    return "min_angle=" + fmt(st.diagram.quality.minCrossingAngleDeg, "%.1f") +
           " min_clearance=" + fmt(st.diagram.quality.minClearance);
  if (name == "certified")
    return std::string("diagram=") + (st.diagram.certified ? "yes" : "no") + " lift=" + (st.lift.certified ? "yes" : "no");
  if (name == "exterior") {
    // Algorithm 1 (paper §3.2): the exterior crossings, from the paper layout's trace.
    core::PaperLayoutTrace trace;
    if (st.trace) trace = *st.trace;
    else (void)core::layoutPaper(st.knot.code.open, &trace);
    if (trace.exteriorCrossings.empty())
      throw ScriptError(loc, "Algorithm 1 found no exterior crossings for this code" +
                                 (trace.failure.empty() ? std::string() : ": " + trace.failure), DiagnosticKind::Runtime);
    std::string out;
    for (int c : trace.exteriorCrossings) out += (out.empty() ? "" : " ") + std::to_string(c);
    return out;
  }
  if (name == "lift") return st.lift.method + " " + std::to_string(st.lift.vertices.size()) + " vertices";
  if (name == "aligned") {
    if (!st.aligned) throw ScriptError(loc, "'print aligned' needs 'layout aligned' (ALIGN, Algorithm 5)");
    std::string out;
    for (int c : st.aligned->aligned) out += (out.empty() ? "" : " ") + std::to_string(c);
    out += " (" + st.aligned->method + ", " + std::to_string(st.aligned->segments) + " segments, Lemma 18: " +
           std::to_string(st.aligned->segmentBound) + ")";
    if (!st.aligned->unaligned.empty()) out += " left off: " + std::to_string(st.aligned->unaligned.size());
    return out;
  }
  throw ScriptError(loc, "'print " + name + "' is not available in this build", DiagnosticKind::Runtime);
}

void Interpreter::print(ParamDict& p) {
  std::vector<PrintItem> items = decodePrint(p);
  std::string line;
  for (const PrintItem& it : items) {
    std::string piece = it.query ? query(it.name, it.loc) : it.name;
    line += (line.empty() ? "" : " ") + piece;
  }
  out() << line << '\n';
}

// ---- golden frames ----

void Interpreter::expect(ParamDict& p) {
  ExpectArgs e = decodeExpect(p);
  if (!e.values.empty()) {
    std::string failed;
    for (const auto& v : e.values) {
      const std::string got = query(v.query, v.loc);
      if (got != v.expected) failed += (failed.empty() ? "" : "; ") + v.query + " is '" + got + "', not '" + v.expected + "'";
    }
    if (!failed.empty()) throw ScriptError(e.loc, "expectation failed: " + failed, DiagnosticKind::Mismatch);
    return;
  }
  needKnot(p);
  render::Image img = renderImage(e.loc);
  const render::RendererInfo& info = rendererInfo(e.loc);
  GoldenRequest rq;
  rq.goldenPath = goldenPath(e.golden, e.loc);
  rq.outStem = outputPath(fs::path(e.golden).replace_extension().string());
  rq.tolerance = e.tolerance;
  rq.update = opt_.update;
  rq.sidecar.glRenderer = info.glRenderer;
  rq.sidecar.glVersion = info.glVersion;
  rq.sidecar.backend = info.backend;
  rq.sidecar.width = img.width;
  rq.sidecar.height = img.height;
  rq.sidecar.msaa = settings_.msaa;
  rq.sidecar.knotbench = KNOTBENCH_VERSION;
  auto r = checkGolden(img, rq);
  if (!r) throwCoreError(r.error(), e.loc);
  if (r->passed()) {
    out() << r->message << '\n';
    return;
  }
  Diagnostic d{DiagnosticKind::Mismatch, e.loc, r->message, {}};
  for (const std::string& n : r->notes) d.notes.emplace_back(SourceLoc{}, n);
  throw ScriptError(d);
}

// ---- animation (docs/animation.md) ----

void Interpreter::animate(ParamDict& p) {
  AnimateArgs a = decodeAnimate(p);
  needKnot(p);
  auto fail = [&](const core::Error& e) { throwCoreError(e, a.loc); };
  if (settings_.view != "lift")
    throw ScriptError(a.loc, "animate draws the lift view; say 'view lift' before it (view " + settings_.view +
                                 " is not animated)");
  // The scene of the current knot, layout, lift, size, parts, style and camera direction.
  state(a.loc);
  const render::ViewOptions view = viewOptions();
  const render::Scene scene = sceneFor(render::View::Lift, view);
  core::CameraPose start;
  start.azimuth = view.azimuthDeg;
  start.elevation = view.elevationDeg;
  if (settings_.camera.fov) start.fov = *settings_.camera.fov;
  // Camera keys: fields not given are the starting camera's; no distance = fitted.
  core::CameraPose keyBase = start;
  keyBase.distance = settings_.camera.distance ? *settings_.camera.distance : 0;
  for (const CamkeyArgs& c : camkeys_) a.options.cameraKeys.push_back(c.resolve(keyBase));
  a.options.keyframes.insert(a.options.keyframes.end(), keyframes_.begin(), keyframes_.end());
  camkeys_.clear();
  keyframes_.clear();
  const double aspect = double(view.width) / view.height;
  // A tying motion is planned and certified for the current diagram before any frame.
  std::optional<TyingSetup> setup;
  if (isTyingMotion(a.options.motion)) {
    auto prepared = prepareTying(a.options.motion, state(a.loc).diagram, a.options.fps, view);
    if (!prepared) fail(prepared.error());
    setup = std::move(prepared).value();
    a.options.tying = setup->motion;
    if (!settings_.camera.orbit) start.azimuth = tyingAzimuth(*setup->motion, start.azimuth);
  }
  auto plan = planForScene(a.options, setup ? setup->bounds : scene, start, aspect);
  if (!plan) fail(plan.error());
  AnimationLook look;
  look.settings.width = view.width;
  look.settings.height = view.height;
  look.settings.background = view.background;
  look.settings.samples = view.samples;
  look.projection = view.projection;
  look.captions = a.captions;
  AnimationJob job;
  job.timeline = plan->timeline;
  job.range = plan->range;
  for (const OutputArgs& o : a.outputs) {
    job.outputs.push_back(outputPath(o.path));
    makeParents(job.outputs.back(), o.loc);
  }
  job.video.width = view.width;
  job.video.height = view.height;
  job.progress = a.progress;
  InterruptGuard guard;
  const FrameSource frames = setup ? tyingFrames(renderer(a.loc), *plan, setup->stage, view, look)
                                   : renderedFrames(renderer(a.loc), scene, *plan, look);
  auto report = runAnimation(job, frames, std::cerr);
  if (!report) fail(report.error());
  if (setup) out() << setup->summary << '\n';
  written_.insert(written_.end(), report->files.begin(), report->files.end());
  for (const std::string& line : report->summary) out() << line << '\n';
}

void Interpreter::camkey(ParamDict& p) {
  CamkeyArgs c = decodeCamkey(p);
  if (c.clear) camkeys_.clear();
  else camkeys_.push_back(c);
}

void Interpreter::keyframe(ParamDict& p) {
  KeyframeArgs k = decodeKeyframe(p);
  if (k.clear) keyframes_.clear();
  else keyframes_.push_back(k.keyframe);
}

}  // namespace knot::app
