#pragma once
// Frame assembly, GL-free: a scene and a camera become the draw lists of one frame
// (tessellated meshes, screen-space lines, markers, laid-out text) that a render back end
// draws. The assembler keeps what it tessellated, keyed by the node's content, so a rope,
// finger or fixture that did not change between frames of an animation is not
// tessellated again (Magnum's MeshTools beside its GL code is the model).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"
#include "render/tessellate.hpp"
#include "render/text.hpp"

namespace knot::render {

// Vertex of the line program: a screen-space quad along a world segment.
struct LineVertex {
  float pos[3], other[3], side, color[4];
};
// Vertex of the marker program: a screen-space disc or ring.
struct MarkerVertex {
  float center[3], corner[2], color[4], shape[4];  // shape: radius, ring width, pixel offset x, y
};
// Vertex of the text program, in pixels.
struct TextVertex {
  float pixel[2], uv[2], color[4];
};

// Lines of one width.
struct LineBatch {
  std::size_t firstIndex, count;
  float width;
};

// A lit or flat mesh and where it goes.
struct DrawMesh {
  std::shared_ptr<const TriMesh> mesh;
  Eigen::Affine3d model = Eigen::Affine3d::Identity();
  Material material;
  std::string node;      // the scene node it came from
  bool outline = false;  // a rope whose silhouette gets the outline (Effects::outline)
  // A closed surface wound counter-clockwise seen from outside (capped tubes, fingertips,
  // spheres, fixtures): its back faces are never seen from outside, so the renderer culls
  // them when it draws the mesh opaque.
  bool closed = false;
  // With shadows, look the shadow up at each vertex and interpolate it, instead of at every
  // pixel: for meshes whose vertices lie a few pixels apart on screen wherever they are
  // drawn (the fingertips, whose level of detail follows their size on screen), on which
  // that interpolation loses nothing a viewer sees, while the lookup at every pixel costs
  // several times over on their small triangles (docs/performance.md). Only for a closed
  // mesh drawn opaque: a vertex does not know which side of its surface is seen.
  bool vertexShadows = false;
};

// The shadow map of a frame (Effects::shadows): an orthographic view along the key
// light that holds every lit mesh and the ground beneath them.
struct ShadowSetup {
  Eigen::Matrix4d lightViewProj = Eigen::Matrix4d::Identity();  // world -> light clip space
  Eigen::Vector3d toLight = Eigen::Vector3d::UnitZ();           // world, unit, toward the light
  double depthSpan = 1;     // world units the light's depth range [0, 1] spans
  double texelWorld = 0.01; // world size of one texel of the map
  // Occluders closer than this (world units) above a point darken it more and with a
  // sharper edge (contact darkening): a few rope radii.
  double contactRange = 0.1;
  int size = 2048;          // texels per side
  float strength = 0.42f;   // Effects::shadowStrength
};

// The ground that receives shadows: a square at height z, centred on `center` (x, y),
// and within it the part shadows can fall on (`area`, x and y: where the lit meshes'
// bounds cast along the key light, with room for the penumbra), the only part drawn.
struct GroundPlane {
  double z = 0;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double halfExtent = 1;
  Eigen::AlignedBox2d area;  // empty: the whole square
  // The ground's shadows are shaded at every layerScale-th pixel across and down, then
  // read back filtered (1: at every pixel). Coarser where the thinnest rope is wide on
  // screen (kGroundLayerRopePixels): its shadow is then many pixels wide, and soft.
  int layerScale = 1;
};

// The rope radius on screen (pixels) from which the ground's shadows are shaded at half
// the picture's resolution (GroundPlane::layerScale 2): a rope's shadow is then at least
// four texels of the layer wide.
inline constexpr double kGroundLayerRopePixels = 4.0;

// The text of one glyph size, laid out in pixels.
struct TextBatch {
  int pixelSize = 0;
  const FontAtlas* atlas = nullptr;  // owned by the assembler
  std::vector<TextVertex> vertices;
  std::vector<std::uint32_t> indices;
};

// One label as laid out: its text, pen start and size, in pixels.
struct FrameLabel {
  std::string text;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // centre of the text
  int pixelSize = 0;
  Color color;
};

// Matrices, depth range and pixel scale of a frame.
struct FrameCamera {
  Eigen::Matrix4d view, proj, viewProj;
  double depthRadius = 1;
  double ppu = 1;  // on-screen pixels per world unit at the target
  int width = 1, height = 1;
  bool orthographic = false;
  Camera source;  // the camera the frame was assembled for
};

// Everything a frame draws, in drawing order: lines, the shadows on the ground, flat
// meshes, lit meshes (their outline first), markers, badges, then text.
struct Frame {
  FrameCamera camera;
  Lights lights;
  Effects effects;
  std::optional<ShadowSetup> shadow;  // set when the scene asks for shadows and has lit meshes
  std::optional<GroundPlane> ground;  // where shadows fall (with `shadow`)
  std::vector<DrawMesh> flat, lit;
  std::vector<LineVertex> lines;
  std::vector<std::uint32_t> lineIdx;
  std::vector<LineBatch> lineBatches;
  std::vector<MarkerVertex> markers;
  std::vector<std::uint32_t> markerIdx;
  std::vector<MarkerVertex> badges;  // discs behind badge labels
  std::vector<std::uint32_t> badgeIdx;
  std::vector<TextBatch> text;       // by glyph size, ascending
  std::vector<FrameLabel> labels;    // every label drawn
};

// Assembles frames, caching tessellations across calls.
class FrameAssembler {
 public:
  FrameAssembler();
  ~FrameAssembler();
  FrameAssembler(const FrameAssembler&) = delete;
  FrameAssembler& operator=(const FrameAssembler&) = delete;

  // The frame of `scene` seen through `camera` in a width×height image.
  core::Result<Frame> assemble(const Scene& scene, const Camera& camera, int width, int height);

  // Meshes of the last frame tessellated anew and taken from the cache.
  struct CacheStats {
    std::size_t built = 0, reused = 0;
  };
  const CacheStats& lastStats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Where the key light's shadow map looks from and what it holds (GL-free, so tests can
// check it): the lit meshes seen along the key light (Lights::key is in view space; it is
// raised to at least 55 degrees above the ground so shadows stay short), with the ground
// in its depth range. Its resolution follows what the casters cover on screen
// (shadowMapSize). Empty without lit meshes.
// Texels of the shadow map across the casters for each pixel they cover on screen, and
// the step its side is rounded up to (so that it changes size seldom in an animation).
inline constexpr double kShadowTexelsPerPixel = 1.6;
inline constexpr int kShadowMapStep = 128;

// The side of the shadow map: kShadowTexelsPerPixel texels for each pixel that the
// casters' extent across the light (`across`, world units) covers on screen where it is
// nearest the eye, rounded up to kShadowMapStep; at least 512, and at most the image's
// larger side times kShadowTexelsPerPixel rounded up to a power of two (the size for
// casters that fill the picture), itself at most 4096.
int shadowMapSize(const Eigen::AlignedBox3d& casters, const GroundPlane& ground, const Camera& camera, double across,
                  int imageWidth, int imageHeight);

std::optional<ShadowSetup> shadowSetup(const std::vector<DrawMesh>& lit, const Lights& lights, const Camera& camera,
                                       const GroundPlane& ground, double contactRange, int imageWidth,
                                       int imageHeight);

// The triangle meshes (diagram strokes, then lit meshes) a w×h frame of the scene draws, in
// world coordinates, tessellated exactly as a frame is (no GL needed). For the
// benchmark's floor program, the mesh export and tests.
core::Result<std::vector<NamedMesh>> frameMeshes(const Scene& scene, const Camera& camera, int width, int height);

}  // namespace knot::render
