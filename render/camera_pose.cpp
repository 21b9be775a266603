#include "render/camera_pose.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/LU>

namespace knot::render {

Camera cameraFromPose(const core::CameraPose& pose, Projection projection, double orthoHeight) {
  Camera c;
  c.projection = projection;
  c.target = pose.target;
  c.azimuthDeg = pose.azimuth;
  c.elevationDeg = pose.elevation;
  c.distance = pose.distance;
  c.fovYDeg = pose.fov;
  c.orthoHeight = orthoHeight;
  return c;
}

core::CameraPose poseFromCamera(const Camera& c) {
  core::CameraPose p;
  p.azimuth = c.azimuthDeg;
  p.elevation = c.elevationDeg;
  p.distance = c.distance;
  p.target = c.target;
  p.fov = c.fovYDeg;
  return p;
}

double fitDistance(const Scene& scene, const core::CameraPose& pose, double aspect, double margin) {
  const Eigen::AlignedBox3d box = sceneBounds(scene);
  if (box.isEmpty()) return pose.distance;
  // The camera's basis from its view matrix: rows are right, up and back.
  core::CameraPose unit = pose;
  unit.distance = 1;
  const Eigen::Matrix4d view = cameraFromPose(unit).viewMatrix();
  const Eigen::Vector3d r = view.block<1, 3>(0, 0).transpose(), u = view.block<1, 3>(1, 0).transpose(),
                        b = view.block<1, 3>(2, 0).transpose();
  const double ty = std::tan(pose.fov * 3.14159265358979323846 / 360), tx = ty * aspect;
  double d = 1e-6;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d q = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - pose.target;
    const double z = q.dot(b);
    d = std::max({d, z + std::abs(q.dot(r)) * margin / tx, z + std::abs(q.dot(u)) * margin / ty});
  }
  return d;
}

Label screenLabel(const Camera& camera, int w, int h, double x, double y, std::string text, float pixelSize) {
  const double aspect = double(w) / h;
  const Eigen::Matrix4d vp = camera.projectionMatrix(aspect, std::max(camera.distance, 1e-6)) * camera.viewMatrix();
  const Eigen::Vector4d t = vp * camera.target.homogeneous();
  const double zNdc = t.z() / t.w();
  const Eigen::Vector4d ndc(2 * x / w - 1, 1 - 2 * y / h, zNdc, 1);
  const Eigen::Vector4d world = vp.inverse() * ndc;
  Label l;
  l.position = world.head<3>() / world.w();
  l.text = std::move(text);
  l.pixelSize = pixelSize;
  return l;
}

}  // namespace knot::render
