#include "render/recording_backend.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace knot::render {

using core::Json;
using core::Result;

std::vector<FrameRecord::Mesh> FrameRecord::meshesOf(const std::string& name) const {
  std::vector<Mesh> out;
  for (const Mesh& m : meshes)
    if (m.node == name) out.push_back(m);
  return out;
}

namespace {

Json colourJson(const Color& c) {
  Json a = Json::array();
  for (float v : {c.r, c.g, c.b, c.a}) a.push(static_cast<double>(v));
  return a;
}

class RecordingBackend : public RenderBackend {
 public:
  explicit RecordingBackend(std::shared_ptr<FrameRecorder> recorder) : recorder_(std::move(recorder)) {
    info_.backend = "recording";
    info_.glRenderer = "none";
    info_.glVersion = "none";
    info_.maxSamples = 16;
  }
  const RendererInfo& info() const override { return info_; }

  Result<Image> draw(const Frame& frame, const RenderSettings& settings) override {
    FrameRecord r;
    r.width = settings.width;
    r.height = settings.height;
    r.samples = settings.samples;
    r.background = settings.background;
    r.camera = frame.camera.source;
    for (const auto* list : {&frame.flat, &frame.lit})
      for (const DrawMesh& m : *list)
        r.meshes.push_back({m.node, m.mesh->vertexCount(), m.mesh->triangleCount(), m.material.color, m.material.lit});
    r.lineSegments = frame.lines.size() / 4;
    r.markers = frame.markers.size() / 4 + frame.badges.size() / 4;
    r.labels = frame.labels;
    r.shadows = frame.shadow.has_value();
    r.outline = frame.effects.outline &&
                std::any_of(frame.lit.begin(), frame.lit.end(), [](const DrawMesh& m) { return m.outline; });
    if (recorder_) recorder_->add(std::move(r));
    Image img(settings.width, settings.height);
    const Color& bg = settings.background;
    const std::uint8_t px[4] = {channel(bg.r), channel(bg.g), channel(bg.b), channel(bg.a)};
    for (std::size_t i = 0; i < img.rgba.size(); i += 4)
      for (int c = 0; c < 4; ++c) img.rgba[i + c] = px[c];
    return img;
  }

 private:
  static std::uint8_t channel(float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  }
  std::shared_ptr<FrameRecorder> recorder_;
  RendererInfo info_;
};

}  // namespace

Json frameRecordJson(const FrameRecord& r) {
  Json j = Json::object();
  j.set("width", r.width);
  j.set("height", r.height);
  j.set("samples", r.samples);
  j.set("background", colourJson(r.background));
  Json cam = Json::object();
  cam.set("projection", r.camera.projection == Projection::Orthographic ? "orthographic" : "perspective");
  cam.set("azimuth", r.camera.azimuthDeg);
  cam.set("elevation", r.camera.elevationDeg);
  cam.set("distance", r.camera.distance);
  Json target = Json::array();
  for (int k = 0; k < 3; ++k) target.push(r.camera.target[k]);
  cam.set("target", target);
  cam.set("fov", r.camera.fovYDeg);
  j.set("camera", cam);
  j.set("shadows", r.shadows);
  j.set("outline", r.outline);
  Json meshes = Json::array();
  for (const FrameRecord::Mesh& m : r.meshes) {
    Json o = Json::object();
    o.set("node", m.node);
    o.set("vertices", m.vertices);
    o.set("triangles", m.triangles);
    o.set("color", colourJson(m.color));
    o.set("lit", m.lit);
    meshes.push(o);
  }
  j.set("meshes", meshes);
  j.set("line_segments", r.lineSegments);
  j.set("markers", r.markers);
  Json labels = Json::array();
  for (const FrameLabel& l : r.labels) {
    Json o = Json::object();
    o.set("text", l.text);
    Json at = Json::array();
    at.push(l.pixel.x());
    at.push(l.pixel.y());
    o.set("pixel", at);
    o.set("size", l.pixelSize);
    labels.push(o);
  }
  j.set("labels", labels);
  return j;
}

FrameRecorder::FrameRecorder(std::string path) : path_(std::move(path)) {}

void FrameRecorder::add(FrameRecord record) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!path_.empty()) {
    std::ofstream out(path_, std::ios::app);
    out << frameRecordJson(record).dump(-1) << '\n';
  }
  frames_.push_back(std::move(record));
}

std::vector<FrameRecord> FrameRecorder::frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frames_;
}

void FrameRecorder::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  frames_.clear();
}

std::unique_ptr<RenderBackend> createRecordingBackend(std::shared_ptr<FrameRecorder> recorder) {
  return std::make_unique<RecordingBackend>(std::move(recorder));
}

}  // namespace knot::render
