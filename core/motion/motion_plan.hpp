#pragma once
// Planning a tying motion for a code: the certified target, the motion and its
// certificate (paper §4–§6), and the motion's stable JSON form.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/diagram/diagram.hpp"
#include "core/base/json.hpp"
#include "core/motion/motion.hpp"
#include "core/motion/motion_fold.hpp"
#include "core/motion/motion_spread.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// Parses "fold-sliding", "fold-fixed", "weave" or "untangle".
Result<MotionKind> parseMotionKind(const std::string& name);

// One try of planMotion: which target, which rope, and how it ended.
struct MotionAttempt {
  // Weave and untangle: which ALIGN result the target is, "plain" or "readable"
  // (AlignOptions::readable), and how ALIGN made it ("algorithm5" or "straightened").
  std::string align;
  std::string alignMethod;
  bool spread = false;     // the target spread for the rope first (spreadLift)
  bool flattened = false;  // the target's heights scaled down (flattenLift)
  int localSpreads = 0;    // local spreads around failing places behind this target
  double ropeScale = 1;    // share of the rope the target carries that the motion uses
  // Untangle: "reverse-weave" (§6's pulls, untangleMotion) or "pull-through"
  // (untanglePullThrough); empty for the other motions.
  std::string method;
  // What this try changed after the one before it failed: "as laid out", "flattened",
  // "spread", "spread around target segments 12 and 40", "rope 0.8 as thick".
  std::string change;
  bool succeeded = false;
  std::string failure;     // why it failed: the certificate's message, naming frame and segments
};

// "readable ALIGN, spread, rope 0.6": the attempt's target and rope, for messages.
std::string describeAttempt(const MotionAttempt& a);

// A certified motion with what it was planned from.
struct PlannedMotion {
  Motion motion;
  Lift target;              // the certified lift (or aligned lift) it ends at / starts from
  double fps = 30;
  std::size_t statesChecked = 0;
  double minClearance = 0;  // smallest non-adjacent distance over the rope diameter
  int weaveRegrasps = 0;    // m of Algorithm 4 for the code (weave and untangle)
  bool spread = false;      // the target was spread to make room for the rope (spreadLift)
  SpreadReport spreading;   // its clearance and sharpest corner before and after
  bool relaxedAlign = false;  // weave/untangle: planned on the readable ALIGN result
  std::string alignMethod;    // weave/untangle: ALIGN's method ("algorithm5" or "straightened")
  bool ropeThinned = false;   // planned with a rope thinner than the target carries
  double ropeScale = 1;       // that share of the rope the target carries
  bool flattened = false;     // the target's heights were scaled down (flattenLift)
  int localSpreads = 0;       // local spreads around the places earlier tries failed
  // untangle: "reverse-weave" (§6's pulls, untangleMotion) or, where that does not
  // certify, "pull-through" (untanglePullThrough).
  std::string untangleMethod;
  std::vector<MotionAttempt> attempts;  // every try, in order; the last one succeeded
  // The diagram of the knotted state (the final one; untangling: the first): the
  // projection of its string, certified as a diagram of the motion's code. It can differ
  // from `target`'s, e.g. where fold-fixed spread the diagram or added joints. Empty if
  // that projection does not certify (it is drawn beside the knot, nothing rests on it).
  std::optional<Diagram> knotted;
};

// The thinnest rope a planner thins to, relative to the configuration's size (radius
// over diameter): thinner, the picture is no longer readable. A rope the target carries
// that is thinner already is not thinned at all.
constexpr double kThinnestRopeShare = 0.015;

// Tries a planner makes on one target before it gives up on it.
constexpr int kMaxTriesPerTarget = 12;

// Plans a motion of `kind` for the certified diagram and certifies it with certifyMotion
// at `fps`. Every try is recorded (PlannedMotion::attempts, and `attempts` when given,
// also on failure). The planner starts from a target and, each time the certificate
// fails, changes the target where it failed, until a motion certifies:
//  - Targets. Folds: the Theorem 11 lift. Weave and untangle: ALIGN's plain result and
//    its readable one (AlignOptions::readable: relaxed, with room for the rope); the
//    readable one first when it carries a rope 1.5 times as thick relative to its size.
//    A code whose weft is empty (m = 0) weaves by laying the warp alone and untangles by
//    taking it up (layWarpMotion, takeUpWarpMotion), on the Theorem 11 lift.
//  - Each target as laid out; flattened first (flattenLift) when a link is steeper than
//    about 86°, spread first (spreadLift) when it is too tight for a rope of a thousandth
//    of its size.
//  - On a failed certificate, in this order, the first change that is possible: flatten
//    the target (not for fixed fingers, which choose their own heights); spread it
//    locally around the place that failed (SpreadOptions::movable: the target's vertices
//    near the failing pair); spread it as a whole, once; thin the rope by 0.8, never
//    below kThinnestRopeShare of the size. At most kMaxTriesPerTarget tries a target.
//  - Untangle: §6's pulls first; where no target certifies them, the string pulled out
//    through its own path (untanglePullThrough) as laid out and flattened.
// Error::refused when no try certifies, with the reason the last target was given up and
// the last try's failure (the failing pair, frame and phase): a motion the planners
// cannot find for this input, exit 2.
//
// `fixedBound` (fixed fingers only): certify only plans of fewer than linksBelow links
// (foldFixedCertified), and, if laidOut is set, take it as the first try's plans
// (planFixedFolds of liftPolygonal(diagram) as laid out, planned already by the caller).
// With lastResortWork, foldFixedCertified's last resort (the plans its bounds leave out,
// within kFixedFoldStatesLast and kFixedFoldWorkLast), its certificates' estimated work
// taken from *lastResortWork, which every try and layout of one last resort shares.
struct FixedFoldBound {
  int linksBelow = std::numeric_limits<int>::max();
  const FixedFoldPlans* laidOut = nullptr;
  double* lastResortWork = nullptr;
};
Result<PlannedMotion> planMotion(MotionKind kind, const Diagram& diagram, double fps,
                                 std::vector<MotionAttempt>* attempts = nullptr, const FixedFoldBound& fixedBound = {});

// The stable JSON of a certified motion (docs/json.md): fps, target_code, links,
// fingers_used, regrasps, frames [{t, chain, fingers [{id, pos, holding}]}].
Json motionJson(const PlannedMotion& planned);

}  // namespace knot::core
