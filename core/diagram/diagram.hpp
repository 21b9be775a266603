#pragma once
// Straight-line knot diagrams and their 3D lifts (paper §3), as plain data.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "core/codes/gauss_code.hpp"

namespace knot::core {

// Where one pass of the code happens on a polyline: on segment `segment`
// (vertices segment, segment+1) at parameter t in [0, 1). t == 0 means the pass is at
// vertex `segment` itself (the paper's construction puts crossings at vertices; Lemma 9's
// rerouting puts some inside segments).
struct PassSite {
  std::size_t segment = 0;
  double t = 0.0;
  bool atVertex() const { return t == 0.0; }
};

// Quality figures of a diagram (reported by analyze; see docs/json.md).
struct DiagramQuality {
  double minCrossingAngleDeg = 0;  // smallest angle between the two strands at a crossing
  double minClearance = 0;         // smallest vertex–edge distance over the diameter
  double maxStrandTurnDeg = 0;     // largest turn of a strand at a crossing placed at a vertex
  std::size_t segments = 0;        // number of straight segments
};

// A planar polygonal knot diagram: a polyline in string order whose self-intersections
// are exactly the code's crossings. Only certified diagrams leave the layout functions.
struct Diagram {
  GaussCode code;                          // normalised open-string code it shows
  std::vector<Eigen::Vector2d> vertices;   // the polyline, first vertex at the start of the string
  std::vector<PassSite> passes;            // passes[i] locates code[i] on the polyline
  std::string method;                      // "paper", "balanced", "aligned", ...
  DiagramQuality quality;
  bool certified = false;                  // set only by the exact certificate

  std::size_t segmentCount() const { return vertices.empty() ? 0 : vertices.size() - 1; }
  // The point of pass i (evaluated in floating point, for drawing).
  Eigen::Vector2d passPoint(std::size_t i) const {
    const PassSite& s = passes[i];
    if (s.atVertex()) return vertices[s.segment];
    return (1 - s.t) * vertices[s.segment] + s.t * vertices[s.segment + 1];
  }
};

// A 3D polygonal chain whose projection to z = 0 is a diagram (Theorem 11).
struct Lift {
  GaussCode code;
  std::vector<Eigen::Vector3d> vertices;  // in string order; projection equals the diagram
  std::vector<PassSite> passes;           // as in the diagram it lifts
  std::string method;                     // "polygonal" (Theorem 11) or "smooth" (rendering)
  bool certified = false;
};

}  // namespace knot::core
