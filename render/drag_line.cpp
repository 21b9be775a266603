#include "render/drag_line.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace knot::render {

using Eigen::Vector2d;
using Eigen::Vector3d;

Color dragLineColor() { return Color::hex(0x0f8b8d); }

std::vector<Vector3d> alignedCrossingPoints(const core::AlignedDiagram& a) {
  std::vector<Vector3d> out;
  for (int label : a.aligned) {
    const Vector2d c = a.diagram.passPoint(a.diagram.code.overPosition(label));
    out.emplace_back(c.x(), c.y(), 0);
  }
  return out;
}

double dragRingRadius(const std::vector<Vector3d>& centres, double tube, double ring) {
  double r = ring;
  for (std::size_t i = 0; i < centres.size(); ++i)
    for (std::size_t j = i + 1; j < centres.size(); ++j) r = std::min(r, 0.5 * (centres[i] - centres[j]).norm() - 1.5 * tube);
  return std::max(r, 2 * tube);
}

std::pair<Vector3d, Vector3d> dragLineEnds(const core::AlignedDiagram& a) {
  Eigen::AlignedBox2d box;
  for (const Vector2d& v : a.diagram.vertices) box.extend(v);
  const Vector3d p0(a.line[0].x(), a.line[0].y(), 0), p1(a.line[1].x(), a.line[1].y(), 0);
  const Vector3d u = (p1 - p0).normalized();
  const double reach = 0.12 * box.diagonal().norm();
  return {p0 - reach * u, p1 + reach * u};
}

Node dragLineNode(const core::AlignedDiagram& a, double zScale, double zLift, double radius, double ring, bool flat) {
  auto place = [&](const Vector3d& p) { return Vector3d(p.x(), p.y(), p.z() * zScale + zLift); };
  const auto [p0, p1] = dragLineEnds(a);
  const Vector3d u = (p1 - p0).normalized();
  Node group = makeNode("dragline", GroupNode{});
  RopeNode line;
  line.points = {place(p0), place(p1)};
  line.radius = radius;
  line.gradient = false;
  Material m;
  m.color = dragLineColor();
  group.add(makeNode("dragline-line", line, m));
  std::vector<Vector3d> centres = alignedCrossingPoints(a);
  for (Vector3d& c : centres) c = place(c);
  const double r = dragRingRadius(centres, radius, ring);
  // The ring's plane: the diagram's (flat) or across the line (a collar).
  const Vector3d e1 = flat ? Vector3d(u.x(), u.y(), 0).normalized() : u.unitOrthogonal();
  const Vector3d e2 = flat ? Vector3d(-e1.y(), e1.x(), 0) : u.cross(e1);
  Node rings = makeNode("dragline-crossings", GroupNode{});
  for (const Vector3d& c : centres) {
    RopeNode circle;
    for (int k = 0; k <= 32; ++k) {
      const double t = 2 * M_PI * k / 32;
      circle.points.push_back(c + r * (std::cos(t) * e1 + std::sin(t) * e2));
    }
    circle.radius = radius;
    circle.gradient = false;
    circle.smooth = true;
    rings.add(makeNode("dragline-ring", circle, m));
  }
  group.add(std::move(rings));
  return group;
}

std::vector<std::pair<Vector2d, Vector2d>> dragLineLabelAvoid(const core::AlignedDiagram& a, double stroke) {
  std::vector<std::pair<Vector2d, Vector2d>> out;
  // Crossing numbers keep clear of the rings as of the strokes ...
  const std::vector<Vector3d> centres = alignedCrossingPoints(a);
  const double r = dragRingRadius(centres, 0.3 * stroke, 2.5 * stroke) + 0.3 * stroke;
  for (const Vector3d& c : centres) out.push_back({c.head<2>(), Vector2d(r, r)});
  // ... and of the line where it reaches past the string: boxes a stroke apart along it.
  const auto [p0, p1] = dragLineEnds(a);
  const int n = static_cast<int>(std::ceil((p1 - p0).norm() / stroke));
  for (int i = 0; i <= n; ++i) {
    const Vector3d q = p0 + (p1 - p0) * (static_cast<double>(i) / std::max(n, 1));
    out.push_back({q.head<2>(), Vector2d::Constant(0.6 * stroke)});
  }
  return out;
}

}  // namespace knot::render
