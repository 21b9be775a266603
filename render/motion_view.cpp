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

// Half the side of the square the grid covers around the stage's bounds (before its
// rounding to whole cells).
double gridExtent(const Eigen::AlignedBox3d& box, double r) {
  return 0.6 * std::max(box.sizes().x(), box.sizes().y()) + 4 * r;
}

void addGrid(Node& root, const MotionStage& stage, const ViewOptions& o) {
  const Eigen::AlignedBox3d& box = stage.bounds;
  if (box.isEmpty()) return;
  const double r = stage.ropeRadius;
  const double floor = std::min(box.min().z(), stage.floorZ) - 3 * r;
  if (o.grid) {
    GridNode g;
    const double extent = gridExtent(box, r);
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

FollowFraming::Instant& FollowFraming::instant(double u) const {
  if (memo_->instants.size() > 1024) memo_->instants.clear();
  return memo_->instants[u];
}

void FollowFraming::forget() const {
  std::lock_guard<std::mutex> lock(memo_->mutex);
  memo_->instants.clear();
}

Camera FollowFraming::followCamera(double t, const MotionStage& stage, const ViewOptions& view, const Camera& direction,
                                   double aspect) const {
  if (!motion_) return direction;
  ViewOptions o = view;
  o.grid = o.axes = false;
  std::vector<BoundingBall> balls;
  std::lock_guard<std::mutex> lock(memo_->mutex);
  for (double u : times(t)) {
    std::optional<std::vector<BoundingBall>>& b = instant(u).balls[o.fingers ? 1 : 0];
    if (!b) b = sceneBalls(motionScene(motion_->at(u), stage, o));
    balls.insert(balls.end(), b->begin(), b->end());
  }
  return fitToBalls(direction, balls, aspect);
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

namespace {

// framing=work comes no closer than this share of the distance that shows the work so far,
// nor closer than kLeastOfWhole of the distance that shows the whole work.
constexpr double kLeastShare = 0.6;
constexpr double kLeastOfWhole = 0.25;
// framing=work averages its fits over this many seconds either side of an instant.
constexpr double kWorkWindow = 1.5;
// framing=work's distance (or orthographic height) changes by at most this share of
// itself a second (exp(0.6 / 30) − 1 ≈ 2 % a frame at 30 fps), looking this many seconds
// ahead and back for the room the work will need or needed.
constexpr double kWorkZoomRate = 0.6;
constexpr double kWorkZoomReach = 3.0;

bool sameFit(const Camera& a, const Camera& b) {
  return a.projection == b.projection && a.azimuthDeg == b.azimuthDeg && a.elevationDeg == b.elevationDeg &&
         a.fovYDeg == b.fovYDeg;
}

}  // namespace

Camera FollowFraming::workCamera(double t, const MotionStage& stage, const Camera& direction, double aspect,
                                 double margin) const {
  if (!motion_) return direction;
  const double d = motion_->duration();
  t = std::clamp(t, 0.0, d);
  std::lock_guard<std::mutex> lock(memo_->mutex);
  // The fit of instant t, then its distance raised to the slope-limited envelope of the
  // fits of the grid instants within kWorkZoomReach: log D(t) = max over u of
  // log D_u − kWorkZoomRate·|t − u|. D(t) is never under t's own fit (everything it
  // encloses stays in the picture), and it changes by at most kWorkZoomRate of itself a
  // second, so the camera backs off ahead of a link swinging wide instead of racing it.
  Camera c = workFit(t, stage, direction, aspect, margin);
  const bool ortho = c.projection == Projection::Orthographic;
  auto size = [&](const Camera& k) { return ortho ? k.orthoHeight : k.distance; };
  double logSize = std::log(std::max(size(c), 1e-300));
  for (double k = std::ceil((t - kWorkZoomReach) / step_); k * step_ <= t + kWorkZoomReach; k += 1) {
    const double u = k * step_;
    if (u < 0 || u > d) continue;
    Camera fu;
    const Instant& at = instant(u);
    if (at.fit && sameFit(at.fit->direction, direction) && at.fit->aspect == aspect && at.fit->margin == margin) {
      fu = at.fit->camera;
    } else {
      fu = workFit(u, stage, direction, aspect, margin);
      instant(u).fit = Instant::Fit{direction, aspect, margin, fu};  // workFit may have cleared the memo
    }
    logSize = std::max(logSize, std::log(std::max(size(fu), 1e-300)) - kWorkZoomRate * std::abs(t - u));
  }
  (ortho ? c.orthoHeight : c.distance) = std::exp(logSize);
  return c;
}

Camera FollowFraming::workFit(double t, const MotionStage& stage, const Camera& direction, double aspect,
                              double margin) const {
  const double d = motion_->duration();
  const double w = kWorkWindow;
  // The instants: the grid of step_ within the window, and the motion's two ends when
  // they are inside it.
  std::vector<double> us;
  for (double k = std::ceil((t - w) / step_); k * step_ <= t + w; k += 1)
    if (k * step_ >= 0 && k * step_ <= d) us.push_back(k * step_);
  for (double end : {0.0, d})
    if (std::abs(end - t) < w &&
        std::none_of(us.begin(), us.end(), [end](double u) { return std::abs(u - end) <= 1e-12; }))
      us.push_back(end);
  // Never closer than kLeastOfWhole of the distance that shows the whole work.
  const Eigen::AlignedBox3d& work = stage.work.isEmpty() ? stage.bounds : stage.work;
  auto boxCamera = [&](const Eigen::AlignedBox3d& box) {
    std::vector<Vector3d> corners;
    for (int i = 0; i < 8; ++i) corners.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    return fitToScene(direction, pointsScene(std::move(corners), stage.ropeRadius), aspect, margin);
  };
  const Camera whole = boxCamera(work);
  const bool ortho = direction.projection == Projection::Orthographic;
  Vector3d target = Vector3d::Zero();
  double distance = 0, height = 0, total = 0;
  for (double u : us) {
    const double weight = 1 - std::abs(t - u) / w;
    if (!(weight > 0)) continue;
    Instant& at = instant(u);
    if (!at.focus) at.focus = workFocus(*motion_, u, stage);
    std::vector<Vector3d> points = *at.focus;
    if (points.empty()) points = {stage.bounds.min(), stage.bounds.max()};
    const Camera c = fitToScene(direction, pointsScene(std::move(points), stage.ropeRadius), aspect, margin);
    // The work so far (what the state shows of it), and the camera that shows it all: no
    // closer than kLeastShare of that, so that what moves is seen with what it joins.
    if (!at.sofar) {
      Eigen::AlignedBox3d box;
      for (const Vector3d& p : workPoints(motion_->at(u), stage)) box.extend(p);
      at.sofar = box;
    }
    Eigen::AlignedBox3d sofar = *at.sofar;
    if (sofar.isEmpty()) sofar = work;
    const Camera all = boxCamera(sofar);
    const double dist = std::max({c.distance, kLeastShare * all.distance, kLeastOfWhole * whole.distance});
    const double high = std::max({c.orthoHeight, kLeastShare * all.orthoHeight, kLeastOfWhole * whole.orthoHeight});
    // The closer the camera, the further its target may stray from the centre of the work
    // so far: not at all when it shows all of it, and never so far that it looks past its
    // edge.
    const double share = ortho ? std::max(0.0, 1 - high / std::max(all.orthoHeight, 1e-12))
                               : std::max(0.0, 1 - dist / std::max(all.distance, 1e-12));
    const Vector3d half = share * sofar.sizes() / 2;
    const Vector3d aim = c.target.cwiseMax(all.target - half).cwiseMin(all.target + half);
    target += weight * aim;
    distance += weight * dist;
    height += weight * high;
    total += weight;
  }
  if (!(total > 0)) return direction;
  Camera c = direction;
  c.target = target / total;
  c.distance = distance / total;
  c.orthoHeight = height / total;
  // Then the work in view (workInView) is brought inside the picture: that of the grid
  // instants within one step of t in full, that of instants further off in part (a weight
  // falling linearly to nothing at the window's edges), so that the camera glides, never
  // jumps, when a finger grips or the string rises over the work. Each instant whose work
  // in view the average does not enclose draws the target towards the centre of that
  // work (fully when the average is aimed so far off that enclosing it about the average's
  // target would need more than twice the room the centred fit needs), and the camera
  // moves back, never closer, by the weighted room that each instant needs beyond the
  // average's.
  const bool orthoView = c.projection == Projection::Orthographic;
  const double base = orthoView ? c.orthoHeight : c.distance;
  auto size = [&](const Camera& k) { return orthoView ? k.orthoHeight : k.distance; };
  struct InView {
    double weight;
    Scene scene;
  };
  std::vector<InView> views;
  for (double u : us) {
    const double off = std::abs(t - u);
    const double weight = off <= step_ ? 1.0 : std::max(0.0, (w - off) / (w - step_));
    if (!(weight > 0)) continue;
    Instant& at = instant(u);
    if (!at.inView) at.inView = workInView(motion_->at(u), stage);
    Scene s = pointsScene(*at.inView, stage.ropeRadius);
    if (!s.root.children.empty()) views.push_back({weight, std::move(s)});
  }
  auto bare = [&](const Vector3d& aim) {
    Camera k = c;
    k.target = aim;
    k.distance = 1e-6;
    k.orthoHeight = 1e-9;
    return k;
  };
  Vector3d shift = Vector3d::Zero();
  double pull = 0;
  for (const InView& v : views) {
    const double around = size(enclose(bare(c.target), v.scene, aspect, margin));
    if (!(around > base)) continue;
    const Camera centred = fitToScene(c, v.scene, aspect, margin);
    const double s = v.weight * std::clamp((around - base) / std::max(base, 1e-12), 0.0, 1.0);
    shift += s * (centred.target - c.target);
    pull += s;
  }
  c.target += shift / std::max(1.0, pull);
  double need = base;
  for (const InView& v : views)
    need = std::max(need, base + v.weight * std::max(0.0, size(enclose(bare(c.target), v.scene, aspect, margin)) - base));
  (orthoView ? c.orthoHeight : c.distance) = need;
  return c;
}

Scene pointsScene(std::vector<Vector3d> points, double r) {
  Scene s;
  s.root.name = "points";
  if (points.empty()) return s;
  RopeNode rope;
  rope.points = std::move(points);
  rope.radius = r;
  s.root.add(makeNode("points", rope));
  return s;
}

namespace {

// The part of segment ab inside `box` (Liang–Barsky), if any.
bool clipSegment(const Eigen::AlignedBox3d& box, const Vector3d& a, const Vector3d& b, Vector3d& pa, Vector3d& pb) {
  double t0 = 0, t1 = 1;
  const Vector3d d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-300) {
      if (a[k] < box.min()[k] || a[k] > box.max()[k]) return false;
      continue;
    }
    double ta = (box.min()[k] - a[k]) / d[k], tb = (box.max()[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  pa = a + t0 * d;
  pb = a + t1 * d;
  return true;
}

}  // namespace

namespace {

// workPoints (fixtures whole) and workInView (fixtures clipped to the work box too).
std::vector<Vector3d> workPointsOf(const core::MotionState& s, const MotionStage& stage, bool clipFixtures) {
  std::vector<Vector3d> out;
  const Eigen::AlignedBox3d& box = stage.work;
  if (box.isEmpty()) return out;
  auto clipped = [&](const Vector3d& p, const Vector3d& q) {
    Vector3d a, b;
    if (!clipSegment(box, p, q, a, b)) return;
    out.push_back(a);
    out.push_back(b);
  };
  for (std::size_t i = 0; i + 1 < s.chain.size(); ++i) clipped(s.chain[i], s.chain[i + 1]);
  const double r = stage.ropeRadius;
  for (const core::FingerState& f : s.fingers)
    if (f.holding && box.contains(f.pos)) {
      out.push_back(f.pos);
      out.push_back(f.pos + Vector3d(0, 0, 6 * r));
    }
  for (const core::Fixture& x : s.fixtures) {
    if (clipFixtures) {
      clipped(x.a, x.b);
    } else {
      out.push_back(x.a);
      out.push_back(x.b);
    }
  }
  return out;
}

}  // namespace

std::vector<Vector3d> workPoints(const core::MotionState& s, const MotionStage& stage) {
  return workPointsOf(s, stage, false);
}

std::vector<Vector3d> workInView(const core::MotionState& s, const MotionStage& stage) {
  return workPointsOf(s, stage, true);
}

namespace {

// The fingers of `s` over the work that moved or gripped or let go since (or until)
// state `o`: their positions and marker tops, into `moved`.
void movedFingers(const core::MotionState& s, const core::MotionState& o, double eps, double r,
                  const Eigen::AlignedBox3d& box, std::vector<Vector3d>& moved) {
  for (const core::FingerState& f : s.fingers) {
    if (!box.contains(f.pos)) continue;
    const auto other = std::find_if(o.fingers.begin(), o.fingers.end(), [&](const core::FingerState& g) { return g.id == f.id; });
    const bool same = other != o.fingers.end() && other->holding == f.holding && (other->pos - f.pos).norm() <= eps;
    if (same || !(f.holding || (other != o.fingers.end() && other->holding))) continue;
    moved.push_back(f.pos);
    moved.push_back(f.pos + Vector3d(0, 0, 6 * r));
  }
}

}  // namespace

std::vector<Vector3d> workFocus(const core::Motion& motion, double u, const MotionStage& stage) {
  const core::MotionState s = motion.at(u);
  const Eigen::AlignedBox3d& box = stage.work;
  if (box.isEmpty()) return workPoints(s, stage);
  const double d = motion.duration(), r = stage.ropeRadius;
  const double dt = 0.3, eps = r;
  const core::MotionState before = motion.at(std::max(0.0, u - dt)), after = motion.at(std::min(d, u + dt));
  // The string where it moves: points along it (inside the work box) that are more than a
  // rope radius from the string a moment before or after. The string sliding along its own
  // line does not count: what is seen does not change there.
  Eigen::AlignedBox3d moving;
  const double spacing = std::max(2 * r, box.sizes().head<2>().maxCoeff() / 200);
  for (std::size_t i = 0; i + 1 < s.chain.size(); ++i) {
    Vector3d a, b;
    if (!clipSegment(box, s.chain[i], s.chain[i + 1], a, b)) continue;
    const int n = std::max(1, int(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k <= n; ++k) {
      const Vector3d p = a + (b - a) * (double(k) / n);
      const bool moves = (before.chain.size() >= 2 && (nearestOnPolyline(before.chain, p) - p).norm() > eps) ||
                         (after.chain.size() >= 2 && (nearestOnPolyline(after.chain, p) - p).norm() > eps);
      if (moves) moving.extend(p);
    }
  }
  std::vector<Vector3d> fingers;
  movedFingers(s, before, eps, r, box, fingers);
  movedFingers(s, after, eps, r, box, fingers);
  for (const Vector3d& p : fingers) moving.extend(p);
  if (moving.isEmpty()) return workPoints(s, stage);
  std::vector<Vector3d> out;
  for (int i = 0; i < 8; ++i) out.push_back(moving.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  return out;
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
  // The work: the knotted string and the posts it is laid around (not the rods, which
  // reach past the knot), grown a little.
  for (const Vector3d& p : motion.at(knotted).chain) stage.work.extend(p);
  for (double t : times)
    for (const core::Fixture& x : motion.at(t).fixtures)
      if (x.kind == core::Fixture::Kind::Post) {
        stage.work.extend(x.a);
        stage.work.extend(x.b);
      }
  const Vector3d room = stage.work.sizes() / 8 + Vector3d::Constant(4 * r);
  stage.work.min() -= room;
  stage.work.max() += room;
  for (double t : times) {
    const core::MotionState s = motion.at(t);
    for (const Vector3d& p : s.chain)
      if (near.contains(p)) stage.bounds.extend(p);
    for (const core::FingerState& f : s.fingers)
      if (near.contains(f.pos)) {
        stage.bounds.extend(f.pos);
        stage.bounds.extend(f.pos + Vector3d(0, 0, 6 * r));
      }
  }
  // The floor: the lowest point, over the sampled instants and 32 instants a second, of
  // what lies over the ground where shadows fall (the grid's square, widened as the frame
  // assembly widens it for shadows), so that nothing passes through the ground that is
  // drawn (the grid lies 3 rope radii lower, which covers what moves between two
  // instants). The long straight string of the start may run below it further out: the
  // ground then stays under the knot, where its shadows tell the depth.
  const double half = 1.6 * gridExtent(stage.bounds, r) + 2 * r;
  Eigen::AlignedBox3d ground(Vector3d(stage.bounds.center().x() - half, stage.bounds.center().y() - half, -1e300),
                             Vector3d(stage.bounds.center().x() + half, stage.bounds.center().y() + half, 1e300));
  stage.floorZ = focus.min().z();
  auto lower = [&](const core::MotionState& s) {
    for (std::size_t i = 0; i + 1 < s.chain.size(); ++i) {
      Vector3d a, b;
      if (clipSegment(ground, s.chain[i], s.chain[i + 1], a, b)) stage.floorZ = std::min({stage.floorZ, a.z(), b.z()});
    }
    if (s.chain.size() == 1 && ground.contains(s.chain[0])) stage.floorZ = std::min(stage.floorZ, s.chain[0].z());
    for (const core::FingerState& f : s.fingers)
      if (ground.contains(f.pos)) stage.floorZ = std::min(stage.floorZ, f.pos.z());
    for (const core::Fixture& x : s.fixtures) stage.floorZ = std::min({stage.floorZ, x.a.z(), x.b.z()});
  };
  for (int n = 0; n / 32.0 < motion.duration(); ++n) lower(motion.at(n / 32.0));
  for (double t : times) lower(motion.at(t));
  return stage;
}

Scene motionScene(const core::MotionState& state, const MotionStage& stage, const ViewOptions& o) {
  Scene s;
  s.root.name = "motion-view";
  s.effects = viewEffects(o);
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
