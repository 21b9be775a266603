#pragma once
// Making room for a rope of real thickness: a certified configuration whose non-adjacent
// segments nearly touch, or whose corners are too sharp for the motion certificate, is
// spread by moving its vertices one at a time, each move certified exactly (the paper's
// proofs assume a string of zero thickness; docs/motions.md).

#include <cstddef>
#include <vector>

#include "core/weave/align.hpp"
#include "core/diagram/diagram.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// Knobs of spreadLift.
struct SpreadOptions {
  // Stop once non-adjacent segments are this far apart, relative to the configuration's
  // diameter (0.3 × 0.0667 = 0.02: the largest rope radius the planners choose).
  double targetClearance = 0.0667;
  // Corners (3D interior angles) sharper than this are opened too: the motion certificate
  // cannot pass a corner below about 29° at any rope radius.
  double minCornerDeg = 35;
  int maxMoves = 400;               // accepted moves at most
  std::vector<std::size_t> pinned;  // vertices that must not move
  // Spread the projection: distances and corners measured in the plane, pairs of segments
  // that cross in projection left out (their heights keep them apart), moves in the plane.
  bool planar = false;
  // A local spread (around the place a motion certificate failed): when non-empty, only
  // these vertices move, only the pairs of segments and the corners they touch count,
  // and a move is kept only if it makes neither the closest of those pairs nor the
  // sharpest of those corners worse (the rest of the chain does not change, so nothing
  // elsewhere gets worse either).
  std::vector<std::size_t> movable;
};

// How a configuration carries a rope: its figures before and after spreading.
struct SpreadReport {
  double clearanceBefore = 0, clearanceAfter = 0;  // least non-adjacent distance / diameter
  double cornerBefore = 0, cornerAfter = 0;        // sharpest interior angle, degrees
  int moves = 0;                                   // accepted (certified) moves
};

// The clearance figures of a chain (no moves).
SpreadReport spreadFigures(const std::vector<Eigen::Vector3d>& chain);

// Greedy spreading of a certified lift: repeatedly the worst pair of non-adjacent
// segments (or the sharpest corner) has one of its unpinned vertices moved away, by the
// largest of a few steps that improves the worst figure; a move is kept only if the
// moved chain's projection is certified as a diagram of the code and the chain as its
// lift (exact arithmetic), so the knot never changes. The vertex count never changes.
Result<Lift> spreadLift(const Lift& lift, const SpreadOptions& options = {}, SpreadReport* report = nullptr);

// The steepest link a flattened target keeps (flattenLift).
constexpr double kFlatSlopeDeg = 30;

// The lift with its heights scaled down so that no link is steeper than maxSlopeDeg (the
// scale is at most 1: a flat lift is returned as it is), certified again: the same
// projection, every over pass still above its under pass. Theorem 11 lifts at ±1 over
// diagrams much smaller than that zigzag up and down, with corners far too sharp for a
// rope; flattened, the corners are those of the projection.
Result<Lift> flattenLift(const Lift& lift, double maxSlopeDeg = kFlatSlopeDeg);

// The scale flattenLift applies (1 where no link is steeper than maxSlopeDeg).
double flatteningScale(const std::vector<Eigen::Vector3d>& chain, double maxSlopeDeg = kFlatSlopeDeg);

// For each vertex of the aligned diagram, the index of the lift vertex over it (the lift
// may subdivide the diagram; a crossing at a shared vertex puts two lift vertices over one
// point).
std::vector<std::size_t> alignedLiftIndices(const AlignedDiagram& aligned);

// spreadLift on an aligned configuration with the straight stretch pinned, so its weft
// crossings stay on the drag line; the diagram becomes the projection of the spread lift.
Result<AlignedDiagram> spreadAligned(const AlignedDiagram& aligned, SpreadOptions options = {},
                                     SpreadReport* report = nullptr);

// flattenLift on an aligned configuration: the straight stretch stays at z = 0.
Result<AlignedDiagram> flattenAligned(const AlignedDiagram& aligned, double maxSlopeDeg = kFlatSlopeDeg);

}  // namespace knot::core
