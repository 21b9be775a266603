#include "render/tessellate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "test_scenes.hpp"

namespace knot::render {
namespace {

// One id per vertex, the same for vertices at the same position.
std::vector<std::uint32_t> welded(const TriMesh& m) {
  std::map<std::array<float, 3>, std::uint32_t> weld;
  std::vector<std::uint32_t> id(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const auto& p = m.positions[i];
    id[i] = weld.emplace(std::array<float, 3>{p.x(), p.y(), p.z()}, std::uint32_t(weld.size())).first->second;
  }
  return id;
}

// Every edge (vertices welded by position) belongs to exactly two triangles.
bool watertight(const TriMesh& m) {
  const std::vector<std::uint32_t> id = welded(m);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t t = 0; t < m.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = id[m.indices[3 * t + k]], b = id[m.indices[3 * t + (k + 1) % 3]];
      if (a == b) return false;
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [e, n] : edges)
    if (n != 2) return false;
  return true;
}

// Closed and wound counter-clockwise seen from outside, as a renderer that culls back
// faces needs: every directed edge (vertices welded by position) once, and its reverse
// once, and a positive enclosed volume.
bool closedOutward(const TriMesh& m) {
  const std::vector<std::uint32_t> id = welded(m);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  double volume = 0;
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    const Eigen::Vector3d a = m.positions[m.indices[3 * t]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[3 * t + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[3 * t + 2]].cast<double>();
    volume += a.dot(b.cross(c)) / 6;
    for (int k = 0; k < 3; ++k) ++directed[{id[m.indices[3 * t + k]], id[m.indices[3 * t + (k + 1) % 3]]}];
  }
  for (const auto& [e, n] : directed) {
    const auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1) return false;
  }
  return volume > 0;
}

TEST(TessellateTest, StraightTubeHasTwoRingsAndCaps) {
  TubeOptions o;
  o.radius = 0.1;
  o.sides = 12;
  const TriMesh m = tubeMesh({{0, 0, 0}, {1, 0, 0}}, o);
  EXPECT_EQ(m.vertexCount(), 2u * 12 + 2u * 13);
  EXPECT_EQ(m.triangleCount(), 2u * 12 + 2u * 12);
  EXPECT_TRUE(watertight(m));
  for (std::size_t i = 0; i < 24; ++i) EXPECT_NEAR(Eigen::Vector2f(m.positions[i].y(), m.positions[i].z()).norm(), 0.1f, 1e-6);
}

TEST(TessellateTest, SharperBendsGetMoreRings) {
  TubeOptions o;
  o.radius = 0.05;
  o.sides = 8;
  o.angleTolerance = 10;
  const auto gentle = tubeCenterLine({{0, 0, 0}, {1, 0, 0}, {2, 0.2, 0}}, o);
  const auto sharp = tubeCenterLine({{0, 0, 0}, {1, 0, 0}, {0.2, 0.6, 0}}, o);
  EXPECT_LT(gentle.points.size(), sharp.points.size());
  // A straight run costs nothing between its end rings.
  const auto straight = tubeCenterLine({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, o);
  EXPECT_EQ(straight.points.size(), 4u);
}

TEST(TessellateTest, PolygonalTubeKeepsSharpCornersNearTheVertex) {
  TubeOptions o;
  o.radius = 0.02;
  const auto cl = tubeCenterLine({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, o);
  double nearest = 1e9;
  for (const auto& p : cl.points) nearest = std::min(nearest, (p - Eigen::Vector3d(1, 0, 0)).norm());
  EXPECT_LT(nearest, 0.02);  // the fillet hugs the corner (about one radius)
  for (std::size_t i = 1; i < cl.along.size(); ++i) EXPECT_GE(cl.along[i], cl.along[i - 1]);
}

TEST(TessellateTest, HairpinsStillReachTheirVertex) {
  // A 170 degree turn: the centre line passes within one tube radius of the vertex, so a
  // finger pressing on the vertex touches the rope.
  TubeOptions o;
  o.radius = 0.05;
  const double a = 175 * 3.14159265358979323846 / 180;
  const Eigen::Vector3d v(1, 0, 0);
  const auto cl = tubeCenterLine({{0, 0, 0}, v, v + Eigen::Vector3d(std::cos(a), std::sin(a), 0)}, o);
  double nearest = 1e9;
  for (const auto& p : cl.points) nearest = std::min(nearest, (p - v).norm());
  EXPECT_LE(nearest, o.radius * 1.0001);
  TubeOptions w = o;
  w.sides = 8;
  EXPECT_EQ(tubeMesh({{0, 0, 0}, v, v + Eigen::Vector3d(std::cos(a), std::sin(a), 0)}, w).triangleCount() % 8, 0u);
}

TEST(TessellateTest, SmoothTubePassesThroughTheVertices) {
  TubeOptions o;
  o.smooth = true;
  const std::vector<Eigen::Vector3d> chain{{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0}};
  const auto cl = tubeCenterLine(chain, o);
  EXPECT_GT(cl.points.size(), 8u);
  for (const auto& v : chain) {
    double best = 1e9;
    for (const auto& p : cl.points) best = std::min(best, (p - v).norm());
    EXPECT_LT(best, 0.1);
  }
}

TEST(TessellateTest, LiftTubeIsWatertightWithGradient) {
  const auto lift = test::simpleLift(test::overhandDiagram(), 0.5);
  TubeOptions o;
  o.radius = 0.05;
  o.sides = 10;
  o.gradient = true;
  o.startColor = Color::hex(0x0000ff);
  o.endColor = Color::hex(0xff0000);
  const TriMesh m = tubeMesh(lift.vertices, o);
  EXPECT_TRUE(watertight(m));
  ASSERT_EQ(m.colors.size(), m.vertexCount());
  EXPECT_GT(m.colors.front().b, 0.9f);
  EXPECT_GT(m.colors.back().r, 0.9f);
}

TEST(TessellateTest, AdaptiveSidesFollowScreenSize) {
  EXPECT_EQ(adaptiveSides(0.5), 8);
  EXPECT_GT(adaptiveSides(10), adaptiveSides(4));
  EXPECT_EQ(adaptiveSides(15), 18);
  EXPECT_EQ(adaptiveSides(30), 26);
  EXPECT_EQ(adaptiveSides(1000), 40);
  // The fewest sides whose polygon stays within a quarter pixel of the circle.
  constexpr double kPi = 3.14159265358979323846;
  auto sagitta = [&](double r, int s) { return r * (1 - std::cos(kPi / s)); };
  for (double r = 0.5; r < 200; r *= 1.07) {
    const int s = sidesForSilhouette(r);
    EXPECT_LE(sagitta(r, s), kSilhouettePixels) << r;
    if (s > 3) {
      EXPECT_GT(sagitta(r, s - 1), kSilhouettePixels) << r;
    }
    const int a = adaptiveSides(r);
    EXPECT_EQ(a % 2, 0) << r;
    if (a < 40) {
      EXPECT_LE(sagitta(r, a), kSilhouettePixels) << r;
    }
  }
}

TEST(TessellateTest, AdaptiveRingAnglesFollowScreenSize) {
  // As for the sides: the coarsest turn per ring at a sharp bend whose polygon stays within
  // a quarter pixel of the fillet's arc on its outer wall (2.5 tube radii from the centre).
  constexpr double kPi = 3.14159265358979323846;
  auto sagitta = [&](double rPixels, double degrees) { return 2.5 * rPixels * (1 - std::cos(degrees * kPi / 360)); };
  EXPECT_NEAR(adaptiveRingAngle(7.1), 360.0 / 19, 1e-12);  // the double coin's orbit at 1280x720
  EXPECT_NEAR(adaptiveRingAngle(15), 360.0 / 28, 1e-12);
  EXPECT_NEAR(adaptiveRingAngle(30), 360.0 / 39, 1e-12);
  EXPECT_DOUBLE_EQ(adaptiveRingAngle(0.1), 45.0);
  EXPECT_DOUBLE_EQ(adaptiveRingAngle(1e6), 4.0);
  for (double r = 0.5; r < 200; r *= 1.07) {
    const double a = adaptiveRingAngle(r);
    const int n = int(std::lround(360 / a));
    EXPECT_NEAR(360.0 / n, a, 1e-12) << r;  // a whole number of rings a turn
    if (n > 8 && n < 90) {
      EXPECT_LE(sagitta(r, a), kSilhouettePixels + 1e-12) << r;
      EXPECT_GT(sagitta(r, 360.0 / (n - 1)), kSilhouettePixels) << r;  // and no finer
    }
    EXPECT_LE(adaptiveRingAngle(r * 1.07), a) << r;
  }
  // A bend of a tube drawn at that angle has as many rings as the angle asks for.
  TubeOptions o;
  o.radius = 0.05;
  o.sides = 8;
  o.caps = false;
  o.angleTolerance = adaptiveRingAngle(7.1);
  const std::vector<Eigen::Vector3d> bend = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  const CenterLine line = tubeCenterLine(bend, o);
  EXPECT_EQ(line.points.size(), 2u + 1u + std::size_t(std::ceil(90 / o.angleTolerance - 1e-9)));
}

TEST(TessellateTest, LitMeshesAreClosedAndWoundOutward) {
  // The renderer culls their back faces (DrawMesh::closed): a mesh wound the other way
  // round, or with a hole, would lose faces one can see.
  TubeOptions o;
  o.radius = 0.05;
  o.sides = 14;
  EXPECT_TRUE(closedOutward(tubeMesh({{0, 0, 0}, {1, 0, 0}}, o)));
  // Bends, among them a hairpin whose fillet folds the inner wall through itself.
  const std::vector<Eigen::Vector3d> bent = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {0.2, 1.02, 0}, {1.1, 1.05, 0.3}};
  EXPECT_TRUE(closedOutward(tubeMesh(bent, o)));
  o.smooth = true;
  EXPECT_TRUE(closedOutward(tubeMesh(bent, o)));
  EXPECT_TRUE(closedOutward(sphereMesh({0, 0, 0}, 1, 12, 20)));
  EXPECT_TRUE(closedOutward(cylinderMesh({0, 0, 0}, {0, 0, 2}, 0.3, 20)));
  for (int level = 0; level < kFingertipLevels; ++level) {
    auto m = fingertipMesh(level);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_TRUE(closedOutward(m.value())) << level;
  }
  FingersNode f;
  f.tips = {{0, 0, 0}, {1, 0, 0}};
  f.directions = {{0, 0, 1}, {1, 1, 1}};
  for (FingerShape shape : {FingerShape::Fingertip, FingerShape::Sphere}) {
    f.shape = shape;
    auto m = fingersMesh(f, 0.1, 0);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_TRUE(closedOutward(m.value()));
  }
  FixturesNode fx;
  fx.posts.push_back({{0, 0, 0}, 0.5, 0.05});
  fx.rods.push_back({{0, 0, 0.3}, {1, 0, 0.3}, 0.02});
  EXPECT_TRUE(closedOutward(fixturesMesh(fx)));
}

TEST(TessellateTest, SphereAndCylinderAreWatertight) {
  EXPECT_TRUE(watertight(sphereMesh({0, 0, 0}, 1, 8, 12)));
  EXPECT_TRUE(watertight(cylinderMesh({0, 0, 0}, {0, 0, 2}, 0.3, 9)));
}

TEST(TessellateTest, FingertipAssetLoadsAndIsClosed) {
  auto m = fingertipMesh();
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_GT(m->triangleCount(), 500u);
  EXPECT_TRUE(watertight(m.value()));
  // Pad at the origin, finger along +z, radius about 1.
  float zmin = 1e9f, zmax = -1e9f, xmax = 0;
  for (const auto& p : m->positions) zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z()), xmax = std::max(xmax, p.x());
  EXPECT_NEAR(zmin, 0.0f, 1e-5);
  EXPECT_GT(zmax, 4.0f);
  EXPECT_NEAR(xmax, 1.08f, 0.02);
}

TEST(TessellateTest, FingertipLevelsAreTheSameShapeWithFewerTriangles) {
  const std::size_t triangles[kFingertipLevels] = {896, 292, 116};
  for (int level = 0; level < kFingertipLevels; ++level) {
    auto m = fingertipMesh(level);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->triangleCount(), triangles[level]) << level;
    EXPECT_TRUE(watertight(m.value())) << level;
    // The same extent: pad at the origin, top at 4.5, widest at 1.08.
    float zmin = 1e9f, zmax = -1e9f, xmax = 0;
    for (const auto& p : m->positions)
      zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z()), xmax = std::max(xmax, p.x());
    EXPECT_NEAR(zmin, 0.0f, 1e-5) << level;
    EXPECT_NEAR(zmax, 4.5f, 1e-5) << level;
    EXPECT_NEAR(xmax, 1.08f, 1e-5) << level;
  }
  // The level follows the radius on screen, as the rope's sides do (sidesForSilhouette:
  // within a quarter pixel of the circle); large fingertips keep the full mesh.
  EXPECT_EQ(fingertipLevel(40), 0);
  EXPECT_EQ(fingertipLevel(13.1), 0);
  EXPECT_EQ(fingertipLevel(13.0), 1);
  EXPECT_EQ(fingertipLevel(5.2), 1);
  EXPECT_EQ(fingertipLevel(5.1), 2);
  EXPECT_EQ(fingertipLevel(0), 2);
  FingersNode f;
  f.tips = {{0, 0, 0}, {1, 0, 0}};
  auto coarse = fingersMesh(f, 0.1, 2);
  ASSERT_TRUE(coarse.ok());
  EXPECT_EQ(coarse->triangleCount(), 2 * 116u);
}

TEST(TessellateTest, FingersAreOrientedAlongTheirDirections) {
  FingersNode f;
  f.tips = {{1, 2, 3}};
  f.directions = {{1, 0, 0}};
  f.shape = FingerShape::Sphere;
  auto m = fingersMesh(f, 0.5);
  ASSERT_TRUE(m.ok());
  float xmin = 1e9f;
  for (const auto& p : m->positions) xmin = std::min(xmin, p.x());
  EXPECT_NEAR(xmin, 1.0f, 1e-5);  // the sphere touches the tip and lies along +x
}

}  // namespace
}  // namespace knot::render
