#pragma once
// ALIGN (paper §5.4, Algorithm 5): rearranges a certified diagram so that the crossings of
// a weaving sequence lie on one straight line, the line of the tip drag, then lifts it so
// that the aligned weft crossings lie on one straight line in 3D. See docs/weaving.md.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/diagram/diagram.hpp"
#include "core/base/result.hpp"
#include "core/weave/weaving.hpp"

namespace knot::core {

// Knobs of ALIGN.
struct AlignOptions {
  int sequence = 0;             // which weaving sequence of the WEAVE result to align
  bool tryAlgorithm5 = true;    // try the projection of Algorithm 5 before straightening
  // For reading (docs/weaving.md): spread the result out with the balanced relaxation, the
  // stretch sliding along its line, and delete bends only while clearance, crossing angles
  // and crossing spacing stay readable. Off, bends go while the certificate accepts (the
  // geometry the tying motions are planned on).
  bool readable = false;
  int relaxIterations = 400;    // sweeps of that relaxation (a squeezed straightening needs many)
  bool simplify = true;         // delete bends the certificate lets go (towards Lemma 18)
  double height = 0.1;          // z of the over/under strands, in units of the diagram size
};

// A diagram rearranged by ALIGN, certified, with its certified lift.
struct AlignedDiagram {
  Diagram diagram;              // certified, method "aligned"; same code as the input
  Lift lift;                    // certified; the aligned weft crossings lie on `line`
  std::string method;           // "algorithm5" or "straightened" (docs/weaving.md)
  int sequence = 0;             // index of the aligned weaving sequence
  std::vector<int> aligned;     // its labels on the line, in removal order
  std::vector<int> unaligned;   // its labels left off the line (a self-crossing stretch)
  std::array<Eigen::Vector3d, 2> line;  // two points of the 3D line of the tip drag
  std::size_t stretchBegin = 0; // the straight stretch of the string: polyline vertices
  std::size_t stretchEnd = 0;   // stretchBegin..stretchEnd of `diagram`, all on `line`
  std::size_t segments = 0;     // segments of the aligned diagram
  int segmentBound = 0;         // Lemma 18: 2k − 1
  // Algorithm 5's steps as run (method "algorithm5"): extreme segments of step 1, joints
  // rotated straight (steps 2–3), connections rerouted along mid-lines (step 4).
  int extremeSegments = 0;
  int joints = 0;
  int connections = 0;
  std::string algorithm5Error;  // why Algorithm 5 was not used (method "straightened")
};

// Algorithm 5 (paper §5.4): aligns weaving sequence `options.sequence` of `weave` on one
// straight line in `diagram` (a certified diagram of weave.code). Tries the projection of
// Algorithm 5 first and falls back to an embedding-preserving straightening (a piecewise
// linear homeomorphism of the plane that maps the stretch of string through the sequence
// onto a segment). The result is certified exactly. Error::input for a result with no such
// sequence or a diagram of another code; Error::internal if a certificate fails.
Result<AlignedDiagram> alignDiagram(const Diagram& diagram, const WeaveResult& weave,
                                    const AlignOptions& options = {});

}  // namespace knot::core
