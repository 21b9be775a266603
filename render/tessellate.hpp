#pragma once
// Triangle meshes built from scene nodes (no GL): tubes along chains with adaptive
// tessellation, spheres, cylinders and the fingertip asset.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "render/scene.hpp"

namespace knot::render {

// An indexed triangle mesh with per-vertex normals and optional per-vertex colours.
struct TriMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Color> colors;             // empty, or one per vertex
  std::vector<std::uint32_t> indices;    // three per triangle, counter-clockwise outside

  std::size_t vertexCount() const { return positions.size(); }
  std::size_t triangleCount() const { return indices.size() / 3; }
  // Appends `m` transformed by `xf` (normals by its linear part's inverse transpose).
  void append(const TriMesh& m, const Eigen::Affine3d& xf = Eigen::Affine3d::Identity());
  // Gives every vertex the colour `c` (fills colors).
  void paint(const Color& c);
};

// A mesh with a name and a material (one exported object).
struct NamedMesh {
  std::string name;
  TriMesh mesh;
  Material material;
};

// Degrees of turning per ring of a tube where nothing asks for fewer or more (exports,
// smoothed curves, the centre line that fingers are placed on).
constexpr double kDefaultAngleTolerance = 8.0;

// How a tube is tessellated.
struct TubeOptions {
  double radius = 0.02;
  int sides = 16;               // vertices around the tube
  bool smooth = false;          // Catmull-Rom through the vertices instead of sharp bends
  double angleTolerance = kDefaultAngleTolerance;  // degrees of turning per ring, at bends and along curves
  bool caps = true;             // flat discs at both ends
  bool gradient = false;        // per-vertex colour from startColor to endColor
  Color startColor, endColor;
};

// Centre line samples of a chain: for sharp bends, straight runs joined by short fillet
// arcs of 1.5 tube radii; for smooth, a centripetal Catmull-Rom spline. Sampled so
// consecutive samples turn by at most `angleTolerance` degrees (adaptive tessellation).
struct CenterLine {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> tangents;  // unit tangent at each sample
  std::vector<double> along;              // arc-length share of the original chain, 0 … 1
};
CenterLine tubeCenterLine(const std::vector<Eigen::Vector3d>& chain, const TubeOptions& options);

// A tube along a chain (rotation-minimising frames, so it does not twist).
TriMesh tubeMesh(const std::vector<Eigen::Vector3d>& chain, const TubeOptions& options);

// The tube radius a rope node uses (its own, or 1.2 % of the chain's diameter).
double ropeRadius(const RopeNode& rope);
// The degrees per ring a rope node uses where there is no screen to fit (exports, the centre
// line fingers are placed on): its own, or kDefaultAngleTolerance.
double ropeAngleTolerance(const RopeNode& rope);

// How far, in pixels, a tube's or fingertip's polygon may depart from its circle on
// screen (the silhouette and the shading are then as the true circle's to within one
// sample of 4x MSAA).
constexpr double kSilhouettePixels = 0.25;

// The fewest vertices around a circle of `radiusPixels` on screen whose polygon departs
// from it by at most kSilhouettePixels (3 at least): r (1 - cos(pi / s)) <= 0.25 px.
int sidesForSilhouette(double radiusPixels);

// Sides around a tube whose radius covers `radiusPixels` on screen: sidesForSilhouette,
// rounded up to even, between 8 and 40 (18 at 15 px, 26 at 30 px).
int adaptiveSides(double radiusPixels);

// Degrees of turning per ring at the sharp bends of a tube whose radius covers
// `radiusPixels` on screen: the most whose polygon departs from the fillet's arc by at most
// kSilhouettePixels on its outer wall, 2.5 tube radii from the fillet's centre (fillets
// have 1.5 tube radii or less): 2.5 r (1 - cos(a / 2)) <= 0.25 px. Rounded down to 360 / n
// for a whole n (so it changes seldom in an animation), between 4 and 45 degrees
// (about 19 at 7 px, 13 at 15 px, 9 at 30 px).
double adaptiveRingAngle(double radiusPixels);

// A UV sphere.
TriMesh sphereMesh(const Eigen::Vector3d& center, double radius, int rings = 12, int segments = 20);
// A capped cylinder from a to b.
TriMesh cylinderMesh(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int sides = 20);

// The fingertip asset (assets/fingertip.ply, embedded at build time, read with assimp):
// tip at the origin, the finger along +z, radius 1. Levels of detail 1 and 2 are the same
// fingertip with fewer triangles (assets/fingertip-lod1.ply, -lod2.ply: 24, 16 and 10
// vertices around, 896, 292 and 116 triangles).
core::Result<TriMesh> fingertipMesh(int level = 0);
constexpr int kFingertipLevels = 3;

// The level of detail of a fingertip whose radius covers `radiusPixels` on screen: the
// coarsest with at least sidesForSilhouette vertices around it, as for the rope
// (adaptiveSides): the full mesh above 13.0 px, level 1 down to 5.1 px, level 2 below.
int fingertipLevel(double radiusPixels);

// The fingertip radius a fingers node uses (its own, or 2.2 % of its tips' diameter).
double fingerSize(const FingersNode& fingers);

// The world-space mesh of a fingers node: each marker scaled by `size`, its tip at the
// contact point, pointing back along its direction; fingertips at level of detail `level`.
core::Result<TriMesh> fingersMesh(const FingersNode& fingers, double size, int level = 0);

// The mesh of a fixtures node.
TriMesh fixturesMesh(const FixturesNode& fixtures, int sides = 20);

}  // namespace knot::render
