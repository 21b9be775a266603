#pragma once
// Follow-the-leader folding motions (paper §4): sliding fingers (Theorem 15) and fixed
// fingers (Theorem 12).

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

// Theorem 15: fingers sit fixed in space at the target's vertices; the string is fed
// follow-the-leader through them from a straight configuration, its end leading. Ends at
// the target chain exactly. The motion is not certified here: call certifyMotion.
Result<Motion> foldSliding(const Lift& target, const FoldOptions& opt = {});

}  // namespace knot::core
