#include "render/renderer.hpp"

#include <cstdlib>
#include <cstring>

namespace knot::render {

using core::Error;
using core::Result;

Renderer::Renderer(std::unique_ptr<RenderBackend> backend) : backend_(std::move(backend)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(GlBackend backend) {
  auto b = createGlBackend(backend);
  if (!b) return b.error();
  return std::make_unique<Renderer>(std::move(b).value());
}

std::unique_ptr<Renderer> Renderer::recording(std::shared_ptr<FrameRecorder> recorder) {
  return std::make_unique<Renderer>(createRecordingBackend(std::move(recorder)));
}

Result<std::unique_ptr<Renderer>> Renderer::fromEnvironment() {
  const char* v = std::getenv("KNOT_GL_BACKEND");
  if (v && std::strcmp(v, "recording") == 0) {
    const char* file = std::getenv("KNOT_RECORD");
    return recording(std::make_shared<FrameRecorder>(file ? file : ""));
  }
  auto backend = backendFromEnvironment();
  if (!backend) return backend.error();
  return create(backend.value());
}

Result<std::unique_ptr<Renderer>> Renderer::parallelTwin() const {
  const RendererInfo& mine = info();
  GlBackend other;
  if (mine.backend == "osmesa") other = GlBackend::EglSurfaceless;
  else if (mine.backend == "egl") other = GlBackend::OSMesa;
  else return Error::runtime("Renderer::parallelTwin(): a " + mine.backend + " renderer has no twin");
  auto twin = create(other);
  if (!twin) return twin.error();
  const RendererInfo& theirs = (*twin)->info();
  if (theirs.glRenderer != mine.glRenderer || theirs.glVersion != mine.glVersion || theirs.maxSamples != mine.maxSamples)
    return Error::runtime("Renderer::parallelTwin(): the " + theirs.backend + " back end draws with '" +
                          theirs.glRenderer + "' (" + theirs.glVersion + "), not '" + mine.glRenderer + "' (" +
                          mine.glVersion + ")");
  return twin;
}

TwinRasterizerThreads::TwinRasterizerThreads() {
  if (std::getenv("LP_NUM_THREADS")) return;
  set_ = ::setenv("LP_NUM_THREADS", "0", 0) == 0;
}

TwinRasterizerThreads::~TwinRasterizerThreads() {
  if (set_) ::unsetenv("LP_NUM_THREADS");
}

const RendererInfo& Renderer::info() const { return backend_->info(); }

std::vector<std::string> Renderer::programNames() const { return backend_->programNames(); }

const FrameAssembler::CacheStats& Renderer::cacheStats() const { return assembler_.lastStats(); }

Result<Image> Renderer::render(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  const int W = settings.width, H = settings.height;
  if (W <= 0 || H <= 0 || W > 16384 || H > 16384)
    return Error::input("Renderer::render(): image size " + std::to_string(W) + "x" + std::to_string(H) +
                        " is out of range (1 … 16384)");
  auto frame = assembler_.assemble(scene, camera, W, H);
  if (!frame) return frame.error();
  return backend_->draw(*frame, settings);
}

}  // namespace knot::render
