#pragma once
// What a printed knot diagram is made of, computed from a core::Diagram in floating point
// (for drawing only; the diagram itself is certified exactly in core): visible stroke runs
// with gaps at under-crossings, crossing marks, and the cells of the plane (paper §2.2).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/diagram/diagram.hpp"
#include "render/scene.hpp"
#include "render/tessellate.hpp"

namespace knot::render {

// One visible run of the string, between gaps or pass points.
struct StrokeRun {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> along;  // arc-length share of the whole string at each point, 0 … 1
  int arc = 0;                // the piece of string it lies on: arc j runs from pass j-1 to pass j
  bool exterior = false;      // on an exterior knot path (paper §2.2)
  bool roundStart = false;    // round cap (string end or pass point); false: butt end at a gap
  bool roundEnd = false;
};

// A crossing: where it is, where its label goes, whether it is exterior.
struct CrossingMark {
  int label = 0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d labelDirection = Eigen::Vector2d::UnitY();  // into the widest free angle
  bool exterior = false;  // on the boundary of the exterior cell
};

// An interior cell of the diagram (paper §2.2).
struct CellMark {
  std::string name;                                // "A", "B", ... in order along the string
  Eigen::Vector2d labelPoint = Eigen::Vector2d::Zero();  // far from the cell's boundary
  double area = 0;
  std::vector<Eigen::Vector2d> boundary;           // counter-clockwise polygon
};

// Everything needed to draw a diagram, in diagram coordinates.
struct DiagramDrawing {
  double strokeWidth = 0;
  std::vector<StrokeRun> runs;
  std::vector<CrossingMark> crossings;
  std::vector<CellMark> cells;        // interior cells only
  std::vector<int> exteriorArcs;      // arcs 1 … 2k-1 on the exterior cell's boundary
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), end = Eigen::Vector2d::Zero();
  Eigen::AlignedBox2d bounds;
};

// Builds the drawing. Gaps: each under pass removes (w/2 + gapMargin·w)/sin(angle) of
// string on both sides of the crossing, w the stroke width.
DiagramDrawing drawDiagram(const core::Diagram& diagram, const DiagramStyle& style);

// The stroke width a style gives a diagram (its own, or 1.4 % of the diagram's diameter).
double diagramStrokeWidth(const core::Diagram& diagram, const DiagramStyle& style);

// Triangles (in the z = 0 plane, normals +z) of a run drawn `width` wide with round joins
// and its caps; coloured `color`, or along the gradient when `gradient`.
TriMesh strokeMesh(const StrokeRun& run, double width, const Color& color, bool gradient, const Color& start,
                   const Color& end);

// A filled disc in the z = 0 plane.
TriMesh discMesh(const Eigen::Vector2d& center, double radius, const Color& color, int segments = 24);

}  // namespace knot::render
