#include "app/exec/animate_render.hpp"

#include "app/exec/values.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "render/camera_pose.hpp"
#include "render/views.hpp"

namespace knot::app {

using core::Error;
using core::Result;

Result<AnimationPlan> planForScene(const AnimateOptions& given, const render::Scene& scene,
                                   const core::CameraPose& start, double aspect, bool fit) {
  core::CameraPose base = start;
  const Eigen::AlignedBox3d box = render::sceneBounds(scene);
  AnimateOptions options = given;
  if (fit && !box.isEmpty()) {
    // Keys without a distance: the distance that fits every key's direction.
    double keyDistance = 1e-6;
    bool keysNeedDistance = false;
    for (core::CameraKey& k : options.cameraKeys) {
      if (k.pose.distance > 0) continue;
      keysNeedDistance = true;
      k.pose.target = box.center();
      core::CameraPose p = k.pose;
      p.distance = 1;
      keyDistance = std::max(keyDistance, render::fitDistance(scene, p, aspect));
    }
    if (keysNeedDistance)
      for (core::CameraKey& k : options.cameraKeys)
        if (k.pose.distance <= 0) k.pose.distance = keyDistance;
  }
  if (fit && !box.isEmpty()) {
    base.target = box.center();
    base.distance = 1;
  }
  auto plan = planAnimation(options, base);
  if (!plan || !fit || box.isEmpty()) return plan;
  // The distance that fits every sampled direction of the whole timeline. Paths that
  // change the distance (zoom, keys) scale from it.
  const core::Timeline& tl = plan->timeline;
  const int samples = std::min(tl.frameCount, 97);
  double need = 0;
  for (int i = 0; i < samples; ++i) {
    const int n = samples > 1 ? static_cast<int>(std::lround(double(i) * (tl.frameCount - 1) / (samples - 1))) : 0;
    core::CameraPose p = plan->camera.poseAt(tl, tl.at(n));
    // Only the direction counts here; the distance the paths give is relative to 1.
    need = std::max(need, render::fitDistance(scene, p, aspect) / p.distance);
  }
  base.distance = need;
  return planAnimation(options, base);
}

render::Camera frameCamera(const AnimationPlan& plan, const core::FrameTime& ft, const AnimationLook& look) {
  return render::cameraFromPose(plan.camera.poseAt(plan.timeline, ft), look.projection, look.orthoHeight);
}

Result<FrameBands> frameBands(const core::Timeline& timeline, const AnimationLook& look) {
  FrameBands b;
  const int W = look.settings.width, H = look.settings.height;
  auto title = render::titleBand(look.title, W, H);
  if (!title) return title.error();
  b.title = *title;
  b.captionPixels = std::min(float(kMaxLabelPixels), look.captionPixels > 0 ? look.captionPixels : render::captionPixels(H));
  if (look.captions && !timeline.keyframes.empty()) {
    // Lines each track needs at most: its longest caption, wrapped.
    int lines = 0;
    for (int track : {core::kUserTrack, core::kMotionTrack}) {
      int most = 0;
      for (const core::Keyframe& k : timeline.keyframes) {
        if (k.track != track) continue;
        auto w = render::wrapText(k.caption.empty() ? k.name : k.caption, b.captionPixels, int(0.94 * W), 2);
        if (!w) return w.error();
        most = std::max(most, int(w->lines.size()));
      }
      lines += most;
    }
    b.captionHeight = render::bandHeight(lines, b.captionPixels);
  }
  // The bands never take more than half the frame.
  const int bands = b.title.height + b.captionHeight;
  if (bands > H / 2) {
    const double shrink = double(H / 2) / bands;
    b.title.height = int(b.title.height * shrink);
    b.captionHeight = H / 2 - b.title.height;
  }
  b.pictureHeight = std::max(1, H - b.title.height - b.captionHeight);
  return b;
}

render::RenderSettings pictureSettings(const AnimationLook& look, const FrameBands& bands) {
  render::RenderSettings s = look.settings;
  s.height = bands.pictureHeight;
  return s;
}

FrameComposer::FrameComposer(render::Renderer& renderer, const core::Timeline& timeline, const AnimationLook& look,
                             const FrameBands& bands)
    : renderer_(&renderer), timeline_(timeline), look_(look), bands_(bands) {}

Result<std::shared_ptr<const render::Image>> FrameComposer::band(const std::vector<render::BandLine>& lines,
                                                                  int height) {
  for (const auto& [key, image] : cache_)
    if (key == lines && image->height == height) return image;
  auto img = render::renderBand(*renderer_, look_.settings.width, height, lines, look_.settings.background,
                                look_.settings.samples);
  if (!img) return img.error();
  if (cache_.size() >= 4) cache_.erase(cache_.begin());
  cache_.emplace_back(lines, std::make_shared<const render::Image>(std::move(img).value()));
  return cache_.back().second;
}

Result<std::vector<std::uint8_t>> FrameComposer::compose(render::Image picture, double t) {
  if (bands_.title.height == 0 && bands_.captionHeight == 0) return std::move(picture.rgba);
  // The bands are held here: drawing the caption band may push the title band out of the cache.
  std::shared_ptr<const render::Image> top, bottom;
  if (bands_.title.height > 0) {
    auto made = band(bands_.title.lines, bands_.title.height);
    if (!made) return made.error();
    top = *made;
  }
  if (bands_.captionHeight > 0) {
    // The user's caption first, then the motion's own, each wrapped onto two lines.
    std::vector<render::BandLine> lines;
    const bool both = !timeline_.captionAt(t, core::kUserTrack).empty();
    for (int track : {core::kUserTrack, core::kMotionTrack}) {
      const std::string text = timeline_.captionAt(t, track);
      if (text.empty()) continue;
      auto w = render::wrapText(text, bands_.captionPixels, int(0.94 * look_.settings.width), 2);
      if (!w) return w.error();
      const render::Color colour =
          both && track == core::kMotionTrack ? render::Color::hex(0x4a5059) : render::Color::hex(0x1b1b1b);
      for (const std::string& l : w->lines) lines.push_back({l, w->pixelSize, colour});
    }
    auto made = band(lines, bands_.captionHeight);
    if (!made) return made.error();
    bottom = *made;
  }
  std::vector<const render::Image*> parts;
  if (top) parts.push_back(top.get());
  parts.push_back(&picture);
  if (bottom) parts.push_back(bottom.get());
  return render::stackImages(parts).rgba;
}

FrameSource renderedFrames(render::Renderer& renderer, std::shared_ptr<const render::Scene> scene,
                           const AnimationPlan& plan, const AnimationLook& look) {
  auto bands = frameBands(plan.timeline, look);
  auto composer = std::make_shared<FrameComposer>(renderer, plan.timeline, look, bands ? *bands : FrameBands{});
  return [&renderer, scene, plan, look, bands, composer](const core::FrameTime& ft) -> Result<std::vector<std::uint8_t>> {
    if (plan.motion)
      return Error::internal("renderedFrames(): a tying motion is drawn by tyingFrames (app/exec/tying.hpp)");
    if (!bands) return bands.error();
    const render::Camera camera = frameCamera(plan, ft, look);
    auto image = renderer.render(*scene, camera, pictureSettings(look, *bands));
    if (!image) return image.error();
    return composer->compose(std::move(image).value(), ft.t);
  };
}

}  // namespace knot::app
