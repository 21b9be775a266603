#pragma once
// Frames of a tying motion (paper §4–§6): the string at one instant as a rope, the
// fingers that hold it (pressing on the rope) or wait released (lifted, grey), the posts
// and rods present at that instant, and a ground grid fixed for the whole motion so that
// nothing but the motion moves between frames.

#include <Eigen/Geometry>

#include "core/motion.hpp"
#include "render/scene.hpp"
#include "render/views.hpp"

namespace knot::render {

// What stays fixed over a whole motion: the region shown and its rope radius.
struct MotionStage {
  // The knotted string (the final one; untangling: the first), every finger and fixture,
  // and the parts of the string that come near them; the long straight string of the
  // start (untangling: of the end) runs out of the picture.
  Eigen::AlignedBox3d bounds;
  double ropeRadius = 0.05;    // the motion's own (certified) rope radius
};

// The stage of `motion`, from `samples` evenly spaced instants plus every phase boundary.
MotionStage motionStage(const core::Motion& motion, int samples = 96);


// The scene of `state`: the rope at the motion's true radius (the radius its certificate
// used), fingers as `view.fingerShape` (holding: tip on the rope; released: lifted three
// radii, grey), fixtures, and the grid under the stage. `view.ropeGradient`, `fingers`,
// `grid` and `axes` apply; no height scale is applied (the motion's geometry is shown as
// it was certified).
Scene motionScene(const core::MotionState& state, const MotionStage& stage, const ViewOptions& view);

// A scene whose bounds are the stage's (with the grid), for fitting one camera to every
// frame of the motion.
Scene motionBoundsScene(const core::Motion& motion, const MotionStage& stage, const ViewOptions& view);

}  // namespace knot::render
