#pragma once
// The recording back end: draws nothing, needs no GL context, and keeps a record of what
// each frame would have drawn (meshes with their sizes and colours, lines, markers, every
// label with its text and pixel position, the camera), so that tests of the interpreter
// and the CLI can check a picture's content without a context. Its images are the
// background colour alone.

#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/base/json.hpp"
#include "render/frame_assembly.hpp"
#include "render/render_backend.hpp"

namespace knot::render {

// What one frame would have drawn.
struct FrameRecord {
  int width = 0, height = 0, samples = 0;
  Color background;
  Camera camera;  // the camera the frame was assembled for
  struct Mesh {
    std::string node;  // the scene node: "rope", "fingers", "diagram", "fixtures", …
    std::size_t vertices = 0, triangles = 0;
    Color color;       // the material's colour
    bool lit = true;
  };
  std::vector<Mesh> meshes;  // flat meshes first, then lit ones, in drawing order
  std::size_t lineSegments = 0;
  std::size_t markers = 0;
  std::vector<FrameLabel> labels;
  bool shadows = false;  // a shadow map was drawn (Effects::shadows, with lit meshes)
  bool outline = false;  // the ropes' outline was drawn

  // The meshes of node `name`.
  std::vector<Mesh> meshesOf(const std::string& name) const;
};

// The record as JSON (one line of a KNOT_RECORD file).
core::Json frameRecordJson(const FrameRecord& record);

// Collects the frames a recording back end draws; with a path, also appends each as one
// JSON line to that file.
class FrameRecorder {
 public:
  explicit FrameRecorder(std::string jsonLinesPath = {});
  void add(FrameRecord record);
  std::vector<FrameRecord> frames() const;
  void clear();

 private:
  mutable std::mutex mutex_;
  std::string path_;
  std::vector<FrameRecord> frames_;
};

// A back end that records into `recorder`.
std::unique_ptr<RenderBackend> createRecordingBackend(std::shared_ptr<FrameRecorder> recorder);

}  // namespace knot::render
