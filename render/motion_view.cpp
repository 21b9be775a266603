#include "render/motion_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/tessellate.hpp"

namespace knot::render {

using Eigen::Vector3d;

namespace {

// Sample instants of a motion: evenly spaced, plus each phase's start and end.
std::vector<double> sampleTimes(const core::Motion& m, int samples) {
  std::vector<double> t;
  const double d = m.duration();
  const int n = std::max(2, samples);
  for (int i = 0; i < n; ++i) t.push_back(d * i / (n - 1));
  double start = 0;
  for (const core::MotionPhase& p : m.phases) {
    t.push_back(start);
    start += p.duration;
    t.push_back(std::min(start, d));
  }
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

// The point of a polyline nearest to p.
Vector3d nearestOnPolyline(const std::vector<Vector3d>& line, const Vector3d& p) {
  Vector3d best = line.empty() ? p : line.front();
  double bestD = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vector3d d = line[i + 1] - line[i];
    const double len2 = d.squaredNorm();
    const double u = len2 > 0 ? std::clamp((p - line[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Vector3d q = line[i] + u * d;
    if ((q - p).squaredNorm() < bestD) bestD = (q - p).squaredNorm(), best = q;
  }
  return best;
}

Material fingerMaterial(FingerShape shape, bool holding) {
  Material m;
  if (holding)
    m.color = shape == FingerShape::Fingertip ? Color::hex(0xe3b89a) : Color::hex(0x8a99b0);
  else
    m.color = Color::hex(0xb9bdc4);
  m.specular = 0.15f;
  m.shininess = 16;
  m.rim = 0.3f;
  return m;
}

Material fixtureMaterial() {
  Material m;
  m.color = Color::hex(0x7d8590);
  m.specular = 0.5f;
  m.shininess = 60;
  return m;
}

void addGrid(Node& root, const MotionStage& stage, const ViewOptions& o) {
  const Eigen::AlignedBox3d& box = stage.bounds;
  if (box.isEmpty()) return;
  const double r = stage.ropeRadius;
  const double floor = std::min(box.min().z(), stage.floorZ) - 3 * r;
  if (o.grid) {
    GridNode g;
    const double extent = 0.6 * std::max(box.sizes().x(), box.sizes().y()) + 4 * r;
    const double raw = 2 * extent / 16;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    g.spacing = raw <= p ? p : raw <= 2 * p ? 2 * p : raw <= 5 * p ? 5 * p : 10 * p;
    g.halfExtent = std::ceil(extent / g.spacing) * g.spacing;
    Node n = makeNode("grid", g);
    n.transform.translate(Vector3d(box.center().x(), box.center().y(), floor));
    root.add(std::move(n));
  }
  if (o.axes) {
    AxesNode a;
    a.length = 0.3 * std::max(box.sizes().x(), box.sizes().y());
    Node n = makeNode("axes", a);
    n.transform.translate(Vector3d(box.min().x(), box.min().y(), floor));
    root.add(std::move(n));
  }
}

}  // namespace

Eigen::AlignedBox3d stateBounds(const core::MotionState& s, double r) {
  Eigen::AlignedBox3d box;
  for (const Vector3d& p : s.chain) box.extend(p);
  for (const core::FingerState& f : s.fingers) {
    box.extend(f.pos);
    box.extend(f.pos + Vector3d(0, 0, 6 * r));
  }
  for (const core::Fixture& x : s.fixtures) {
    box.extend(x.a);
    box.extend(x.b);
  }
  if (!box.isEmpty()) {
    box.min() -= Vector3d::Constant(r);
    box.max() += Vector3d::Constant(r);
  }
  return box;
}

FollowFraming::FollowFraming(const core::Motion& motion, double window, double perSecond) {
  if (!(motion.duration() > 0)) return;
  motion_ = std::make_shared<const core::Motion>(motion);
  window_ = std::max(window, 0.0);
  step_ = 1 / std::max(perSecond, 1e-6);
}

std::vector<double> FollowFraming::times(double t) const {
  if (!motion_) return {};
  const double d = motion_->duration();
  t = std::clamp(t, 0.0, d);
  const double w = std::min(window_, d - t);
  const double a = std::max(0.0, t - w), b = std::min(d, t + w);
  std::vector<double> out = {a, t, b};
  for (double k = std::floor(a / step_) + 1; k * step_ < b; k += 1)
    if (k * step_ > a) out.push_back(k * step_);
  return out;
}

Eigen::AlignedBox3d FollowFraming::box(double t) const {
  Eigen::AlignedBox3d out;
  for (double u : times(t)) out.extend(stateBounds(motion_->at(u), motion_->ropeRadius));
  return out;
}

Scene FollowFraming::scene(double t, const MotionStage& stage, const ViewOptions& view) const {
  ViewOptions o = view;
  o.grid = o.axes = false;
  Scene s;
  s.root.name = "follow";
  for (double u : times(t))
    for (Node& n : motionScene(motion_->at(u), stage, o).root.children) s.root.add(std::move(n));
  return s;
}

Scene boxScene(const Eigen::AlignedBox3d& b, double r) {
  Scene s;
  s.root.name = "box";
  if (b.isEmpty()) return s;
  RopeNode box;
  for (int corner : {0, 1, 3, 2, 6, 7, 5, 4}) box.points.push_back(b.corner(Eigen::AlignedBox3d::CornerType(corner)));
  box.radius = r;
  s.root.add(makeNode("box", box));
  return s;
}

MotionStage motionStage(const core::Motion& motion, int samples) {
  MotionStage stage;
  stage.ropeRadius = motion.ropeRadius;
  const double r = motion.ropeRadius;
  const std::vector<double> times = sampleTimes(motion, samples);
  // The focus: the knotted string, and every fixture the motion uses. The
  // straight string of the start (or, untangling, of the end) is as long as the whole
  // string, so it is left to run out of the picture; of the other states, what comes
  // near the focus (within a quarter of its size on each side), fingers included, is
  // kept in view.
  // Untangling starts from the knot and ends with a long straight string: its focus is
  // the knot it starts from.
  Eigen::AlignedBox3d focus;
  const double knotted = motion.finalIsUnknot ? 0.0 : motion.duration();
  for (const Vector3d& p : motion.at(knotted).chain) focus.extend(p);
  for (double t : times)
    for (const core::Fixture& x : motion.at(t).fixtures) {
      focus.extend(x.a);
      focus.extend(x.b);
    }
  if (focus.isEmpty()) return stage;
  stage.follow = FollowFraming(motion);
  Eigen::AlignedBox3d near = focus;
  const Vector3d grow = 0.25 * focus.sizes() + Vector3d::Constant(4 * r);
  near.min() -= grow;
  near.max() += grow;
  stage.bounds = focus;
  // The floor: the lowest point over the sampled instants and 32 instants a second (the
  // grid lies 3 rope radii lower, which covers what moves between two of them).
  stage.floorZ = focus.min().z();
  auto lower = [&stage](const core::MotionState& s) {
    for (const Vector3d& p : s.chain) stage.floorZ = std::min(stage.floorZ, p.z());
    for (const core::FingerState& f : s.fingers) stage.floorZ = std::min(stage.floorZ, f.pos.z());
    for (const core::Fixture& x : s.fixtures) stage.floorZ = std::min({stage.floorZ, x.a.z(), x.b.z()});
  };
  for (int n = 0; n / 32.0 < motion.duration(); ++n) lower(motion.at(n / 32.0));
  for (double t : times) {
    const core::MotionState s = motion.at(t);
    lower(s);
    for (const Vector3d& p : s.chain)
      if (near.contains(p)) stage.bounds.extend(p);
    for (const core::FingerState& f : s.fingers)
      if (near.contains(f.pos)) {
        stage.bounds.extend(f.pos);
        stage.bounds.extend(f.pos + Vector3d(0, 0, 6 * r));
      }
  }
  return stage;
}

Scene motionScene(const core::MotionState& state, const MotionStage& stage, const ViewOptions& o) {
  Scene s;
  s.root.name = "motion-view";
  const double r = stage.ropeRadius;
  if (state.chain.size() >= 2) {
    RopeNode rope;
    rope.points = state.chain;
    rope.radius = r;
    rope.gradient = o.ropeGradient;
    rope.smooth = false;
    s.root.add(makeNode("rope", rope, Material{}));
  }
  if (o.fingers && !state.fingers.empty()) {
    // Each finger comes down from above, tilted outward from the stage's centre so that
    // neighbouring fingers do not hide one another. A holding finger touches the rope at
    // its grip; a released one waits three radii above.
    const Vector3d c = stage.bounds.isEmpty() ? Vector3d(Vector3d::Zero()) : Vector3d(stage.bounds.center());
    const double span = stage.bounds.isEmpty() ? 1.0 : std::max(stage.bounds.diagonal().head<2>().norm(), 1e-9);
    TubeOptions tube;
    tube.radius = r;
    const CenterLine line = state.chain.size() >= 2 ? tubeCenterLine(state.chain, tube) : CenterLine{};
    FingersNode held, free;
    held.shape = free.shape = o.fingerShape;
    held.size = free.size = 1.2 * r;
    for (const core::FingerState& f : state.fingers) {
      Vector3d out = f.pos - c;
      out.z() = 0;
      const double share = std::min(1.0, out.norm() / (span / 2));
      Vector3d dir = Vector3d::UnitZ();
      if (out.norm() > 1e-12) dir += out.normalized() * 0.45 * share;
      dir.normalize();
      FingersNode& node = f.holding ? held : free;
      // The tube bends through short fillets, so at a sharp vertex the rope passes near
      // (not through) the grip: a holding finger presses where the tube passes closest.
      const Vector3d grip = f.holding && !line.points.empty() ? nearestOnPolyline(line.points, f.pos) : f.pos;
      node.tips.push_back(grip + dir * (f.holding ? r : 4 * r));
      node.directions.push_back(dir);
    }
    if (!held.tips.empty()) s.root.add(makeNode("fingers", held, fingerMaterial(o.fingerShape, true)));
    if (!free.tips.empty()) s.root.add(makeNode("fingers-released", free, fingerMaterial(o.fingerShape, false)));
  }
  FixturesNode fixtures;
  for (const core::Fixture& x : state.fixtures) {
    const Vector3d d = x.b - x.a;
    const bool vertical = d.head<2>().norm() <= 1e-9 * std::max(1.0, d.norm());
    if (x.kind == core::Fixture::Kind::Post && vertical) {
      Post p;
      p.base = d.z() >= 0 ? x.a : x.b;
      p.height = std::abs(d.z());
      p.radius = x.radius;
      fixtures.posts.push_back(p);
    } else {
      fixtures.rods.push_back(Rod{x.a, x.b, x.radius});
    }
  }
  if (!fixtures.posts.empty() || !fixtures.rods.empty())
    s.root.add(makeNode("fixtures", fixtures, fixtureMaterial()));
  addGrid(s.root, stage, o);
  return s;
}

Scene motionBoundsScene(const core::Motion&, const MotionStage& stage, const ViewOptions& o) {
  Scene s;
  s.root.name = "motion-bounds";
  // The stage as a rope along its box's edges: sceneBounds then gives the stage.
  if (!stage.bounds.isEmpty()) {
    Scene box = boxScene(stage.bounds, stage.ropeRadius);
    for (Node& n : box.root.children) s.root.add(std::move(n));
  }
  addGrid(s.root, stage, o);
  return s;
}

}  // namespace knot::render
