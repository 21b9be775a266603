// The GL back end: uploads an assembled frame and draws it with the shaders of shaders/
// into a multisampled framebuffer, then resolves and reads the pixels (docs/rendering.md).
#include <algorithm>
#include <cmath>
#include <map>

#include "render/embedded_shaders.hpp"
#include "render/gl_functions.hpp"
#include "render/render_backend.hpp"
#include "render/text.hpp"

namespace knot::render {

using core::Error;
using core::Result;
using Eigen::Matrix4d;
using Eigen::Vector3d;

const std::vector<std::string>& shaderProgramNames() {
  static const std::vector<std::string> names = {"mesh", "line", "marker", "text"};
  return names;
}

namespace {

Result<GLuint> compileShader(const GlFunctions& gl, GLenum type, const std::string& file) {
  const std::string src = embeddedShader(file);
  if (src.empty()) return Error::internal("shader " + file + ": not embedded (missing from shaders/?)");
  const GLuint s = gl.CreateShader(type);
  const char* p = src.c_str();
  gl.ShaderSource(s, 1, &p, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
    gl.DeleteShader(s);
    return Error::runtime("shader " + file + ": " + log);
  }
  return s;
}

}  // namespace

Result<unsigned> buildProgram(const GlContext& context, const std::string& name) {
  const GlFunctions& gl = context.gl();
  auto vs = compileShader(gl, GL_VERTEX_SHADER, name + ".vert");
  if (!vs) return vs.error();
  auto fs = compileShader(gl, GL_FRAGMENT_SHADER, name + ".frag");
  if (!fs) {
    gl.DeleteShader(vs.value());
    return fs.error();
  }
  const GLuint prog = gl.CreateProgram();
  gl.AttachShader(prog, vs.value());
  gl.AttachShader(prog, fs.value());
  gl.LinkProgram(prog);
  gl.DeleteShader(vs.value());
  gl.DeleteShader(fs.value());
  GLint ok = 0;
  gl.GetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {0};
    gl.GetProgramInfoLog(prog, sizeof log, nullptr, log);
    gl.DeleteProgram(prog);
    return Error::runtime("shader program " + name + ": link failed: " + log);
  }
  return prog;
}

namespace {

// GlBackend (the enum) names the context; this class draws with it.
class GlRenderBackend final : public RenderBackend {
 public:
  ~GlRenderBackend() override {
    if (!ctx) return;
    const GlFunctions& g = gl();
    for (auto& [n, p] : programs) g.DeleteProgram(p);
    for (auto& [s, t] : textures) g.DeleteTextures(1, &t);
    releaseFramebuffer();
  }

  static Result<std::unique_ptr<RenderBackend>> create(GlBackend backend) {
    auto b = std::make_unique<GlRenderBackend>();
    auto ctx = createGlContext(backend);
    if (!ctx) return ctx.error();
    b->ctx = std::move(ctx).value();
    b->info_.backend = backendName(backend);
    b->info_.glRenderer = b->ctx->rendererString();
    b->info_.glVersion = b->ctx->versionString();
    b->gl().GetIntegerv(GL_MAX_SAMPLES, &b->info_.maxSamples);
    for (const std::string& name : shaderProgramNames()) {
      auto prog = buildProgram(*b->ctx, name);
      if (!prog) return prog.error();
      b->programs[name] = prog.value();
    }
    return std::unique_ptr<RenderBackend>(std::move(b));
  }

  const RendererInfo& info() const override { return info_; }

  std::vector<std::string> programNames() const override {
    std::vector<std::string> out;
    for (const auto& [n, p] : programs) out.push_back(n);
    return out;
  }

  Result<Image> draw(const Frame& frame, const RenderSettings& settings) override;

 private:
  std::unique_ptr<GlContext> ctx;
  RendererInfo info_;
  std::map<std::string, GLuint> programs;
  GLuint fbo = 0, colorRb = 0, depthRb = 0;
  int fbW = 0, fbH = 0, fbSamples = 0;
  std::map<int, GLuint> textures;  // the glyph atlas of each pixel size

  const GlFunctions& gl() const { return ctx->gl(); }
  GLint loc(GLuint prog, const char* name) const { return gl().GetUniformLocation(prog, name); }

  void releaseFramebuffer() {
    const GlFunctions& g = gl();
    if (fbo) g.DeleteFramebuffers(1, &fbo);
    if (colorRb) g.DeleteRenderbuffers(1, &colorRb);
    if (depthRb) g.DeleteRenderbuffers(1, &depthRb);
    fbo = colorRb = depthRb = 0;
  }

  Result<void> ensureFramebuffer(int w, int h, int samples) {
    if (fbo && w == fbW && h == fbH && samples == fbSamples) return core::success();
    releaseFramebuffer();
    const GlFunctions& g = gl();
    g.GenRenderbuffers(1, &colorRb);
    g.BindRenderbuffer(GL_RENDERBUFFER, colorRb);
    g.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_RGBA8, w, h);
    g.GenRenderbuffers(1, &depthRb);
    g.BindRenderbuffer(GL_RENDERBUFFER, depthRb);
    g.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_DEPTH_COMPONENT24, w, h);
    g.GenFramebuffers(1, &fbo);
    g.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorRb);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthRb);
    if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      releaseFramebuffer();
      return Error::runtime("Renderer::render(): the " + std::to_string(samples) +
                            "x multisampled framebuffer is incomplete");
    }
    fbW = w, fbH = h, fbSamples = samples;
    return core::success();
  }

  // The texture of a glyph atlas, uploaded on first use.
  GLuint texture(const FontAtlas& atlas) {
    auto it = textures.find(atlas.pixelSize());
    if (it != textures.end()) return it->second;
    const GlFunctions& g = gl();
    GLuint tex = 0;
    g.GenTextures(1, &tex);
    g.BindTexture(GL_TEXTURE_2D, tex);
    g.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    g.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas.width(), atlas.height(), 0, GL_RED, GL_UNSIGNED_BYTE,
                 atlas.alpha().data());
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    textures.emplace(atlas.pixelSize(), tex);
    return tex;
  }

  // Uploads interleaved vertex data and 32-bit indices; draws triangles; frees the buffers.
  // `attribs`: (location, components, float offset) over a stride of `stride` floats.
  void drawTriangles(const float* data, std::size_t floats, int stride, const std::vector<std::array<int, 3>>& attribs,
                     const std::uint32_t* indices, std::size_t count) {
    if (count == 0) return;
    const GlFunctions& g = gl();
    GLuint vao = 0, vbo = 0, ebo = 0;
    g.GenVertexArrays(1, &vao);
    g.BindVertexArray(vao);
    g.GenBuffers(1, &vbo);
    g.BindBuffer(GL_ARRAY_BUFFER, vbo);
    g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(floats * sizeof(float)), data, GL_STREAM_DRAW);
    for (const auto& a : attribs) {
      g.EnableVertexAttribArray(GLuint(a[0]));
      g.VertexAttribPointer(GLuint(a[0]), a[1], GL_FLOAT, GL_FALSE, GLsizei(stride * sizeof(float)),
                            reinterpret_cast<const void*>(std::uintptr_t(a[2]) * sizeof(float)));
    }
    g.GenBuffers(1, &ebo);
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    g.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(count * sizeof(std::uint32_t)), indices, GL_STREAM_DRAW);
    g.DrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT, nullptr);
    g.BindVertexArray(0);
    g.DeleteBuffers(1, &ebo);
    g.DeleteBuffers(1, &vbo);
    g.DeleteVertexArrays(1, &vao);
  }
  template <class V>
  void drawTriangles(const std::vector<V>& v, int stride, const std::vector<std::array<int, 3>>& attribs,
                     const std::uint32_t* indices, std::size_t count) {
    drawTriangles(reinterpret_cast<const float*>(v.data()), v.size() * (sizeof(V) / sizeof(float)), stride, attribs,
                  indices, count);
  }
};

Result<Image> GlRenderBackend::draw(const Frame& frame, const RenderSettings& settings) {
  const int W = settings.width, H = settings.height;
  auto prepared = ctx->prepare(W, H);
  if (!prepared) return prepared.error();
  const int samples = std::clamp(settings.samples, 1, std::max(1, info_.maxSamples));
  if (auto fb = ensureFramebuffer(W, H, samples); !fb) return fb.error();
  const GlFunctions& g = gl();
  const FrameCamera& fc = frame.camera;
  const Eigen::Matrix4f viewF = fc.view.cast<float>(), projF = fc.proj.cast<float>(), vpF = fc.viewProj.cast<float>();

  g.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  g.Viewport(0, 0, W, H);
  const Color& bg = settings.background;
  g.ClearColor(bg.r, bg.g, bg.b, bg.a);
  g.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  g.Enable(GL_DEPTH_TEST);
  g.DepthFunc(GL_LEQUAL);
  g.Disable(GL_CULL_FACE);
  g.Enable(GL_BLEND);
  g.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  // Lines (grid first: later opaque geometry covers it).
  if (!frame.lineBatches.empty()) {
    const GLuint prog = programs.at("line");
    g.UseProgram(prog);
    g.UniformMatrix4fv(loc(prog, "u_viewProjection"), 1, GL_FALSE, vpF.data());
    g.Uniform2f(loc(prog, "u_viewport"), float(W), float(H));
    g.DepthMask(GL_FALSE);
    for (const LineBatch& b : frame.lineBatches) {
      g.Uniform1f(loc(prog, "u_width"), b.width);
      drawTriangles(frame.lines, 11, {{{0, 3, 0}}, {{1, 3, 3}}, {{2, 1, 6}}, {{3, 4, 7}}},
                    frame.lineIdx.data() + b.firstIndex, b.count);
    }
    g.DepthMask(GL_TRUE);
  }

  // Meshes: flat diagram strokes, then lit meshes.
  {
    const GLuint prog = programs.at("mesh");
    g.UseProgram(prog);
    g.UniformMatrix4fv(loc(prog, "u_view"), 1, GL_FALSE, viewF.data());
    g.UniformMatrix4fv(loc(prog, "u_projection"), 1, GL_FALSE, projF.data());
    g.Uniform1i(loc(prog, "u_orthographic"), fc.orthographic ? 1 : 0);
    const Lights& lights = frame.lights;
    const Vector3d key = lights.key.direction.normalized(), rim = lights.rim.direction.normalized();
    auto lightColor = [](const Light& l) {
      return Eigen::Vector3f(l.color.r * l.intensity, l.color.g * l.intensity, l.color.b * l.intensity);
    };
    const Eigen::Vector3f kc = lightColor(lights.key), rc = lightColor(lights.rim);
    g.Uniform3f(loc(prog, "u_keyDirection"), float(key.x()), float(key.y()), float(key.z()));
    g.Uniform3f(loc(prog, "u_keyColor"), kc.x(), kc.y(), kc.z());
    g.Uniform3f(loc(prog, "u_rimDirection"), float(rim.x()), float(rim.y()), float(rim.z()));
    g.Uniform3f(loc(prog, "u_rimColor"), rc.x(), rc.y(), rc.z());
    auto drawMesh = [&](const DrawMesh& dm) {
      const TriMesh& m = *dm.mesh;
      if (m.indices.empty()) return;
      const Material& mat = dm.material;
      const Eigen::Matrix4f model = dm.model.matrix().cast<float>();
      const Eigen::Matrix3f nm = (fc.view.topLeftCorner<3, 3>() * dm.model.linear().inverse().transpose()).cast<float>();
      g.UniformMatrix4fv(loc(prog, "u_model"), 1, GL_FALSE, model.data());
      g.UniformMatrix3fv(loc(prog, "u_normalMatrix"), 1, GL_FALSE, nm.data());
      g.Uniform1i(loc(prog, "u_lit"), mat.lit ? 1 : 0);
      g.Uniform1f(loc(prog, "u_ambient"), mat.ambient * lights.ambient);
      g.Uniform1f(loc(prog, "u_diffuse"), mat.diffuse);
      g.Uniform1f(loc(prog, "u_specular"), mat.specular);
      g.Uniform1f(loc(prog, "u_shininess"), mat.shininess);
      g.Uniform1f(loc(prog, "u_rim"), mat.rim);
      std::vector<float> data;
      data.reserve(m.positions.size() * 10);
      for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const Color c = m.colors.empty() ? mat.color : m.colors[i];
        data.insert(data.end(), {m.positions[i].x(), m.positions[i].y(), m.positions[i].z(), m.normals[i].x(),
                                 m.normals[i].y(), m.normals[i].z(), c.r, c.g, c.b, c.a});
      }
      drawTriangles(data.data(), data.size(), 10, {{{0, 3, 0}}, {{1, 3, 3}}, {{2, 4, 6}}}, m.indices.data(),
                    m.indices.size());
    };
    // Opaque meshes skip blending (with 4x MSAA its read-modify-write is a large share of
    // the frame); a material with alpha < 1 blends.
    auto drawAll = [&](const std::vector<DrawMesh>& list) {
      for (const DrawMesh& dm : list) {
        const bool blend = dm.material.color.a < 1 ||
                           std::any_of(dm.mesh->colors.begin(), dm.mesh->colors.end(), [](const Color& c) { return c.a < 1; });
        if (blend) g.Enable(GL_BLEND);
        else g.Disable(GL_BLEND);
        drawMesh(dm);
      }
      g.Enable(GL_BLEND);
    };
    drawAll(frame.flat);
    drawAll(frame.lit);
  }

  // Overlays: markers, badges and labels, on top of everything.
  g.Disable(GL_DEPTH_TEST);
  auto drawMarkers = [&](const std::vector<MarkerVertex>& mv, const std::vector<std::uint32_t>& idx) {
    if (idx.empty()) return;
    const GLuint prog = programs.at("marker");
    g.UseProgram(prog);
    g.UniformMatrix4fv(loc(prog, "u_viewProjection"), 1, GL_FALSE, vpF.data());
    g.Uniform2f(loc(prog, "u_viewport"), float(W), float(H));
    drawTriangles(mv, 13, {{{0, 3, 0}}, {{1, 2, 3}}, {{2, 4, 5}}, {{3, 4, 9}}}, idx.data(), idx.size());
  };
  drawMarkers(frame.markers, frame.markerIdx);
  if (!frame.text.empty()) {
    drawMarkers(frame.badges, frame.badgeIdx);
    const GLuint prog = programs.at("text");
    g.UseProgram(prog);
    g.Uniform2f(loc(prog, "u_viewport"), float(W), float(H));
    g.Uniform1i(loc(prog, "u_atlas"), 0);
    g.Uniform4f(loc(prog, "u_haloColor"), bg.r, bg.g, bg.b, 0.9f);
    g.ActiveTexture(GL_TEXTURE0);
    for (const TextBatch& t : frame.text) {
      g.BindTexture(GL_TEXTURE_2D, texture(*t.atlas));
      g.Uniform2f(loc(prog, "u_texel"), 1.0f / t.atlas->width(), 1.0f / t.atlas->height());
      g.Uniform1f(loc(prog, "u_haloRadius"), std::max(1.5f, t.pixelSize * 0.14f));
      drawTriangles(t.vertices, 8, {{{0, 2, 0}}, {{1, 2, 2}}, {{2, 4, 4}}}, t.indices.data(), t.indices.size());
    }
  }
  g.Enable(GL_DEPTH_TEST);

  // Resolve and read.
  g.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  g.BindFramebuffer(GL_DRAW_FRAMEBUFFER, ctx->resolveFramebuffer());
  g.BlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  if (const GLenum err = g.GetError(); err != GL_NO_ERROR)
    return Error::runtime("Renderer::render(): GL error 0x" + std::to_string(err) + " while drawing");
  auto pixels = ctx->readPixels();
  if (!pixels) return pixels.error();
  Image img;
  img.width = W;
  img.height = H;
  img.rgba = std::move(pixels).value();
  return img;
}

}  // namespace

Result<std::unique_ptr<RenderBackend>> createGlBackend(GlBackend backend) { return GlRenderBackend::create(backend); }

}  // namespace knot::render
