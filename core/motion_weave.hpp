#pragma once
// Weaving (paper §5) and untangling (paper §6) motions on an aligned configuration.

#include "core/align.hpp"
#include "core/motion.hpp"
#include "core/motion_fold.hpp"
#include "core/result.hpp"
#include "core/weaving.hpp"

namespace knot::core {

// §5: the warp stage feeds the string follow-the-leader along the warp, laid at two
// heights around posts, with the weft part held as a slack loop above the start of the
// drag line; one re-grasp moves the arm to the tip; the weft stage drags the tip along
// the straight line through the aligned weft crossings while a second finger pays out
// the loop. Ends at the aligned lift exactly. Not certified here: call certifyMotion.
Result<Motion> weaveMotion(const AlignedDiagram& aligned, const WeaveResult& weave, const FoldOptions& opt = {});

// §6: a rod is laid along the line of the aligned weft crossings, the end of the string
// is pulled along that line until every crossing has slid out, then the rod is
// withdrawn. Ends with an unknotted (straight) string. Not certified here.
Result<Motion> untangleMotion(const AlignedDiagram& aligned, const WeaveResult& weave, const FoldOptions& opt = {});

}  // namespace knot::core
