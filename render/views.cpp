#include "render/views.hpp"

#include <algorithm>
#include <cmath>

#include "render/tessellate.hpp"

namespace knot::render {

using core::Error;
using core::Result;
using Eigen::Vector3d;

Result<View> parseView(const std::string& name) {
  if (name == "diagram") return View::Diagram;
  if (name == "lift") return View::Lift;
  if (name == "both") return View::Both;
  if (name == "top") return View::Top;
  return Error::input("unknown view '" + name + "' (diagram, lift, both or top)");
}

std::string viewName(View v) {
  switch (v) {
    case View::Diagram: return "diagram";
    case View::Lift: return "lift";
    case View::Both: return "both";
    case View::Top: return "top";
  }
  return "";
}

std::vector<Vector3d> graspPoints(const core::Lift& lift) {
  if (lift.method != "smooth" || lift.vertices.size() < 3) return lift.vertices;
  // The smooth lift subdivides each diagram segment; its points in the middle of a
  // segment project onto the segment's line, so only the corners (and the ends) are the
  // diagram's vertices, where fingers grasp.
  const auto& v = lift.vertices;
  std::vector<Vector3d> out{v.front()};
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    const Eigen::Vector2d a = (v[i] - v[i - 1]).head<2>(), b = (v[i + 1] - v[i]).head<2>();
    const double cross = std::abs(a.x() * b.y() - a.y() * b.x());
    if (cross > 1e-9 * a.norm() * b.norm()) out.push_back(v[i]);
  }
  out.push_back(v.back());
  return out;
}

namespace {

// A round grid spacing (1, 2 or 5 × 10^n) giving about `lines` lines over `extent`.
double niceSpacing(double extent, double lines) {
  const double raw = extent / std::max(lines, 1.0);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

Material fingerMaterial(FingerShape shape) {
  Material m;
  m.color = shape == FingerShape::Fingertip ? Color::hex(0xe3b89a) : Color::hex(0x8a99b0);
  m.specular = 0.15f;
  m.shininess = 16;
  m.rim = 0.3f;
  return m;
}

// The lift with its heights scaled for display.
core::Lift scaledLift(const core::Lift& lift, const ViewOptions& o) {
  core::Lift out = lift;
  const double s = liftHeightScale(lift, o);
  for (auto& v : out.vertices) v.z() *= s;
  return out;
}

// The rope of a lift (heights scaled for display), with the view's colours and radius.
Node ropeNode(const core::Lift& liftIn, const ViewOptions& o) {
  const core::Lift lift = scaledLift(liftIn, o);
  RopeNode rope;
  rope.points = lift.vertices;
  rope.smooth = o.smoothRope;
  rope.gradient = o.ropeGradient;
  rope.startColor = o.ropeStartColor;
  rope.endColor = o.ropeEndColor;
  rope.radius = o.ropeRadius > 0 ? o.ropeRadius : ropeRadius(rope);
  Material ropeMat;
  if (o.ropeColor) ropeMat.color = *o.ropeColor;
  return makeNode("rope", rope, ropeMat);
}

// A finger at every grasp point of `graspIn` (heights scaled for display), pressing on the
// top of its rope.
std::optional<Node> fingersNode(const core::Lift& graspIn, const ViewOptions& o) {
  const core::Lift lift = scaledLift(graspIn, o);
  if (lift.vertices.empty()) return std::nullopt;
  RopeNode rope;
  rope.points = lift.vertices;
  rope.smooth = o.smoothRope;
  const double radius = ropeRadius(rope);
  // Each finger presses on the top of the rope at a grasp vertex, tilted outward from the
  // knot's centre so the fingers do not hide one another.
  Eigen::AlignedBox3d box;
  for (const auto& p : lift.vertices) box.extend(p);
  const Vector3d c = box.center();
  const double span = std::max(box.diagonal().head<2>().norm(), 1e-9);
  FingersNode f;
  f.shape = o.fingerShape;
  f.size = o.fingerSize > 0 ? o.fingerSize : radius * 1.4;
  // The tube bends through short fillets, so the rope passes near (not through) a sharp
  // vertex: each finger presses on the tube where it passes closest to its vertex.
  TubeOptions tube;
  tube.radius = radius;
  tube.smooth = rope.smooth;
  tube.angleTolerance = ropeAngleTolerance(rope);
  const CenterLine line = tubeCenterLine(rope.points, tube);
  for (const Vector3d& p : graspPoints(lift)) {
    Vector3d out = p - c;
    out.z() = 0;
    const double r = out.norm() / (span / 2);
    Vector3d dir = Vector3d::UnitZ() + (out.norm() > 1e-12 ? Vector3d(out.normalized() * 0.45 * std::min(1.0, r)) : Vector3d::Zero());
    dir.normalize();
    Vector3d onRope = p;
    double best = 1e300;
    for (const Vector3d& q : line.points)
      if ((q - p).norm() < best) best = (q - p).norm(), onRope = q;
    f.tips.push_back(onRope + dir * radius);
    f.directions.push_back(dir);
  }
  Material m = fingerMaterial(o.fingerShape);
  if (o.fingerColor) m.color = *o.fingerColor;
  return makeNode("fingers", f, m);
}

// A ground grid just below a lift.
void addGround(Node& root, const core::Lift& liftIn, const ViewOptions& o) {
  const core::Lift lift = scaledLift(liftIn, o);
  Eigen::AlignedBox3d box;
  for (const auto& p : lift.vertices) box.extend(p);
  if (box.isEmpty()) return;
  RopeNode probe;
  probe.points = lift.vertices;
  const double radius = ropeRadius(probe);
  if (o.grid) {
    GridNode g;
    const double extent = 0.75 * std::max(box.sizes().x(), box.sizes().y()) + 4 * radius;
    g.spacing = niceSpacing(2 * extent, 16);
    g.halfExtent = std::ceil(extent / g.spacing) * g.spacing;
    Node n = makeNode("grid", g);
    n.transform.translate(Vector3d(box.center().x(), box.center().y(), box.min().z() - 3 * radius));
    root.add(std::move(n));
  }
  if (o.axes) {
    AxesNode a;
    a.length = 0.3 * std::max(box.sizes().x(), box.sizes().y());
    Node n = makeNode("axes", a);
    n.transform.translate(Vector3d(box.min().x(), box.min().y(), box.min().z() - 3 * radius));
    root.add(std::move(n));
  }
}

}  // namespace

double liftHeightScale(const core::Lift& lift, const ViewOptions& o) {
  if (o.heightScale > 0) return o.heightScale;
  Eigen::AlignedBox3d box;
  for (const auto& p : lift.vertices) box.extend(p);
  if (box.isEmpty()) return 1;
  const double wide = box.diagonal().head<2>().norm(), tall = box.sizes().z();
  return tall > 0.35 * wide && tall > 0 ? 0.35 * wide / tall : 1.0;
}

Scene diagramScene(const core::Diagram& diagram, const ViewOptions& o) {
  Scene s;
  s.root.name = "diagram-view";
  DiagramNode d{diagram, o.diagramStyle};
  s.root.add(makeNode("diagram", d));
  return s;
}

Camera diagramCamera(const Scene& scene, const ViewOptions&, double aspect) {
  Camera c;
  c.projection = Projection::Orthographic;
  c.azimuthDeg = -90;
  c.elevationDeg = 90;
  return fitToScene(c, scene, aspect, 1.16);
}

Effects viewEffects(const ViewOptions& o) {
  Effects e;
  e.shadows = o.shadows;
  e.outline = o.outline;
  return e;
}

Scene liftScene(const core::Lift& lift, const ViewOptions& o) {
  Scene s;
  s.root.name = "lift-view";
  s.effects = viewEffects(o);
  s.root.add(ropeNode(lift, o));
  if (o.fingers)
    if (auto f = fingersNode(lift, o)) s.root.add(std::move(*f));
  addGround(s.root, lift, o);
  return s;
}

Camera liftCamera(const Scene& scene, const ViewOptions& o, double aspect) {
  Camera c;
  c.projection = o.projection;
  c.azimuthDeg = o.azimuthDeg;
  c.elevationDeg = o.elevationDeg;
  return fitToScene(c, scene, aspect, 1.15);
}

Node topDiagramNode(const core::Diagram& diagram, const core::Lift& lift, const ViewOptions& o) {
  double zmin = 0;
  for (const auto& p : lift.vertices) zmin = std::min(zmin, p.z() * liftHeightScale(lift, o));
  RopeNode probe;
  probe.points = lift.vertices;
  DiagramNode d{diagram, o.diagramStyle};
  d.style.gradient = false;
  // Wider than the rope and pale, so the diagram shows around the rope like a shadow,
  // gaps included.
  d.style.strokeColor = Color::hex(0xc3c8cf);
  d.style.strokeWidth = 4.5 * ropeRadius(probe);
  d.style.gapMargin = 0.35;
  d.style.endMarkers = false;
  Node n = makeNode("diagram", d);
  n.transform.translate(Vector3d(0, 0, zmin - 4 * ropeRadius(probe)));
  return n;
}

Scene topScene(const core::Diagram& diagram, const core::Lift& lift, const ViewOptions& o) {
  Scene s;
  s.root.name = "top-view";
  s.effects = viewEffects(o);
  s.root.add(ropeNode(lift, o));
  s.root.add(topDiagramNode(diagram, lift, o));
  return s;
}

}  // namespace knot::render
