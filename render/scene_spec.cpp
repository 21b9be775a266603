#include "render/scene_spec.hpp"

#include <algorithm>

#include "render/diagram_geometry.hpp"
#include "render/drag_line.hpp"
#include "render/renderer.hpp"
#include "render/tessellate.hpp"

namespace knot::render {

using core::Error;
using core::Result;

const std::vector<std::string>& scenePartNames() {
  static const std::vector<std::string> names = {"diagram", "rope",     "fingers",  "labels", "cells",   "grid",
                                                 "axes",    "exterior", "ends",     "vertices", "dragline"};
  return names;
}

std::optional<ScenePart> scenePartFromName(std::string_view name) {
  const auto& names = scenePartNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<ScenePart>(i);
  return std::nullopt;
}

void SceneStyle::apply(const SceneStyle& s) {
  auto take = [](auto& dst, const auto& src) {
    if (src) dst = src;
  };
  take(background, s.background);
  take(rope, s.rope);
  take(start, s.start);
  take(end, s.end);
  take(diagram, s.diagram);
  take(exterior, s.exterior);
  take(labels, s.labels);
  take(fingers, s.fingers);
  take(radius, s.radius);
  take(stroke, s.stroke);
  take(labelSize, s.labelSize);
  take(fingerSize, s.fingerSize);
  take(gap, s.gap);
  take(heightScale, s.heightScale);
  take(fingerShape, s.fingerShape);
  take(gradient, s.gradient);
  take(shadows, s.shadows);
  take(outline, s.outline);
  // A plain rope colour means no gradient, unless gradient was asked for in the same breath.
  if (s.rope && !s.gradient) gradient = false;
}

bool SceneStyle::empty() const {
  return !background && !rope && !start && !end && !diagram && !exterior && !labels && !fingers && !radius &&
         !stroke && !labelSize && !fingerSize && !gap && !heightScale && !fingerShape && !gradient && !shadows &&
         !outline;
}

bool SceneSpec::shown(ScenePart part, bool def) const {
  auto it = parts.find(part);
  return it == parts.end() ? def : it->second;
}

ViewOptions SceneSpec::viewOptions(bool smoothRope) const {
  ViewOptions o;
  o.width = width;
  o.height = height;
  o.samples = samples;
  if (style.background) o.background = *style.background;
  DiagramStyle& ds = o.diagramStyle;
  ds.crossingLabels = shown(ScenePart::Labels, true);
  ds.cellLabels = shown(ScenePart::Cells, false);
  ds.highlightExterior = shown(ScenePart::Exterior, false);
  ds.endMarkers = shown(ScenePart::Ends, true);
  if (style.gradient) ds.gradient = *style.gradient;
  if (style.diagram) ds.strokeColor = *style.diagram;
  if (style.start) ds.startColor = o.ropeStartColor = *style.start;
  if (style.end) ds.endColor = o.ropeEndColor = *style.end;
  if (style.exterior) ds.exteriorColor = *style.exterior;
  if (style.labels) ds.labelColor = *style.labels;
  if (style.stroke) ds.strokeWidth = *style.stroke;
  if (style.gap) ds.gapMargin = *style.gap;
  if (style.labelSize) ds.labelPixelSize = static_cast<float>(*style.labelSize);
  o.smoothRope = smoothRope;
  o.ropeColor = style.rope;
  o.ropeGradient = style.gradient.value_or(!style.rope);
  if (style.radius) o.ropeRadius = *style.radius;
  o.fingerColor = style.fingers;
  if (style.fingerSize) o.fingerSize = *style.fingerSize;
  if (style.heightScale) o.heightScale = *style.heightScale;
  if (style.fingerShape) o.fingerShape = *style.fingerShape;
  const bool top = view == View::Top;
  o.fingers = shown(ScenePart::Fingers, !top);
  o.grid = shown(ScenePart::Grid, !top);
  o.axes = shown(ScenePart::Axes, false);
  if (camera.azimuth) o.azimuthDeg = *camera.azimuth;
  if (camera.elevation) o.elevationDeg = *camera.elevation;
  if (camera.projection) o.projection = *camera.projection;
  o.shadows = style.shadows.value_or(false);
  o.outline = style.outline.value_or(false);
  return o;
}

namespace {

// The scene of the diagram view.
Scene diagramViewScene(const SceneContent& content, const SceneSpec& spec, const ViewOptions& o) {
  const core::BuildResult& b = content.built;
  if (content.step && b.trace) return constructionScene(*b.trace, b.knot.code.open, *content.step, o.diagramStyle);
  const bool dragline = b.aligned && spec.shown(ScenePart::DragLine, false);
  const double stroke = diagramStrokeWidth(b.diagram, o.diagramStyle);
  DiagramNode d{b.diagram, o.diagramStyle};
  if (dragline) {
    const auto avoid = dragLineLabelAvoid(*b.aligned, stroke);
    d.style.labelAvoid.insert(d.style.labelAvoid.end(), avoid.begin(), avoid.end());
  }
  Scene s;
  s.root.name = "diagram-view";
  Node& dn = s.root.add(makeNode("diagram", d));
  dn.visible = spec.shown(ScenePart::Diagram, true);
  if (spec.shown(ScenePart::Vertices, false)) {
    // The polygon's vertices: where fingers grasp it (paper §3).
    MarkersNode m;
    for (const Eigen::Vector2d& v : b.diagram.vertices) m.points.emplace_back(v.x(), v.y(), 0);
    m.pixelRadius = 5;
    m.color = spec.style.fingers.value_or(Color::hex(0xe08a00));
    s.root.add(makeNode("vertices", m));
  }
  if (dragline) s.root.add(dragLineNode(*b.aligned, 0.0, 2 * stroke, 0.3 * stroke, 2.5 * stroke, true));
  return s;
}

// The scene of the lift and top views.
Scene liftViewScene(const SceneContent& content, const SceneSpec& spec, const ViewOptions& o, View view) {
  const core::BuildResult& b = content.built;
  Scene s = liftScene(b.lift, o);
  double radius = 0;  // the rope's radius as drawn
  for (Node& n : s.root.children)
    if (const auto* rope = std::get_if<RopeNode>(&n.kind)) {
      n.visible = spec.shown(ScenePart::Rope, true);
      radius = ropeRadius(*rope);
    }
  if (spec.shown(ScenePart::Diagram, view == View::Top)) s.root.add(topDiagramNode(b.diagram, b.lift, o));
  if (b.aligned && spec.shown(ScenePart::DragLine, false))
    s.root.add(dragLineNode(*b.aligned, liftHeightScale(b.lift, o), 0.0, 0.4 * radius, 2.2 * radius, false));
  return s;
}

}  // namespace

Scene buildScene(const SceneContent& content, const SceneSpec& spec, View view) {
  const ViewOptions o = spec.viewOptions(content.built.lift.method == "smooth");
  if (view == View::Diagram) return diagramViewScene(content, spec, o);
  return liftViewScene(content, spec, o, view);
}

Camera sceneCamera(const Scene& scene, const SceneSpec& spec, View view, double aspect) {
  const ViewOptions o = spec.viewOptions(false);
  if (view == View::Diagram) return diagramCamera(scene, o, aspect);
  Camera c;
  if (view == View::Top) {
    c.projection = Projection::Orthographic;
    c.azimuthDeg = -90;
    c.elevationDeg = 90;
    return fitToScene(c, scene, aspect, 1.16);
  }
  c.projection = o.projection;
  c.azimuthDeg = o.azimuthDeg;
  c.elevationDeg = o.elevationDeg;
  if (spec.camera.fov) c.fovYDeg = *spec.camera.fov;
  c = fitToScene(c, scene, aspect, 1.08);
  if (spec.camera.distance) c.distance = *spec.camera.distance;
  if (spec.camera.orthoHeight) c.orthoHeight = *spec.camera.orthoHeight;
  return c;
}

int liftViewWidth(const SceneSpec& spec) { return spec.view == View::Both ? spec.width - spec.width / 2 : spec.width; }

Result<TitleBand> titleBand(const std::optional<std::string>& title, int width, int height) {
  TitleBand band;
  if (!title || title->empty()) return band;
  auto wrapped = wrapText(*title, titlePixels(height), int(0.94 * width), 2);
  if (!wrapped) return wrapped.error();
  for (const std::string& l : wrapped->lines) band.lines.push_back({l, wrapped->pixelSize, Color::hex(0x1b1b1b)});
  band.height = std::min(height / 2, bandHeight(int(band.lines.size()), wrapped->pixelSize));
  return band;
}

int pictureHeight(const SceneSpec& spec) {
  auto band = titleBand(spec.title, spec.width, spec.height);
  return std::max(1, spec.height - (band ? band->height : 0));
}

Result<void> checkSceneStep(const SceneSpec& spec, std::optional<ConstructionStep> step) {
  if (step && spec.view != View::Diagram)
    return Error::input("a construction step (layout paper step=…) is drawn by the diagram view only; say 'view "
                        "diagram', or drop step= for the finished layout");
  return core::success();
}

Result<Image> renderScene(Renderer& r, const SceneContent& content, const SceneSpec& spec, const Camera* liftCamera) {
  if (auto ok = checkSceneStep(spec, content.step); !ok) return ok.error();
  const ViewOptions o = spec.viewOptions(content.built.lift.method == "smooth");
  RenderSettings rs;
  rs.background = o.background;
  rs.samples = o.samples;
  auto one = [&](View v, int w, int h) -> Result<Image> {
    rs.width = w;
    rs.height = h;
    const Scene s = buildScene(content, spec, v);
    const double aspect = double(w) / std::max(1, h);
    const Camera c = v == View::Diagram ? sceneCamera(s, spec, v, aspect)
                                        : (liftCamera ? *liftCamera : sceneCamera(s, spec, v, aspect));
    return r.render(s, c, rs);
  };
  auto band = titleBand(spec.title, spec.width, spec.height);
  if (!band) return band.error();
  const int h = spec.height - band->height;
  auto picture = [&]() -> Result<Image> {
    if (spec.view != View::Both) return one(spec.view, spec.width, h);
    if (spec.width < 2) return Error::input("the both view needs an image at least 2 pixels wide");
    const int wl = spec.width / 2;
    auto left = one(View::Diagram, wl, h);
    if (!left) return left.error();
    auto right = one(View::Lift, spec.width - wl, h);
    if (!right) return right.error();
    Image img(spec.width, h);
    blitImage(img, left.value(), 0, 0);
    blitImage(img, right.value(), wl, 0);
    return img;
  }();
  if (!picture || band->height == 0) return picture;
  auto top = renderBand(r, spec.width, band->height, band->lines, o.background, o.samples);
  if (!top) return top.error();
  return stackImages({&top.value(), &picture.value()});
}

}  // namespace knot::render
