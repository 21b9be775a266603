#pragma once
// The off-screen GL renderer: draws a Scene through a Camera into an Image.

#include <memory>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "render/camera.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"
#include "render/tessellate.hpp"

namespace knot::render {

// Per-frame settings chosen by the caller.
struct RenderSettings {
  int width = 1280;
  int height = 720;
  Color background = Color::hex(0xffffff);
  int samples = 4;  // MSAA samples (1 = none); capped at GL_MAX_SAMPLES
};

// What the renderer runs on (recorded beside goldens and benchmark figures).
struct RendererInfo {
  std::string backend;     // "osmesa" or "egl"
  std::string glRenderer;  // GL_RENDERER
  std::string glVersion;   // GL_VERSION
  int maxSamples = 0;      // GL_MAX_SAMPLES
};

// Owns a GL context, the compiled shader programs and the font atlas. Not thread-safe;
// one per thread. Scenes are uploaded on every render call (no caching between frames).
class Renderer {
 public:
  // Creates the context and compiles every shader program. Errors are Error::runtime
  // ("GL context: …", "shader …: …"); the CLI maps them to exit code 3.
  static core::Result<std::unique_ptr<Renderer>> create(GlBackend backend = GlBackend::OSMesa);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders one frame.
  core::Result<Image> render(const Scene& scene, const Camera& camera, const RenderSettings& settings);

  const RendererInfo& info() const;
  // Names of the shader programs, each compiled and linked by create().
  std::vector<std::string> programNames() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The triangle meshes (diagram strokes, then lit meshes) a w×h frame of the scene draws, in
// world coordinates, tessellated exactly as Renderer::render does (no GL needed). For the
// benchmark's floor program and for tests.
core::Result<std::vector<NamedMesh>> frameMeshes(const Scene& scene, const Camera& camera, int width, int height);

// Compiles and links one program from embedded shaders/<name>.vert and <name>.frag in the
// current context; returns the GL program id. Error::runtime("shader <file>: <log>").
core::Result<unsigned> buildProgram(const GlContext& context, const std::string& name);

// Names of every shader program in shaders/ (each has a .vert and a .frag).
const std::vector<std::string>& shaderProgramNames();

}  // namespace knot::render
