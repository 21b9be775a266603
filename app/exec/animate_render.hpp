#pragma once
// Drawing the frames of an animation: the camera fitted to the whole motion, a renderer
// drawing the scene through the planned camera at each sample, captions at the bottom.
// Shared by `knotbench animate` and the `animate` script command.

#include "app/exec/animation.hpp"
#include "app/exec/motions.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"
#include "render/views.hpp"

namespace knot::app {

// How frames look, beyond the scene itself.
struct AnimationLook {
  render::RenderSettings settings;                         // size, background, MSAA
  render::Projection projection = render::Projection::Perspective;
  double orthoHeight = 2;                                  // orthographic view height
  bool captions = true;                                    // the active keyframe's caption
  // Glyph size; 0 = height / 20 (at least 12). Long captions wrap onto up to three lines
  // and shrink to fit the width.
  float captionPixels = 0;
};

// Plans an animation whose camera looks at the centre of the scene's bounds from
// `start` (azimuth, elevation, fov; distance ignored unless fitting is off), at a distance
// that keeps the scene in view at every sampled frame of the whole timeline (so every
// part of a split render gets the same camera). With `fit` false, `start` is used as is.
// Camera keys with distance <= 0 get the distance that fits every key's direction, and
// look at the centre too.
core::Result<AnimationPlan> planForScene(const AnimateOptions& options, const render::Scene& scene,
                                         const core::CameraPose& start, double aspect, bool fit = true);

// The camera of frame `ft`.
render::Camera frameCamera(const AnimationPlan& plan, const core::FrameTime& ft, const AnimationLook& look);

// The scene of frame `ft`: `scene` plus the caption active at ft.t, if any.
render::Scene frameScene(const render::Scene& scene, const AnimationPlan& plan, const core::FrameTime& ft,
                         const render::Camera& camera, const AnimationLook& look);

// A frame source that renders frameScene through frameCamera. Plans with a tying motion
// (plan.motion) draw through app/exec/tying.hpp's tyingFrames instead; Error::internal here.
FrameSource renderedFrames(render::Renderer& renderer, const render::Scene& scene, const AnimationPlan& plan,
                           const AnimationLook& look);

}  // namespace knot::app
