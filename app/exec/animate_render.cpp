#include "app/exec/animate_render.hpp"

#include "app/exec/values.hpp"

#include <algorithm>
#include <cmath>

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

namespace {

// Words of `text` greedily joined into lines of at most `width` characters (a longer
// word keeps a line of its own).
std::vector<std::string> wrapWords(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flush = [&] {
    if (word.empty()) return;
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char c : text) {
    if (c == ' ') flush();
    else word += c;
  }
  flush();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

render::Scene frameScene(const render::Scene& scene, const AnimationPlan& plan, const core::FrameTime& ft,
                         const render::Camera& camera, const AnimationLook& look) {
  render::Scene s = scene;
  if (!look.captions) return s;
  const std::string caption = plan.timeline.captionAt(ft.t);
  if (caption.empty()) return s;
  const int w = look.settings.width, h = look.settings.height;
  float px = std::min(float(kMaxLabelPixels), look.captionPixels > 0 ? look.captionPixels : std::max(12.0f, h / 20.0f));
  // A long caption (a long code after "tied: ") is wrapped at spaces onto up to three
  // lines, then shrunk until it fits the width; glyphs of the caption font average
  // about 0.52 of their height across.
  std::vector<std::string> lines;
  for (;;) {
    const std::size_t perLine = std::max<std::size_t>(1, static_cast<std::size_t>(0.94f * w / (0.52f * px)));
    lines = wrapWords(caption, perLine);
    bool fits = lines.size() <= 3;
    for (const std::string& l : lines) fits = fits && l.size() <= perLine;
    if (fits || px <= 6.0f) break;
    px = std::max(6.0f, px * 0.9f);
  }
  render::LabelsNode labels;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double y = h - 1.6 * px - 1.25 * px * double(lines.size() - 1 - i);
    labels.labels.push_back(render::screenLabel(camera, w, h, w / 2.0, y, lines[i], px));
  }
  s.root.add(render::makeNode("caption", labels));
  return s;
}

FrameSource renderedFrames(render::Renderer& renderer, const render::Scene& scene, const AnimationPlan& plan,
                           const AnimationLook& look) {
  return [&renderer, &scene, plan, look](const core::FrameTime& ft) -> Result<std::vector<std::uint8_t>> {
    if (plan.motion)
      return Error::internal("renderedFrames(): a tying motion is drawn by tyingFrames (app/exec/tying.hpp)");
    const render::Camera camera = frameCamera(plan, ft, look);
    auto image = renderer.render(frameScene(scene, plan, ft, camera, look), camera, look.settings);
    if (!image) return image.error();
    return std::move(image).value().rgba;
  };
}

}  // namespace knot::app
