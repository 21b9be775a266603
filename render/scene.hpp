#pragma once
// The scene graph: plain data, no GL. The renderer builds GPU buffers from it, and the same
// scene exports to meshes (mesh_export.hpp) and SVG (svg_export.hpp) without a context.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <variant>
#include <vector>

#include "core/diagram/diagram.hpp"

namespace knot::render {

// Linear RGBA colour, components in [0, 1].
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
  // From 0xRRGGBB.
  static Color hex(unsigned rgb, float alpha = 1.0f) {
    return {((rgb >> 16) & 255) / 255.0f, ((rgb >> 8) & 255) / 255.0f, (rgb & 255) / 255.0f, alpha};
  }
  bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
};

// The colour a share t (0 … 1, clamped) of the way from a to b.
inline Color mixColor(const Color& a, const Color& b, double t) {
  const float s = static_cast<float>(t < 0 ? 0 : t > 1 ? 1 : t);
  return {a.r + (b.r - a.r) * s, a.g + (b.g - a.g) * s, a.b + (b.b - a.b) * s, a.a + (b.a - a.a) * s};
}

// Surface appearance of a node's geometry.
struct Material {
  Color color = Color::hex(0xc8553d);  // base colour (rope, fixtures, strokes)
  float ambient = 0.28f;               // ambient share of the base colour
  float diffuse = 0.72f;               // key-light diffuse weight
  float specular = 0.30f;              // key-light Blinn-Phong highlight weight
  float shininess = 40.0f;             // highlight exponent
  float rim = 0.45f;                   // rim-light weight (silhouette brightening)
  bool lit = true;                     // false: flat colour (diagram strokes, grid lines)
};

// A text label anchored at a point of its node; drawn in screen pixels, always facing
// the viewer.
struct Label {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // anchor, node coordinates
  Eigen::Vector3d offsetDirection = Eigen::Vector3d::Zero();  // node-space direction to move the text
  float offsetPixels = 0;                              // ... by this many pixels on screen
  std::string text;
  float pixelSize = 16;                                // glyph height in pixels
  Color color = Color::hex(0x202020);
  bool badge = false;            // draw a disc behind the text (crossing numbers)
  Color badgeColor = Color::hex(0xffffff);
  Color badgeRing = Color::hex(0x404040);
};

// How a diagram node is drawn (also used by the SVG export).
struct DiagramStyle {
  double strokeWidth = 0;          // in diagram units; 0 = 1.4 % of the diagram's diameter
  double gapMargin = 0.9;          // clearance each side of the over strand, in stroke widths
  bool crossingLabels = true;      // crossing numbers beside each crossing
  bool cellLabels = false;         // A, B, C, ... in the interior cells (paper §2.2)
  bool highlightExterior = false;  // exterior crossings and knot paths (paper §2.2) in colour
  bool gradient = false;           // colour runs from startColor to endColor along the string
  bool endMarkers = true;          // small discs at the two ends of the string
  Color strokeColor = Color::hex(0x1b1b1b);
  Color startColor = Color::hex(0x2a6fdb);
  Color endColor = Color::hex(0xd9352b);
  Color exteriorColor = Color::hex(0xe08a00);
  Color labelColor = Color::hex(0x1b1b1b);
  float labelPixelSize = 18;       // crossing and cell label size in pixels (SVG: user units)
  // Boxes (centre, half size, in diagram units) that crossing labels keep clear of, as of
  // marks drawn over the diagram (the drag line's rings).
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> labelAvoid;
};

// The 2D knot diagram, drawn in its plane (z = 0 of the node) as a printed knot diagram:
// thick strokes with a gap where the string passes under.
struct DiagramNode {
  core::Diagram diagram;
  DiagramStyle style;
};

// A tube along a 3D chain (the lift), polygonal or smoothed.
struct RopeNode {
  std::vector<Eigen::Vector3d> points;  // the chain, in string order
  double radius = 0;                    // tube radius; 0 = 1.2 % of the chain's diameter
  bool smooth = false;                  // false: sharp bends at vertices, as in the paper's figures
  bool gradient = true;                 // colour runs from startColor to endColor along the string
  Color startColor = Color::hex(0x2a6fdb);
  Color endColor = Color::hex(0xd9352b);
  int sides = 0;                        // sides of the tube; 0 = adaptive (from on-screen size)
  // Degrees per ring at most, at bends and on smoothed curves; 0 = adaptive: at sharp bends
  // from the tube's size on screen (adaptiveRingAngle), else kDefaultAngleTolerance.
  double angleTolerance = 0;
};

// The shape of a finger marker.
enum class FingerShape {
  Fingertip,  // the fingertip mesh of assets/fingertip.ply
  Sphere,     // a plain sphere
};

// One marker per grasp vertex (paper §3: fingers immobilise the string at vertices).
struct FingersNode {
  std::vector<Eigen::Vector3d> tips;        // where the fingertips touch the string
  std::vector<Eigen::Vector3d> directions;  // from the tip back along the finger; empty = +z
  FingerShape shape = FingerShape::Fingertip;
  double size = 0;                          // fingertip radius; 0 = 2.2 % of the tips' diameter
};

// A vertical post (weaving fixtures).
struct Post {
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  double height = 1;
  double radius = 0.05;
};

// A straight rod between two points.
struct Rod {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::UnitX();
  double radius = 0.03;
};

// Posts and rods.
struct FixturesNode {
  std::vector<Post> posts;
  std::vector<Rod> rods;
};

// A square grid of lines in the node's z = 0 plane, centred on its origin.
struct GridNode {
  double halfExtent = 1;      // the grid spans [-halfExtent, halfExtent]²
  double spacing = 0.1;       // distance between lines
  int majorEvery = 5;         // every n-th line is drawn darker
  float lineWidthPx = 1.0f;   // line width in pixels
  Color color = Color::hex(0xc9ccd1);
  Color majorColor = Color::hex(0xa0a4aa);
};

// x, y and z axes from the node's origin in red, green and blue.
struct AxesNode {
  double length = 1;
  float lineWidthPx = 3.0f;
  bool labels = true;  // "x", "y", "z" at the tips
};

// Free text labels.
struct LabelsNode {
  std::vector<Label> labels;
  // True: each label's position.x() and position.y() are its centre in pixels of the
  // image (x right, y down), not a point of the scene: captions and titles.
  bool screen = false;
};

// Screen-space discs (or rings) at points, e.g. grasp vertices in a diagram.
struct MarkersNode {
  std::vector<Eigen::Vector3d> points;
  float pixelRadius = 5;
  Color color = Color::hex(0x1b1b1b);
  bool ring = false;  // outline only
};

// A node with no geometry of its own.
struct GroupNode {};

// What a node draws.
using NodeKind = std::variant<GroupNode, DiagramNode, RopeNode, FingersNode, FixturesNode, GridNode,
                              AxesNode, LabelsNode, MarkersNode>;

// A scene-graph node: a kind, a transform to its parent, visibility, a material, children.
struct Node {
  std::string name;
  NodeKind kind = GroupNode{};
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
  bool visible = true;
  Material material;
  std::vector<Node> children;

  // Appends a child and returns it.
  Node& add(Node child) {
    children.push_back(std::move(child));
    return children.back();
  }
};

// Makes a node of a kind, with a name and a material.
template <class Kind>
Node makeNode(std::string name, Kind kind, Material material = {}) {
  Node n;
  n.name = std::move(name);
  n.kind = std::move(kind);
  n.material = material;
  return n;
}

// A directional light, fixed relative to the camera (view space: x right, y up, z toward
// the viewer), so shading reads the same from every orbit angle.
struct Light {
  Eigen::Vector3d direction = Eigen::Vector3d(-0.4, 0.6, 0.7);  // toward the light
  Color color = Color::hex(0xffffff);
  float intensity = 1;
};

// The lights of a scene: a key light and a rim light behind the subject.
struct Lights {
  Light key{Eigen::Vector3d(-0.45, 0.65, 0.62), Color::hex(0xffffff), 1.0f};
  Light rim{Eigen::Vector3d(0.3, 0.5, -0.8), Color::hex(0xdfe8ff), 0.9f};
  float ambient = 1.0f;  // scales every material's ambient term
};

// Depth cues of a lit scene, drawn by the GL back end (docs/rendering.md, "Depth cues").
struct Effects {
  // Shadows of the lit meshes (rope, fingers, posts, rods) on the ground and on one
  // another, from a shadow map of the key light; darker and sharper where the caster is
  // close (contact darkening: the rope near the ground, or passing close over itself).
  bool shadows = false;
  float shadowStrength = 0.42f;  // how dark a full shadow makes the ground (0 … 1)
  // A dark line along the silhouette of every rope, also where one strand passes over
  // another, so crossings read in print.
  bool outline = false;
  float outlinePixels = 1.5f;    // its width
  Color outlineColor = Color::hex(0x1b1b1b);
};

// A scene: a node tree and its lights.
struct Scene {
  Node root;
  Lights lights;
  Effects effects;
};

// Visits every visible node with its world transform (depth first, parents first).
template <class F>
void forEachVisible(const Node& node, const Eigen::Affine3d& parent, F&& f) {
  if (!node.visible) return;
  const Eigen::Affine3d world = parent * node.transform;
  f(node, world);
  for (const Node& c : node.children) forEachVisible(c, world, f);
}

// A ball that some visible geometry fills: fitting and bounds use these.
struct BoundingBall {
  Eigen::Vector3d center;
  double radius;
};

// Balls covering every visible node's geometry in world coordinates: rope vertices with
// the tube radius, finger tips and tops, fixture ends, diagram vertices, marker points,
// axes with their labels (grids and free labels excluded).
std::vector<BoundingBall> sceneBalls(const Scene& scene);

// The axis-aligned bounding box of sceneBalls.
Eigen::AlignedBox3d sceneBounds(const Scene& scene);

}  // namespace knot::render
