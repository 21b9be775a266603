#pragma once
// Follow-the-leader folding motions (paper §4): sliding fingers (Theorem 15) and fixed
// fingers (Theorem 12).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/diagram/diagram.hpp"
#include "core/motion/motion.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// Options shared by the folding motions.
struct FoldOptions {
  double ropeRadius = 0;  // 0: choose from the target's clearance (suggestedRopeRadius)
  double speed = 1.0;     // string fed per second, in diagram units
};

// The direction of the feed line behind P[0] on which a straight string of length L waits
// before it is fed along P: the one that keeps clearest of P and its vertices, at an open
// angle to the first link (deterministic search over 256 directions).
Eigen::Vector3d feedDirection(const std::vector<Eigen::Vector3d>& P, double L);

// A rope radius the target can carry: a fraction of the smallest distance between
// non-adjacent links of the chain, capped relative to its size.
double suggestedRopeRadius(const std::vector<Eigen::Vector3d>& chain);

// The thinnest rope the planners accept, relative to the configuration's diameter: a
// thinner one is no rope of real thickness, and its certificate (sub-steps of half a rope
// radius) would need millions of states.
constexpr double kMinRopeRadiusRelative = 1e-4;

// The rope radius of a motion on `chain`: opt.ropeRadius if set, else
// suggestedRopeRadius; Error::internal naming the closest non-adjacent segments when that
// is below kMinRopeRadiusRelative of the chain's diameter. `motion` prefixes the message.
Result<double> ropeRadiusFor(const std::vector<Eigen::Vector3d>& chain, const FoldOptions& opt,
                             const std::string& motion);

// Theorem 15: fingers sit fixed in space at the target's vertices; the string is fed
// follow-the-leader through them from a straight configuration, its end leading. Ends at
// the target chain exactly. The motion is not certified here: call certifyMotion.
Result<Motion> foldSliding(const Lift& target, const FoldOptions& opt = {});

// The lift with every corner whose interior angle (in 3D) is below minAngleDeg replaced by
// a short chord, certified again; crossings at such corners move onto the chords.
Result<Lift> cutAcuteCorners(const Lift& lift, double minAngleDeg);

// Theorem 12 with fixed fingers: a finger at every joint holds its point of the string for
// the whole motion, and once a joint is placed it never moves again. The string is a
// linkage whose final joints are the target's diagram with every crossing made a joint
// for the planning (a crossing the diagram has inside a segment loses its joint again
// where the straight link keeps it ordered and clear), at the target's heights scaled so
// that no link is steeper than 45° and no crossing's gap exceeds the planar clearance,
// placed link by link from a straight vertical string (follow-the-leader). The unplaced
// tail is always straight and vertical, above or below the last placed joint; placing the
// next link rotates it about the last placed joint in the vertical plane over its
// projection, the tail kept vertical, so everything that moves projects
// onto that link's line (within its length) and can meet placed strands only at its
// ends. A link arriving under a placed strand needs the tail below, one arriving over a
// placed strand needs it above; between two such links whose sides differ, the tail
// changes side once (a flip). docs/motions.md has the whole construction.
struct FixedFoldFlip {
  enum class Kind {
    // The proof's rotation about p_i: the straight tail turns about the pivot in the
    // vertical plane of `direction`, a horizontal ray clear of every placed link.
    Rotate,
    // The proof's threading along z, where that rotation would collide: the tail runs
    // over a U-turn of width `width` and down the vertical line at pivot + width ×
    // `direction`, over the link's own projection (clear of placed strands), until the
    // U-turn reaches the pivot; it then narrows until its far end, on the link's line, is
    // where the next joint belongs (the pivot and that joint: the proof's two extra
    // links). Every later link is shorter than the U-turn, so it can round it.
    Thread,
  };
  Kind kind = Kind::Rotate;
  std::size_t joint = 0;                          // the pivot, a joint of the plan's chain
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // horizontal unit vector
  double width = 0;                               // Thread: the U-turn's width (planar)
  double reach = 0;                               // Thread: planar length of the slot it needs
  double chord = 0;                               // Thread: the link it places (no wider than width)
  double clearance = 0;                           // least planar distance to placed links
};

// A fixed-finger fold, planned (planFixedFold) and then turned into a motion (foldFixed).
struct FixedFoldPlan {
  GaussCode code;                       // the code the final chain shows
  std::vector<Eigen::Vector3d> chain;   // the final joints in folding order
  bool fromEnd = false;                 // folded from the string's end: chain is reversed
  bool spread = false;                  // the diagram was spread in the plane first
  int firstSide = 1;                    // +1: the tail starts above the first joint, −1 below
  std::vector<int> sides;               // per joint: +1 the tail must be above it, −1 below, 0 free
  std::vector<FixedFoldFlip> flips;     // in folding order
  double ropeRadius = 0;
  double linkCap = 0;                   // longest link allowed after the last threading (0: none)
  double height = 0;                    // least height between a crossing's two passes
  // About how far the fastest joint travels in all (rotations of the links and of the tail,
  // threadings): over half the rope radius, roughly the states its certificate checks.
  double travel = 0;
  std::size_t links() const { return chain.empty() ? 0 : chain.size() - 1; }
};

// Plans the fold of `target`'s diagram (its projection and passes; the heights are
// chosen anew as above) from its start, or from its end if fromEnd. If spreadFirst and
// its links nearly touch in projection or it has corners sharper than 40° there, the
// diagram is first spread in the plane (spreadLift, every move certified); corners still
// sharper are cut (cutAcuteCorners). The rope is halved (up to three times) where a flip
// has no room for it. Error::internal if a flip has neither a clear ray nor a slot, if a
// corner stays too sharp, or if the rope would be thinner than kMinRopeRadiusRelative.
Result<FixedFoldPlan> planFixedFold(const Lift& target, bool fromEnd, bool spreadFirst = false,
                                    const FoldOptions& opt = {});

// The motion of a plan: a straight vertical string, then per link a rotation into place
// (and the plan's flips before the links they precede). Not certified here.
Result<Motion> foldFixed(const FixedFoldPlan& plan, const FoldOptions& opt = {});

// The states a fixed-finger fold's certificate may need, estimated from its travel and
// rope radius: plans within kFixedFoldStates are certified first, in order of links;
// then plans within kFixedFoldStatesMost, the quickest first. A plan over that has a rope
// too thin for its motion, and is refused (the certificate would take minutes).
constexpr double kFixedFoldStates = 1e5;
constexpr double kFixedFoldStatesMost = 3e5;
// The certificate's work grows with states times links (every state tests each link and
// the finger at each joint): a plan whose estimated states times links exceed
// kFixedFoldWork is not certified (about 30 s of CPU; a 10-crossing code's minimal layout
// gave a plan of 963 links and 1.7e5 states, some minutes), so that the planner, and the
// pipeline's other layouts, go on to plans that certify in seconds.
constexpr double kFixedFoldWork = 5e7;
// The pipeline's last resort, where no layout certifies a fold within the bounds above:
// the plans those bounds left out, within kFixedFoldStatesLast states and
// kFixedFoldWorkLast link-states by the same estimates, certified the least work first
// while the work of all it certifies (over every layout, target and try of the last
// resort: one budget, FixedFoldBound::lastResortWork) adds up to at most
// kFixedFoldWorkLast (6e8: the walk of 100 crossings' plan of 5.2e8, which certifies in
// about 34 s of certificate at about 0.046 us per link and state, the estimate running 1.44
// times low there; so a fold that cannot certify spends at most about 40-60 s here:
// docs/motions.md, "Fixed fingers at 100 crossings").
constexpr double kFixedFoldStatesLast = 1e6;
constexpr double kFixedFoldWorkLast = 6e8;

// The plans of a fixed-finger fold from both ends, each with its rope and (where that gives
// fewer links) one half as thick, of the diagram as laid out (spread: spread in the plane
// first, only the plans that differ). Planning is cheap beside certifying (under a
// second at 40 crossings), so a caller may plan first and certify only where it pays.
struct FixedFoldPlans {
  std::vector<FixedFoldPlan> plans;
  std::optional<Error> last;  // the last planning error, if one failed
};
FixedFoldPlans planFixedFolds(const Lift& target, bool spread, const FoldOptions& opt = {});

// The links of the plan foldFixedCertified certifies first, given its plans as laid out
// (planFixedFolds(target, false)): the fewest within kFixedFoldStates and kFixedFoldWork;
// unset if there is none (the next would be spread or of more states).
std::optional<int> firstCertifiedLinks(const FixedFoldPlans& laidOut);

// Plans from both ends, each with its rope and with one half as thick, and certifies the
// plans within kFixedFoldStates in order of links until one passes certifyMotion at `fps`
// (its certificate in `report`); where none of the diagram as laid out does, the same with
// the diagram spread in the plane; then the plans within kFixedFoldStatesMost, the
// quickest first; plans over kFixedFoldWork are left out throughout. `linksBelow` is a
// caller's bound (a plan of that many links could not beat a fold it has already): where
// the next plan in this order has as many links or more, nothing more is certified and
// the error says so (the plan would be the answer if it passed, and one after it is
// reached only if it fails). `laidOut`, if given, is planFixedFolds(target, false, opt),
// planned already. The last error if none passes (and in `failure` where the last
// certificate failed, if one ran); if every plan in reach was left out for its work, an
// error naming the least of it. With `lastResortWork` (the last resort), only the plans
// left out by kFixedFoldStatesMost or kFixedFoldWork are certified, within the larger
// bounds above, the least work first.
Result<Motion> foldFixedCertified(const Lift& target, double fps, const FoldOptions& opt = {},
                                  MotionCheckReport* report = nullptr, MotionCheckFailure* failure = nullptr,
                                  int linksBelow = std::numeric_limits<int>::max(),
                                  const FixedFoldPlans* laidOut = nullptr, double* lastResortWork = nullptr);

}  // namespace knot::core
