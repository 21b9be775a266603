#pragma once
// The renderer: assembles a Scene seen through a Camera into a frame (GL-free, cached
// across frames) and has a back end draw it into an Image.

#include <memory>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "render/camera.hpp"
#include "render/frame_assembly.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/recording_backend.hpp"
#include "render/render_backend.hpp"
#include "render/scene.hpp"

namespace knot::render {

// Owns a frame assembler and a back end. Not thread-safe; one per thread.
class Renderer {
 public:
  // A renderer drawing with GL: the context and every shader program are created here.
  // Errors are Error::runtime ("GL context: …", "shader …: …"); the CLI maps them to
  // exit code 3.
  static core::Result<std::unique_ptr<Renderer>> create(GlBackend backend = GlBackend::OSMesa);
  // The renderer the environment asks for: KNOT_GL_BACKEND=osmesa (the default), egl, or
  // recording (no GL; with KNOT_RECORD=FILE each frame's record is appended to FILE as a
  // JSON line: docs/rendering.md).
  static core::Result<std::unique_ptr<Renderer>> fromEnvironment();
  // A renderer that draws nothing and records each frame into `recorder`: no GL needed.
  static std::unique_ptr<Renderer> recording(std::shared_ptr<FrameRecorder> recorder);
  // Another renderer drawing the same pixels as this one on a screen of its own, so that
  // two threads can render frames at once and fill each other's idle time (an animation's
  // frames: app/exec/animation.hpp). llvmpipe's rasterizer threads belong to a screen, and
  // a process has one screen per back end, so a second renderer on the same back end would
  // share this one's; the twin is on the other GL back end (OSMesa's twin is on EGL, EGL's
  // on OSMesa), and only when its GL_RENDERER, GL_VERSION and sample limit are this one's. An animation opens it with no rasterizer threads of its own
  // (TwinRasterizerThreads, below). Error::runtime when there is
  // none: a recording renderer, the other back end missing, or another driver behind it.
  // Made current in the calling thread, like create().
  core::Result<std::unique_ptr<Renderer>> parallelTwin() const;
  // Any back end.
  explicit Renderer(std::unique_ptr<RenderBackend> backend);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders one frame. Error::input for a size outside 1 … 16384.
  core::Result<Image> render(const Scene& scene, const Camera& camera, const RenderSettings& settings);

  const RendererInfo& info() const;
  // Names of the shader programs, each compiled and linked by create().
  std::vector<std::string> programNames() const;
  // What the last frame tessellated anew and took from the assembler's cache.
  const FrameAssembler::CacheStats& cacheStats() const;

 private:
  FrameAssembler assembler_;
  std::unique_ptr<RenderBackend> backend_;
};

// While one lives, the screen a renderer's twin opens (Renderer::parallelTwin) has no
// rasterizer threads of its own: llvmpipe's LP_NUM_THREADS=0, so the thread that draws with
// the twin rasterizes its frames itself. With two renderers on two cores, a second set of
// rasterizer threads only contends with the first: a 1280x720 orbit takes about 5 % longer
// with it (docs/performance.md). The renderer already made keeps its screen and its
// threads, so a single image, drawn with no twin, keeps them too. Nothing changes where the
// environment already sets LP_NUM_THREADS.
//
// llvmpipe reads the variable when a screen opens, so this sets the process's environment
// and restores it when it goes: make it, and let it go, while no other thread of the
// process can read the environment (before an animation's threads start, after they end).
class TwinRasterizerThreads {
 public:
  TwinRasterizerThreads();
  ~TwinRasterizerThreads();
  TwinRasterizerThreads(const TwinRasterizerThreads&) = delete;
  TwinRasterizerThreads& operator=(const TwinRasterizerThreads&) = delete;
  // Whether this one set the variable (false where the environment had it).
  bool active() const { return set_; }

 private:
  bool set_ = false;
};

}  // namespace knot::render
