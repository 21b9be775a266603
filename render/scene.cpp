#include "render/scene.hpp"

#include "render/tessellate.hpp"

namespace knot::render {

using Eigen::Vector3d;

namespace {

void addBall(std::vector<BoundingBall>& out, const Eigen::Affine3d& xf, const Vector3d& p, double r) {
  out.push_back({xf * p, r * xf.linear().norm() / std::sqrt(3.0)});
}

}  // namespace

std::vector<BoundingBall> sceneBalls(const Scene& scene) {
  std::vector<BoundingBall> out;
  forEachVisible(scene.root, Eigen::Affine3d::Identity(), [&](const Node& node, const Eigen::Affine3d& xf) {
    if (const auto* d = std::get_if<DiagramNode>(&node.kind)) {
      for (const auto& v : d->diagram.vertices) addBall(out, xf, Vector3d(v.x(), v.y(), 0), 0);
    } else if (const auto* r = std::get_if<RopeNode>(&node.kind)) {
      const double rad = ropeRadius(*r);
      for (const auto& p : r->points) addBall(out, xf, p, rad);
    } else if (const auto* f = std::get_if<FingersNode>(&node.kind)) {
      const double size = fingerSize(*f);
      for (std::size_t i = 0; i < f->tips.size(); ++i) {
        Vector3d dir = i < f->directions.size() ? f->directions[i] : Vector3d::UnitZ();
        dir = dir.norm() > 0 ? dir.normalized() : Vector3d::UnitZ();
        addBall(out, xf, f->tips[i] + dir * size, size * 1.1);
        addBall(out, xf, f->tips[i] + dir * size * 3.5, size * 1.1);
      }
    } else if (const auto* fx = std::get_if<FixturesNode>(&node.kind)) {
      for (const Post& p : fx->posts) {
        addBall(out, xf, p.base, p.radius);
        addBall(out, xf, p.base + Vector3d(0, 0, p.height), p.radius);
      }
      for (const Rod& rd : fx->rods) {
        addBall(out, xf, rd.a, rd.radius);
        addBall(out, xf, rd.b, rd.radius);
      }
    } else if (const auto* m = std::get_if<MarkersNode>(&node.kind)) {
      for (const auto& p : m->points) addBall(out, xf, p, 0);
    } else if (const auto* a = std::get_if<AxesNode>(&node.kind)) {
      // The origin and the tips, with room for the x/y/z labels.
      addBall(out, xf, Vector3d::Zero(), 0);
      for (int k = 0; k < 3; ++k) addBall(out, xf, Vector3d::Unit(k) * a->length, a->labels ? 0.12 * a->length : 0.0);
    }
  });
  return out;
}

Eigen::AlignedBox3d sceneBounds(const Scene& scene) {
  Eigen::AlignedBox3d box;
  for (const BoundingBall& b : sceneBalls(scene)) {
    box.extend(b.center - Vector3d::Constant(b.radius));
    box.extend(b.center + Vector3d::Constant(b.radius));
  }
  return box;
}

}  // namespace knot::render
