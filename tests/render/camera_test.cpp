#include "render/camera.hpp"

#include <gtest/gtest.h>

#include "render/scene.hpp"

namespace knot::render {
namespace {

Scene boxScene() {
  Scene s;
  RopeNode r;
  r.points = {{-1, -0.5, 0}, {2, 0.5, 0.3}, {0.5, 1.5, -0.2}};
  r.radius = 0.05;
  s.root.add(makeNode("rope", r));
  return s;
}

void expectInside(const Camera& c, const Scene& s, double aspect) {
  const Eigen::Matrix4d vp = c.projectionMatrix(aspect, 10) * c.viewMatrix();
  for (const BoundingBall& b : sceneBalls(s)) {
    const auto p = projectToPixels(vp, b.center, 400, 300);
    EXPECT_GE(p.x(), -1e-6);
    EXPECT_LE(p.x(), 400 + 1e-6);
    EXPECT_GE(p.y(), -1e-6);
    EXPECT_LE(p.y(), 300 + 1e-6);
  }
}

TEST(CameraTest, FitToSceneKeepsAllGeometryInView) {
  const Scene s = boxScene();
  for (double az : {-60.0, 30.0, 145.0})
    for (double el : {10.0, 35.0, 80.0}) {
      Camera c;
      c.azimuthDeg = az;
      c.elevationDeg = el;
      expectInside(fitToScene(c, s, 4.0 / 3.0), s, 4.0 / 3.0);
      c.projection = Projection::Orthographic;
      expectInside(fitToScene(c, s, 4.0 / 3.0), s, 4.0 / 3.0);
    }
}

TEST(CameraTest, FitToSceneFillsTheFrame) {
  // Tight: some geometry comes within 15 % of the image border (margin 1.1).
  const Scene s = boxScene();
  Camera c;
  c = fitToScene(c, s, 4.0 / 3.0);
  const Eigen::Matrix4d vp = c.projectionMatrix(4.0 / 3.0, 10) * c.viewMatrix();
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const BoundingBall& b : sceneBalls(s)) {
    const auto p = projectToPixels(vp, b.center, 400, 300);
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  EXPECT_TRUE(x1 - x0 > 0.7 * 400 || y1 - y0 > 0.7 * 300) << x0 << " " << x1 << " " << y0 << " " << y1;
}

TEST(CameraTest, TopViewShowsXRightAndYUp) {
  Camera c;
  c.projection = Projection::Orthographic;
  c.azimuthDeg = -90;
  c.elevationDeg = 90;
  c.orthoHeight = 4;
  const Eigen::Matrix4d vp = c.projectionMatrix(1, 5) * c.viewMatrix();
  const auto o = projectToPixels(vp, {0, 0, 0}, 100, 100);
  const auto x = projectToPixels(vp, {1, 0, 0}, 100, 100);
  const auto y = projectToPixels(vp, {0, 1, 0}, 100, 100);
  EXPECT_NEAR(o.x(), 50, 1e-9);
  EXPECT_NEAR(x.x(), 75, 1e-9);
  EXPECT_NEAR(y.y(), 25, 1e-9);  // pixel rows run down
}

TEST(CameraTest, OrbitMovesTheEyeAroundTheTarget) {
  Camera c;
  c.target = {1, 2, 3};
  c.distance = 5;
  for (double az : {0.0, 90.0, 200.0}) {
    c.azimuthDeg = az;
    EXPECT_NEAR((c.eye() - c.target).norm(), 5, 1e-12);
  }
  c.azimuthDeg = 0;
  c.elevationDeg = 0;
  EXPECT_NEAR(c.eye().x(), 6, 1e-12);
}

}  // namespace
}  // namespace knot::render
