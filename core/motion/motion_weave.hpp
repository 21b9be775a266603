#pragma once
// Weaving (paper §5) and untangling (paper §6) motions on an aligned configuration.

#include "core/weave/align.hpp"
#include "core/motion/motion.hpp"
#include "core/motion/motion_fold.hpp"
#include "core/base/result.hpp"
#include "core/weave/weaving.hpp"

namespace knot::core {

// §5: the warp stage feeds the string follow-the-leader along the warp, laid at two
// heights around posts, with the rest held as a slack loop above the start of the first
// weaving sequence the end forms. Then, for each of the m sequences of `weave` in the
// order the end forms them (Algorithm 4's last first): one re-grasp (the arm lets go of
// the end and grasps it again; at the first, two fingers take the loop), and the end
// dragged through that sequence's crossings while the loop pays out; between two
// sequences the arm leads the end along the warp. The last sequence is the aligned one,
// dragged along the straight line through its weft crossings. Ends at the aligned lift
// exactly; Motion::regrasps is m. Not certified here: call certifyMotion.
Result<Motion> weaveMotion(const AlignedDiagram& aligned, const WeaveResult& weave, const FoldOptions& opt = {});

// §6, the weave played backwards: a rod is laid beside the line of the aligned weft
// crossings; the end is pulled back along that line through them (Algorithm 4's first
// weaving sequence) while the string it frees gathers in a loop; the rod is withdrawn;
// then one re-grasp and one pull per further sequence, in Algorithm 4's order, and the
// warp is taken up. Ends with a straight string; Motion::regrasps is m. Not certified here.
Result<Motion> untangleMotion(const AlignedDiagram& aligned, const WeaveResult& weave, const FoldOptions& opt = {});

// §5 with an empty weft (m = 0: every crossing is a warp crossing, and by the proof of
// Lemma 16 the string is an unknot): the warp stage alone lays the whole string, fed
// follow-the-leader along `target` from a feed line behind its start, the arm leading the
// end, posts beside its bends; then the arm lets go. 0 re-grasps; ends at the target
// exactly. Not certified here.
Result<Motion> layWarpMotion(const Lift& target, const FoldOptions& opt = {});

// §6 with nothing to pull (m = 0): the warp is taken up, layWarpMotion played backwards;
// 0 re-grasps, ends with a straight string. Not certified here.
Result<Motion> takeUpWarpMotion(const Lift& target, const FoldOptions& opt = {});

// The fallback where untangleMotion does not certify: the rod is laid beside the line of
// the aligned weft crossings and the end is pulled out along it, the whole string sliding
// along its own path until it has slid out of every crossing (so every crossing goes in
// one pull, in the order the string's start meets them), then the rod is withdrawn. One
// grasp; ends straight. Not certified here.
Result<Motion> untanglePullThrough(const AlignedDiagram& aligned, const WeaveResult& weave, const FoldOptions& opt = {});

}  // namespace knot::core
