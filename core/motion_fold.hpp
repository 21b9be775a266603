#pragma once
// Follow-the-leader folding motions (paper §4): sliding fingers (Theorem 15) and fixed
// fingers (Theorem 12).

#include <string>

#include "core/diagram.hpp"
#include "core/motion.hpp"
#include "core/result.hpp"

namespace knot::core {

// Options shared by the folding motions.
struct FoldOptions {
  double ropeRadius = 0;  // 0: choose from the target's clearance (suggestedRopeRadius)
  double speed = 1.0;     // string fed per second, in diagram units
};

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

// Theorem 12, with each finger holding one point of the string for the whole motion:
// the string is a linkage whose joints are the target's vertices, each target link
// split into `split` equal links. It is fed follow-the-leader from a straight
// configuration: every joint travels along the target path behind the leading end and
// each link is a chord of the path, so link lengths stay exactly constant. Sharp corners
// of the target are first rounded (cutAcuteCorners), since a chord cannot follow a turn
// sharper than 90° continuously. Ends at the (rounded) certified target. Not certified
// here: call certifyMotion.
Result<Motion> foldFixed(const Lift& target, int split = 1, const FoldOptions& opt = {});

// The lift with every corner whose interior angle (in 3D) is below minAngleDeg replaced by
// a short chord, certified again; crossings at such corners move onto the chords.
Result<Lift> cutAcuteCorners(const Lift& lift, double minAngleDeg);

// foldFixed with the smallest split (1, 2, 3, 4, 6, 8) whose motion passes certifyMotion at
// `fps` (its certificate in `report`); the last certificate error if none does.
Result<Motion> foldFixedCertified(const Lift& target, double fps, const FoldOptions& opt = {},
                                  MotionCheckReport* report = nullptr);

}  // namespace knot::core
