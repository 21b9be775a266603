#pragma once
// Algorithm 5 (paper §5.4, ALIGN), steps 1–4: the stretch of string through a weaving
// sequence made straight by projecting the crossings of each extreme segment onto its
// chord and rotating the part of the diagram beyond each joint between two extreme
// segments about the joint's crossing, the connections across the joint rerouted along
// its mid-line. Used by alignDiagram (core/weave/align.hpp); how the paper's steps are read is
// in docs/weaving.md ("Method algorithm5").

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/diagram/diagram.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// The rearranged polyline, certified exactly as a diagram of the input's code.
struct Algorithm5Layout {
  Diagram diagram;              // certified, method "aligned"
  std::size_t begin = 0;        // the straight stretch: vertices begin..end of `diagram`,
  std::size_t end = 0;          // all with one y exactly (a horizontal line)
  int extremeSegments = 0;      // step 1: chords the stretch's crossings were projected onto
  int joints = 0;               // steps 2–3: joints rotated straight
  int connections = 0;          // step 4: connections rerouted through mid-line points
};

// Which reading of the steps to run.
struct Algorithm5Options {
  bool joints = true;    // extreme segments end at exterior crossings (else one chord)
  bool bendJoints = false;  // and at the stretch's exterior bends (the string between i and j)
  bool fromEnd = false;  // the base (the extreme segment that stays) is the last, not the first
};

// Steps 1–4 on the stretch of passes lo..hi of the certified diagram `d` (consecutive
// passes, no label twice). The extreme segments end at the stretch's first and last
// crossings and, with options.joints, at its crossings (and bends, with bendJoints) that
// see the outside of the diagram (a ray from them meets nothing). Each joint is turned
// about a free direction on its outer side; with an empty cone of the joint's angle there
// that adds no crossing, otherwise the certificate decides. Then the string just outside
// the stretch's end crossings gets lead-ins on the line, and the result is certified
// exactly (each step is). A stretch of one crossing is aligned along the string's segment
// after it. Error::internal naming the step that does not apply or that the certificate
// refuses.
Result<Algorithm5Layout> algorithm5Layout(const Diagram& d, std::size_t lo, std::size_t hi,
                                          const Algorithm5Options& options = {});

}  // namespace knot::core
