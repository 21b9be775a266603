#pragma once
// Planning a tying motion for a code: the certified target, the motion and its
// certificate (paper §4–§6), and the motion's stable JSON form.

#include <string>

#include "core/diagram/diagram.hpp"
#include "core/base/json.hpp"
#include "core/motion/motion.hpp"
#include "core/motion/motion_spread.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// Parses "fold-sliding", "fold-fixed", "weave" or "untangle".
Result<MotionKind> parseMotionKind(const std::string& name);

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
  bool ropeThinned = false;   // weave/untangle: planned with a rope 0.6 as thick as the target carries
  // untangle: "reverse-weave" (§6's pulls, untangleMotion) or, where that does not
  // certify, "pull-through" (untanglePullThrough).
  std::string untangleMethod;
};

// Plans a motion of `kind` for the certified diagram and certifies it with certifyMotion
// at `fps`. If that fails, the target (the Theorem 11 lift, or the aligned
// configuration) is spread (spreadLift) and the motion planned again; a target too tight
// for a rope of a thousandth of its size is spread first and tried as laid out second.
// Weave and untangle have two targets, ALIGN's plain result and its readable one
// (AlignOptions::readable: relaxed, with room for the rope): the readable one is tried
// first when it carries a rope 1.5 times as thick relative to its size, the other if
// the first fails (each as laid out and spread, as above). When neither certifies, both
// are tried once more with a rope 0.6 as thick (ropeThinned); an untangle that still
// fails is pulled through its own path (untanglePullThrough, untangleMethod). A failed
// certificate is Error::internal naming the frame, the segments and the phase (of every
// try).
Result<PlannedMotion> planMotion(MotionKind kind, const Diagram& diagram, double fps);

// The stable JSON of a certified motion (docs/json.md): fps, target_code, links,
// fingers_used, regrasps, frames [{t, chain, fingers [{id, pos, holding}]}].
Json motionJson(const PlannedMotion& planned);

}  // namespace knot::core
