#pragma once
// Drawing the frames of an animation: the camera fitted to the whole motion, a renderer
// drawing the scene through the planned camera at each sample, a title band above and the
// captions in a band below. Shared by `knotbench animate` and the `animate` script command.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/exec/animation.hpp"
#include "app/exec/motions.hpp"
#include "render/frame_layout.hpp"
#include "render/renderer.hpp"
#include "render/scene_spec.hpp"
#include "render/scene.hpp"
#include "render/views.hpp"

namespace knot::app {

// How frames look, beyond the scene itself.
struct AnimationLook {
  render::RenderSettings settings;                         // the whole frame: size, background, MSAA
  render::Projection projection = render::Projection::Perspective;
  double orthoHeight = 2;                                  // orthographic view height
  bool captions = true;                                    // the active keyframes' captions
  // Caption glyph size; 0 = render::captionPixels(height). Long captions wrap onto two
  // lines and shrink to fit the width.
  float captionPixels = 0;
  std::optional<std::string> title;                        // in a band at the top of every frame
};

// Where the text of an animation's frames goes: a title band at the top, a caption band at
// the bottom, the picture between them. Fixed for the whole animation, so that the
// picture never changes size (docs/animation.md, "Captions and titles").
struct FrameBands {
  render::TitleBand title;
  int captionHeight = 0;  // 0: no caption band
  float captionPixels = 0;
  int pictureHeight = 0;  // the frame's height less both bands
};

// The bands of an animation: a caption band when captions are on and the timeline has
// keyframes, tall enough for the longest caption of each track (the user's and the tying
// motion's, each wrapped onto at most two lines), and the title band.
core::Result<FrameBands> frameBands(const core::Timeline& timeline, const AnimationLook& look);

// The settings of the picture between the bands (the frame's, with the picture's height).
render::RenderSettings pictureSettings(const AnimationLook& look, const FrameBands& bands);

// Puts frames together: the title band, the picture, and the caption band of the
// keyframes active at the frame's time (the user's caption above the motion's own). Each
// band is drawn once per text and kept.
class FrameComposer {
 public:
  FrameComposer(render::Renderer& renderer, const core::Timeline& timeline, const AnimationLook& look,
                const FrameBands& bands);
  // The frame at timeline time `t` around `picture` (as wide as the frame, bands.pictureHeight tall).
  // Taken by value: without bands the frame is the picture's own pixels, moved, not copied.
  core::Result<std::vector<std::uint8_t>> compose(render::Image picture, double t);

 private:
  // The band of `lines`, drawn now or kept; shared, so that a band pushed out of the kept
  // ones by the next band of the same frame stays alive while that frame is composed.
  core::Result<std::shared_ptr<const render::Image>> band(const std::vector<render::BandLine>& lines, int height);

  render::Renderer* renderer_;
  core::Timeline timeline_;
  AnimationLook look_;
  FrameBands bands_;
  std::vector<std::pair<std::vector<render::BandLine>, std::shared_ptr<const render::Image>>> cache_;  // the last few bands drawn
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

// A frame source that renders `scene` through frameCamera, between the bands. Plans with a
// tying motion (plan.motion) draw through app/exec/tying.hpp's tyingFrames instead;
// Error::internal here.
FrameSource renderedFrames(render::Renderer& renderer, std::shared_ptr<const render::Scene> scene,
                           const AnimationPlan& plan, const AnimationLook& look);

}  // namespace knot::app
