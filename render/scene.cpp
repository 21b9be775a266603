#include "render/scene.hpp"

#include "render/tessellate.hpp"

namespace knot::render {

using Eigen::Vector3d;

namespace {

void extendBall(Eigen::AlignedBox3d& box, const Eigen::Affine3d& xf, const Vector3d& p, double r) {
  const Vector3d q = xf * p;
  const double s = r * xf.linear().norm() / std::sqrt(3.0);
  box.extend(q - Vector3d::Constant(s));
  box.extend(q + Vector3d::Constant(s));
}

}  // namespace

Eigen::AlignedBox3d sceneBounds(const Scene& scene) {
  Eigen::AlignedBox3d box;
  forEachVisible(scene.root, Eigen::Affine3d::Identity(), [&](const Node& node, const Eigen::Affine3d& xf) {
    if (const auto* d = std::get_if<DiagramNode>(&node.kind)) {
      for (const auto& v : d->diagram.vertices) box.extend(xf * Vector3d(v.x(), v.y(), 0));
    } else if (const auto* r = std::get_if<RopeNode>(&node.kind)) {
      const double rad = ropeRadius(*r);
      for (const auto& p : r->points) extendBall(box, xf, p, rad);
    } else if (const auto* f = std::get_if<FingersNode>(&node.kind)) {
      const double size = fingerSize(*f);
      for (std::size_t i = 0; i < f->tips.size(); ++i) {
        Vector3d dir = i < f->directions.size() ? f->directions[i] : Vector3d::UnitZ();
        dir = dir.norm() > 0 ? dir.normalized() : Vector3d::UnitZ();
        extendBall(box, xf, f->tips[i], size);
        extendBall(box, xf, f->tips[i] + dir * size * 4.5, size * 1.1);
      }
    } else if (const auto* fx = std::get_if<FixturesNode>(&node.kind)) {
      for (const Post& p : fx->posts) {
        extendBall(box, xf, p.base, p.radius);
        extendBall(box, xf, p.base + Vector3d(0, 0, p.height), p.radius);
      }
      for (const Rod& rd : fx->rods) {
        extendBall(box, xf, rd.a, rd.radius);
        extendBall(box, xf, rd.b, rd.radius);
      }
    } else if (const auto* m = std::get_if<MarkersNode>(&node.kind)) {
      for (const auto& p : m->points) box.extend(xf * p);
    }
  });
  return box;
}

}  // namespace knot::render
