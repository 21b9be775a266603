#pragma once
// Tying motions (paper §4–§6) as plain data: a timeline of string configurations with
// finger states, fixtures and captions, sampled deterministically at t = n / fps.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/codes/gauss_code.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// One finger at one instant.
struct FingerState {
  int id = 0;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  bool holding = false;  // true while it grips the string (fixed or sliding)
};

// A fixture: a post (vertical cylinder) or a rod, a capsule from a to b.
struct Fixture {
  enum class Kind { Post, Rod };
  Kind kind = Kind::Post;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.05;
};

// The state of the scene at one instant.
struct MotionState {
  std::vector<Eigen::Vector3d> chain;  // the string, start to end
  std::vector<FingerState> fingers;
  std::vector<Fixture> fixtures;       // fixtures present at this instant
};

// A stretch of the motion: state(s) for s in [0, 1], continuous in s.
struct MotionPhase {
  std::string caption;  // named keyframe at the start of the phase ("thread link 4"), as in the JSON
  std::string says;     // the same step in words a student follows ("The third finger grips the string")
  double duration = 1;  // seconds
  std::function<MotionState(double s)> state;
};

// Which strategy a motion implements.
enum class MotionKind { FoldSliding, FoldFixed, Weave, Untangle };

// A continuous motion made of phases, with the figures it uses.
struct Motion {
  MotionKind kind = MotionKind::FoldSliding;
  GaussCode target;            // the code its final frame must show
  double ropeRadius = 0.05;    // clearance unit of the collision check
  double fingerRadius = 0.05;  // fingers are spheres of this radius for the check
  std::vector<MotionPhase> phases;
  bool stringLengthFixed = true;   // total length constant (always, for string)
  bool linkLengthsFixed = false;   // every link constant (fixed fingers)
  bool finalIsUnknot = false;      // untangling ends with no crossings
  int links = 0;                   // links of the string actually used
  int fingersUsed = 0;             // fingers actually used
  int regrasps = 0;                // re-grasps actually shown

  double duration() const;
  // The state at time t (seconds), clamped to [0, duration()].
  MotionState at(double t) const;
  // The caption of the phase active at time t.
  std::string captionAt(double t) const;
};

const char* motionKindName(MotionKind k);

// The rope's diameter as a share of the knot's size: 2 × ropeRadius over the larger side of
// the knotted state's bounding box in the plane (the final state; untangling: the first).
// 0 for a motion without a knotted string.
double ropeDiameterShare(const Motion& motion);

// The least rope share a motion is drawn with before its report calls the rope thin.
constexpr double kReadableRopeShare = 0.015;

// "first", "second", … "twelfth", then "13th", "21st", …: for the plain captions.
std::string ordinal(int n);

// Options of the motion certificate.
struct MotionCheckOptions {
  double lengthTolerance = 1e-9;  // relative
  // Sub-steps are refined until no chain vertex moves more than this fraction of the
  // rope radius between consecutive checked states.
  double maxStepFraction = 0.5;
  // Cull the distance tests by a broad phase (sweep and prune; a uniform grid beyond 64
  // boxes) over boxes inflated by the clearance;
  // false tests every pair of segments and every segment against every finger and
  // fixture (the brute force the culled check equals: same decision, same report).
  bool cull = true;
  // With cull: find the states of a frame interval first and give each batch of them one
  // broad phase over the boxes they sweep, and do not repeat tests whose inputs are bit
  // for bit those of the last state checked (unmoved segments at the same arc lengths, an
  // unmoved finger or fixture with only such segments near), and decide a sub-step's
  // displacement vertex by vertex where that settles it. false: a broad phase per state,
  // every candidate tested and every displacement measured at every arc length (the same
  // states, decision and report, slower).
  bool reuse = true;
  std::size_t batch = 4;  // reuse: states sharing one broad phase, at most
  // With reuse: the shared broad phase finds the pairs once for boxes grown by this many
  // rope radii and keeps them while every box stays within its grown one, each batch
  // keeping those whose boxes meet (no sort per batch). 0: the pairs found anew per batch.
  // The same candidates either way, so the same tests and report.
  double fatMargin = 4;
};

// What the certificate checked, for reports.
struct MotionCheckReport {
  std::size_t statesChecked = 0;
  double minClearance = 0;  // smallest distance between non-adjacent parts, over rope diameter
  // Distances computed (segment pairs, segment–finger, segment–fixture): the work the
  // culling saves; the only field that differs between culled and brute force.
  std::size_t distanceTests = 0;
  // Of those, the culled tests decided by a bound without measuring a distance (adjacent
  // segments, and a holding finger's segments next to its grip, whose parts that count
  // are provably far enough): each would have passed without lowering the minimum.
  std::size_t testsBounded = 0;
};

// Where and how a certificate failed, for a planner that changes its target there.
struct MotionCheckFailure {
  enum class Kind {
    None,         // no failure recorded
    SelfContact,  // two non-adjacent parts of the string (segmentA, segmentB)
    Finger,       // the string through a finger, or a finger holding nothing (segmentA, finger)
    Fixture,      // the string through a post or rod (segmentA)
    Other,        // length, continuity, the final knot: no place to name
  };
  Kind kind = Kind::None;
  double t = 0;              // the time of the failing state
  std::size_t segmentA = 0;  // segments of that state's string
  std::size_t segmentB = 0;
  int finger = -1;           // the finger's id (Kind::Finger)
  // Points of the failing state where it happened: the closest points of the two parts,
  // or the finger (or fixture) and the closest point of the string to it.
  std::vector<Eigen::Vector3d> points;
  double ropeRadius = 0;     // the motion's rope radius
  std::string message;       // the certificate's message
};

// Certifies a motion (issue: every motion is certified before a frame is written):
// continuous collision check at sub-steps fine enough that no point moves more than half
// the rope radius per sub-step — non-adjacent parts of the string stay at least one rope
// diameter apart and clear of fingers and fixtures; constant length (and link lengths
// with fixed fingers); the final state's projection reproduces the target code exactly.
// Error::internal naming the time, frame and segments on failure; `failure`, when given,
// receives where it happened.
Result<MotionCheckReport> certifyMotion(const Motion& m, double fps, const MotionCheckOptions& opt = {},
                                        MotionCheckFailure* failure = nullptr);

}  // namespace knot::core
