#pragma once
// An off-screen OpenGL 3.3 core context behind a small interface, with two back ends:
// OSMesa (the default) and EGL surfaceless. The renderer draws into its own multisampled
// framebuffer and resolves it into the context's read target.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace knot::render {

struct GlFunctions;

// Which off-screen back end provides the context.
enum class GlBackend {
  OSMesa,           // libOSMesa, llvmpipe (a one-pixel client buffer; frames read back from an FBO)
  EglSurfaceless,   // EGL_PLATFORM_SURFACELESS_MESA; frames read back from an FBO
};

// "osmesa" or "egl".
std::string backendName(GlBackend b);
// The GL back end named by KNOT_GL_BACKEND (osmesa|egl), OSMesa when unset; "recording"
// is the renderer's (Renderer::fromEnvironment), not a GL context.
core::Result<GlBackend> backendFromEnvironment();

// A current GL context that can render w×h images off screen.
class GlContext {
 public:
  virtual ~GlContext();
  virtual GlBackend backend() const = 0;
  // Makes the context current (if another one is), without touching its target.
  virtual core::Result<void> makeCurrent() = 0;
  // Makes the context current with a w×h target to resolve into; call before drawing.
  virtual core::Result<void> prepare(int width, int height) = 0;
  // The framebuffer object to resolve (blit) the finished frame into.
  virtual unsigned resolveFramebuffer() const = 0;
  // After the resolve: glFinish, then the w×h RGBA pixels, top row first.
  virtual core::Result<std::vector<std::uint8_t>> readPixels() = 0;
  // The loaded GL entry points of this context.
  const GlFunctions& gl() const { return *gl_; }
  // GL_RENDERER and GL_VERSION strings, recorded beside goldens.
  const std::string& rendererString() const { return renderer_; }
  const std::string& versionString() const { return version_; }

 protected:
  GlContext();
  std::unique_ptr<GlFunctions> gl_;
  std::string renderer_, version_;
};

// Creates a 3.3 core-profile context. Error::runtime("GL context: …") says why it failed.
core::Result<std::unique_ptr<GlContext>> createGlContext(GlBackend backend);

}  // namespace knot::render
