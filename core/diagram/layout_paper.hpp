#pragma once
// The paper's layout (§3.2–§3.3): Algorithm 1 finds the exterior crossings, Algorithm 2
// puts them on the unit circle, Algorithm 3 puts the interior crossings on circles of
// radius 1/2, 1/4, … (Lemma 8's ε perturbation), and Lemma 9 reroutes connections that
// would overlap. Every intermediate step can be recorded for the step-by-step figures.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "core/diagram/diagram.hpp"
#include "core/codes/gauss_code.hpp"
#include "core/base/json.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// A knot path (paper §2.2): the string between pass `pass` and pass `pass` + 1.
struct PaperKnotPath {
  std::size_t pass = 0;  // index in the code of the path's first pass
  Pass from;             // code[pass]
  Pass to;               // code[pass + 1]
};

// Where Algorithm 2 or 3 put one crossing.
struct PaperPlacement {
  int label = 0;
  int ring = 0;              // 0: exterior crossing on the unit circle; i ≥ 1: ring V_i
  double radius = 1.0;       // radius of the ring's circle: 1, 1/2, 1/4, …
  std::vector<int> anchors;  // Algorithm 3: the crossings E_v (ring 1) or of V_{i−1} it joins
  double sectorFrom = 0.0;   // smallest sector aob holding the anchors: start angle (radians)
  double sectorSpan = 0.0;   // and its opening angle (radians, counter-clockwise)
  Eigen::Vector2d chordMidpoint = Eigen::Vector2d::Zero();  // midpoint of a′b′ (Algorithm 3 step 3)
  double epsilon = 0.0;  // Lemma 8: shift along ov away from o, in units of `radius`
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // the position used
};

// The kinds of rerouting of Lemma 9 (and the free ends of the certified polyline).
enum class PaperRerouteKind {
  Extension,      // Lemma 9, first case: one visit of j moves to j′ on the extension of pj
  ExtensionPair,  // Lemma 9, second case: the visits of j move to j′ (extension of ij) and j″ (of kj)
  Midpoint,       // Lemma 9, loose bound: a vertex at (1 ± ε)·m_ab splits one of the connections
  FreeEnd,        // a short stub beyond an end crossing, so that the string's ends are free
};

// One moved vertex: the pass `pass` now lies inside the segment from `point` to the
// vertex of pass `through`, on the extension of that segment beyond the crossing.
struct PaperExtensionPoint {
  std::size_t pass = 0;     // the visit of j that no longer is a vertex
  std::size_t through = 0;  // the neighbouring pass whose line through j is extended (p, i or k)
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // j′ or j″ (or the new end of the string)
};

// One rerouting step.
struct PaperReroute {
  PaperRerouteKind kind = PaperRerouteKind::Extension;
  int a = 0;                                    // the crossing pair whose connections overlapped (a = i)
  int b = 0;                                    // (b = j, the crossing that is moved off a vertex)
  std::vector<std::size_t> paths;               // first passes of the overlapping knot paths
  std::vector<PaperExtensionPoint> extensions;  // Extension, ExtensionPair, FreeEnd
  std::size_t splitPath = 0;                    // Midpoint: first pass of the knot path that is split
  double epsilon = 0.0;                         // Midpoint: ε (outwards if the path is exterior)
  Eigen::Vector2d midpoint = Eigen::Vector2d::Zero();  // Midpoint: the inserted vertex
};

// The intermediate steps of the paper layout (Figs. 3, 5, 6). Filled as far as the
// construction gets, so a failing code still shows where it stopped.
struct PaperLayoutTrace {
  std::vector<std::string> algorithm1Steps;        // Algorithm 1, one line per step (queue, list)
  std::vector<PaperKnotPath> exteriorPaths;        // Algorithm 1: the exterior knot paths (the cycle)
  std::vector<int> exteriorCrossings;              // Algorithm 1: the exterior crossings, ascending
  std::vector<PaperPlacement> exterior;            // Algorithm 2: in placement order around the circle
  std::vector<std::vector<PaperPlacement>> rings;  // Algorithm 3: V_1, V_2, …
  std::vector<Eigen::Vector2d> straightVertices;   // one vertex per pass, before Lemma 9 (Fig. 6)
  std::vector<PaperReroute> reroutes;              // Lemma 9 and the free ends, in order
  std::vector<Eigen::Vector2d> vertices;           // the final polyline, string order
  std::string failure;                             // the failing step and why; empty on success
};

// How Lemma 9 removes overlapping connections.
enum class PaperRerouting {
  Tight,  // prefer the j′/j″ extension points (Theorem 10: at most 2k − 1 segments)
  Loose,  // midpoint vertices only (the proof's first bound, 3k − 2; §4.1's count)
};

// Options of the paper layout.
struct PaperLayoutOptions {
  PaperRerouting rerouting = PaperRerouting::Tight;  // Lemma 9's variant
};

// The paper's construction for an open Gauss code, certified (method "paper"). When the
// construction fails for a code: Error::refused("paper layout: construction fails for
// this code: <step and reason>"); a failed certificate after passing the construction's
// own exact checks is Error::internal (a bug).
Result<Diagram> layoutPaper(const GaussCode& code, PaperLayoutTrace* trace = nullptr);

// As above, with options.
Result<Diagram> layoutPaper(const GaussCode& code, const PaperLayoutOptions& options,
                            PaperLayoutTrace* trace = nullptr);

// The trace as JSON (for the step-by-step figures; see docs/diagrams.md).
Json paperTraceJson(const PaperLayoutTrace& trace);

// Name of a rerouting kind: "extension", "extension-pair", "midpoint", "free-end".
std::string paperRerouteKindName(PaperRerouteKind kind);

}  // namespace knot::core
