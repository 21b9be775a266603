#include "render/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "render/gl_functions.hpp"

namespace knot::render {

using core::Error;
using core::Result;

std::string backendName(GlBackend b) { return b == GlBackend::OSMesa ? "osmesa" : "egl"; }

Result<GlBackend> backendFromEnvironment() {
  const char* v = std::getenv("KNOT_GL_BACKEND");
  if (!v || !*v || std::strcmp(v, "osmesa") == 0) return GlBackend::OSMesa;
  if (std::strcmp(v, "egl") == 0) return GlBackend::EglSurfaceless;
  return Error::input(std::string("KNOT_GL_BACKEND: unknown back end '") + v + "' (osmesa, egl or recording)");
}

GlContext::GlContext() : gl_(std::make_unique<GlFunctions>()) {}
GlContext::~GlContext() = default;

namespace {

// Loads the table and the identification strings; an error names missing entry points.
Result<void> loadFunctions(GlFunctions& gl, void* (*getProc)(const char*), std::string& renderer,
                           std::string& version) {
  auto missing = gl.load(getProc);
  if (!missing.empty()) {
    std::string names;
    for (const auto& m : missing) names += (names.empty() ? "" : ", ") + m;
    return Error::runtime("GL context: missing entry points: " + names);
  }
  renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  return core::success();
}

// The single-sampled RGBA8 framebuffer a finished frame is resolved (blitted) into and read
// back from, the same for both back ends. OSMesa's own client buffer is not the target:
// a resolve into it cost about 1 ms more a 1280x720 frame than into this framebuffer
// and a read with a flip (docs/performance.md).
class ResolveTarget {
 public:
  unsigned framebuffer() const { return fbo_; }
  bool fits(int width, int height) const { return fbo_ && width == width_ && height == height_; }

  Result<void> make(const GlFunctions& gl, int width, int height, const char* who) {
    release(gl);
    width_ = width;
    height_ = height;
    gl.GenRenderbuffers(1, &color_);
    gl.BindRenderbuffer(GL_RENDERBUFFER, color_);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl.GenFramebuffers(1, &fbo_);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      release(gl);
      return Error::runtime(std::string("GL context: the ") + who + " resolve framebuffer is incomplete");
    }
    return core::success();
  }

  void release(const GlFunctions& gl) {
    if (!gl.DeleteFramebuffers) return;
    if (fbo_) gl.DeleteFramebuffers(1, &fbo_);
    if (color_) gl.DeleteRenderbuffers(1, &color_);
    fbo_ = color_ = 0;
  }

  // The resolved frame, top row first (GL rows run bottom-up: flipped in place).
  Result<std::vector<std::uint8_t>> read(const GlFunctions& gl) const {
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    std::vector<std::uint8_t> out(row * static_cast<std::size_t>(height_));
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    if (gl.GetError() != GL_NO_ERROR) return Error::runtime("GL context: glReadPixels failed");
    for (int y = 0; y < height_ / 2; ++y)
      std::swap_ranges(out.begin() + std::ptrdiff_t(row * y), out.begin() + std::ptrdiff_t(row * (y + 1)),
                       out.begin() + std::ptrdiff_t(row * (height_ - 1 - y)));
    return out;
  }

 private:
  GLuint fbo_ = 0, color_ = 0;
  int width_ = 0, height_ = 0;
};

// The context this thread last made current. OSMesa and EGL share the thread's GL
// dispatch, but EGL keeps its own record of its current context and does nothing when asked
// for the one it believes current, even where an OSMesa context made current since has
// replaced it: that context's draws would then go to the OSMesa one (glUseProgram of a
// program it does not have: GL_INVALID_VALUE).
thread_local const GlContext* tCurrent = nullptr;

// ---- OSMesa ---------------------------------------------------------------------------

void* osmesaProc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsMesaContext final : public GlContext {
 public:
  ~OsMesaContext() override {
    if (!ctx_) return;
    if (makeCurrent()) target_.release(*gl_);
    OSMesaDestroyContext(ctx_);
    if (tCurrent == this) tCurrent = nullptr;
  }
  GlBackend backend() const override { return GlBackend::OSMesa; }

  Result<void> init() {
    const int attrs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attrs, nullptr);
    if (!ctx_)
      return Error::runtime(
          "GL context: OSMesaCreateContextAttribs returned no OpenGL 3.3 core-profile context "
          "(is libosmesa6 installed with the llvmpipe driver?)");
    if (auto made = makeCurrent(); !made) return made;
    return loadFunctions(*gl_, osmesaProc, renderer_, version_);
  }

  // The client buffer is one pixel: frames are drawn into the renderer's framebuffers and
  // resolved into target_. Made current again only when another context was in between.
  Result<void> makeCurrent() override {
    if (OSMesaGetCurrentContext() != ctx_ && !OSMesaMakeCurrent(ctx_, pixel_, GL_UNSIGNED_BYTE, 1, 1))
      return Error::runtime("GL context: OSMesaMakeCurrent failed");
    tCurrent = this;
    return core::success();
  }

  Result<void> prepare(int width, int height) override {
    if (width <= 0 || height <= 0) return Error::input("GL context: image size must be positive");
    if (auto made = makeCurrent(); !made) return made;
    if (target_.fits(width, height)) return core::success();
    return target_.make(*gl_, width, height, "OSMesa");
  }

  unsigned resolveFramebuffer() const override { return target_.framebuffer(); }

  Result<std::vector<std::uint8_t>> readPixels() override { return target_.read(*gl_); }

 private:
  OSMesaContext ctx_ = nullptr;
  std::uint8_t pixel_[4] = {0, 0, 0, 0};  // the client buffer (1x1)
  ResolveTarget target_;
};

// ---- EGL surfaceless ------------------------------------------------------------------

void* eglProc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

// Every EGL context of the process shares the one surfaceless display, and EGL counts no
// references to it: eglTerminate would end every context on it, another thread's too. So
// the display is initialized under a lock with a count of the contexts that hold it, and
// terminated when the last of them goes.
std::mutex gEglDisplayLock;
int gEglDisplayUsers = 0;

class EglContext final : public GlContext {
 public:
  ~EglContext() override {
    if (display_ != EGL_NO_DISPLAY) {
      if (context_ != EGL_NO_CONTEXT) {
        if (makeCurrent()) target_.release(*gl_);
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
      }
      if (holdsDisplay_) {
        std::lock_guard<std::mutex> lock(gEglDisplayLock);
        if (--gEglDisplayUsers == 0) eglTerminate(display_);
      }
    }
    if (tCurrent == this) tCurrent = nullptr;
  }
  GlBackend backend() const override { return GlBackend::EglSurfaceless; }

  Result<void> init() {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) return Error::runtime("GL context: EGL has no eglGetPlatformDisplayEXT");
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    {
      std::lock_guard<std::mutex> lock(gEglDisplayLock);
      EGLint major = 0, minor = 0;
      if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
        return Error::runtime("GL context: no EGL surfaceless display (EGL_MESA_platform_surfaceless)");
      holdsDisplay_ = true;
      ++gEglDisplayUsers;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) return Error::runtime("GL context: EGL cannot bind the OpenGL API");
    const EGLint attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attrs);
    if (context_ == EGL_NO_CONTEXT)
      return Error::runtime("GL context: eglCreateContext gave no 3.3 core-profile context (error 0x" +
                            hex(eglGetError()) + ")");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      return Error::runtime("GL context: eglMakeCurrent without a surface failed");
    tCurrent = this;
    return loadFunctions(*gl_, eglProc, renderer_, version_);
  }

  // Made current again only when another context was in between; where EGL still
  // believes this one current (tCurrent), released first so that it binds it again.
  Result<void> makeCurrent() override {
    if (tCurrent == this) return core::success();
    if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      return Error::runtime("GL context: eglMakeCurrent failed");
    tCurrent = this;
    return core::success();
  }

  Result<void> prepare(int width, int height) override {
    if (width <= 0 || height <= 0) return Error::input("GL context: image size must be positive");
    if (auto made = makeCurrent(); !made) return made;
    if (target_.fits(width, height)) return core::success();
    return target_.make(*gl_, width, height, "EGL");
  }

  unsigned resolveFramebuffer() const override { return target_.framebuffer(); }

  Result<std::vector<std::uint8_t>> readPixels() override { return target_.read(*gl_); }

 private:
  static std::string hex(EGLint v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%x", static_cast<unsigned>(v));
    return buf;
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  bool holdsDisplay_ = false;  // counted in gEglDisplayUsers
  ResolveTarget target_;
};

}  // namespace

Result<std::unique_ptr<GlContext>> createGlContext(GlBackend backend) {
  if (backend == GlBackend::OSMesa) {
    auto c = std::make_unique<OsMesaContext>();
    auto ok = c->init();
    if (!ok) return ok.error();
    return std::unique_ptr<GlContext>(std::move(c));
  }
  auto c = std::make_unique<EglContext>();
  auto ok = c->init();
  if (!ok) return ok.error();
  return std::unique_ptr<GlContext>(std::move(c));
}

}  // namespace knot::render
