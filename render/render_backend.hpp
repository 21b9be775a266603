#pragma once
// What draws an assembled frame (render/frame_assembly.hpp) into pixels: the GL back end
// (OSMesa or EGL, llvmpipe) or the recording one, which needs no GL and keeps what would
// have been drawn (render/recording_backend.hpp). Polyscope's engine interface with its
// mock back end is the model.

#include <memory>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "render/frame_assembly.hpp"
#include "render/gl_context.hpp"
#include "render/image.hpp"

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
  std::string backend;     // "osmesa", "egl" or "recording"
  std::string glRenderer;  // GL_RENDERER ("none" when recording)
  std::string glVersion;   // GL_VERSION
  int maxSamples = 0;      // GL_MAX_SAMPLES
};

// Draws frames.
class RenderBackend {
 public:
  virtual ~RenderBackend() = default;
  virtual const RendererInfo& info() const = 0;
  // Draws one assembled frame of settings.width × settings.height pixels.
  virtual core::Result<Image> draw(const Frame& frame, const RenderSettings& settings) = 0;
  // Names of the shader programs it compiled (none when recording).
  virtual std::vector<std::string> programNames() const { return {}; }
};

// The GL back end: a context of `backend` with every shader program compiled.
// Error::runtime ("GL context: …", "shader …: …").
core::Result<std::unique_ptr<RenderBackend>> createGlBackend(GlBackend backend);

// Compiles and links one program from embedded shaders/<name>.vert and <name>.frag in the
// current context; returns the GL program id. Error::runtime("shader <file>: <log>").
// `defines` (lines of `#define NAME VALUE`) go after each shader's `#version` line, to
// build a variant (mesh.frag's KB_SHADOWS).
core::Result<unsigned> buildProgram(const GlContext& context, const std::string& name, const std::string& defines = {});

// Names of every shader program in shaders/ (each has a .vert and a .frag).
const std::vector<std::string>& shaderProgramNames();

}  // namespace knot::render
