#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

#include "render/scene.hpp"

namespace knot::render {

using Eigen::Matrix4d;
using Eigen::Vector3d;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Unit vector from the target toward the eye.
Vector3d backward(const Camera& c) {
  const double az = c.azimuthDeg * kDeg, el = c.elevationDeg * kDeg;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

// Camera basis: right, up, back (toward the eye).
void basis(const Camera& c, Vector3d& right, Vector3d& up, Vector3d& back) {
  back = backward(c);
  Vector3d worldUp = Vector3d::UnitZ();
  if (std::abs(c.elevationDeg) > 89.9) {
    // Looking straight down (or up): the screen's up is the horizontal direction of view.
    const double az = c.azimuthDeg * kDeg;
    worldUp = Vector3d(-std::cos(az), -std::sin(az), 0) * (c.elevationDeg > 0 ? 1 : -1);
  }
  right = worldUp.cross(back).normalized();
  up = back.cross(right);
}
}  // namespace

Vector3d Camera::eye() const { return target + distance * backward(*this); }

Matrix4d Camera::viewMatrix() const {
  Vector3d r, u, b;
  basis(*this, r, u, b);
  const Vector3d e = eye();
  Matrix4d m = Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = b.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = -b.dot(e);
  return m;
}

Matrix4d Camera::projectionMatrix(double aspect, double depthRadius) const {
  const double R = std::max(depthRadius, 1e-6);
  Matrix4d m = Matrix4d::Zero();
  if (projection == Projection::Perspective) {
    const double n = std::max({distance - R, 0.01 * R, 1e-5});
    const double f = std::max(distance + R, n * 1.01);
    const double t = 1.0 / std::tan(fovYDeg * kDeg / 2);
    m(0, 0) = t / aspect;
    m(1, 1) = t;
    m(2, 2) = -(f + n) / (f - n);
    m(2, 3) = -2 * f * n / (f - n);
    m(3, 2) = -1;
  } else {
    const double n = distance - R, f = distance + R;
    const double h = orthoHeight / 2, w = h * aspect;
    m(0, 0) = 1 / w;
    m(1, 1) = 1 / h;
    m(2, 2) = -2 / (f - n);
    m(2, 3) = -(f + n) / (f - n);
    m(3, 3) = 1;
  }
  return m;
}

Camera fitToScene(const Camera& camera, const Scene& scene, double aspect, double margin) {
  return fitToBalls(camera, sceneBalls(scene), aspect, margin);
}

Camera fitToBalls(const Camera& camera, const std::vector<BoundingBall>& balls, double aspect, double margin) {
  if (balls.empty()) return camera;
  Camera c = camera;
  Vector3d r, u, b;
  basis(c, r, u, b);
  // Extents of the geometry along the camera's right and up axes.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  Eigen::AlignedBox3d box;
  for (const BoundingBall& s : balls) {
    x0 = std::min(x0, s.center.dot(r) - s.radius), x1 = std::max(x1, s.center.dot(r) + s.radius);
    y0 = std::min(y0, s.center.dot(u) - s.radius), y1 = std::max(y1, s.center.dot(u) + s.radius);
    box.extend(s.center);
  }
  const Vector3d center = box.center();
  // Centre the projected extent on the screen.
  c.target = center + r * ((x0 + x1) / 2 - center.dot(r)) + u * ((y0 + y1) / 2 - center.dot(u));
  if (c.projection == Projection::Orthographic) {
    c.orthoHeight = std::max({(y1 - y0), (x1 - x0) / aspect, 1e-9}) * margin;
    c.distance = std::max(box.diagonal().norm() * 2, 1e-6);
    return c;
  }
  // Perspective: the nearest distance at which every ball is inside the frustum, then
  // one recentring pass on the projected extent.
  const double ty = std::tan(c.fovYDeg * kDeg / 2), tx = ty * aspect;
  for (int pass = 0; pass < 2; ++pass) {
    double d = 1e-6;
    for (const BoundingBall& s : balls) {
      const Vector3d q = s.center - c.target;
      const double z = q.dot(b);
      d = std::max({d, z + (std::abs(q.dot(r)) + s.radius) * margin / tx + s.radius,
                    z + (std::abs(q.dot(u)) + s.radius) * margin / ty + s.radius});
    }
    c.distance = d;
    if (pass == 1) break;
    // Shift the target so the projected extent is centred (perspective makes near parts
    // look larger than far ones).
    const Vector3d eye = c.eye();
    double sx0 = 1e300, sx1 = -1e300, sy0 = 1e300, sy1 = -1e300;
    for (const BoundingBall& s : balls) {
      const Vector3d q = s.center - eye;
      const double depth = std::max(-q.dot(b), 1e-9);
      sx0 = std::min(sx0, q.dot(r) / depth), sx1 = std::max(sx1, q.dot(r) / depth);
      sy0 = std::min(sy0, q.dot(u) / depth), sy1 = std::max(sy1, q.dot(u) / depth);
    }
    const double dt = (c.target - eye).norm();
    c.target += r * ((sx0 + sx1) / 2 * dt) + u * ((sy0 + sy1) / 2 * dt);
  }
  return c;
}

Camera enclose(const Camera& camera, const Scene& scene, double aspect, double margin) {
  Camera c = camera;
  Vector3d r, u, b;
  basis(c, r, u, b);
  const double ty = std::tan(c.fovYDeg * kDeg / 2), tx = ty * aspect;
  for (const BoundingBall& s : sceneBalls(scene)) {
    const Vector3d q = s.center - c.target;
    const double x = std::abs(q.dot(r)) + s.radius, y = std::abs(q.dot(u)) + s.radius;
    if (c.projection == Projection::Orthographic) {
      c.orthoHeight = std::max({c.orthoHeight, 2 * y * margin, 2 * x * margin / aspect});
      continue;
    }
    const double z = q.dot(b);
    c.distance = std::max({c.distance, z + x * margin / tx + s.radius, z + y * margin / ty + s.radius});
  }
  return c;
}

Vector3d projectToPixels(const Matrix4d& viewProj, const Vector3d& p, int w, int h) {
  const Eigen::Vector4d clip = viewProj * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  const double iw = std::abs(clip.w()) > 1e-300 ? 1.0 / clip.w() : 0.0;
  return {(clip.x() * iw + 1) * 0.5 * w, (1 - clip.y() * iw) * 0.5 * h, clip.z() * iw};
}

}  // namespace knot::render
