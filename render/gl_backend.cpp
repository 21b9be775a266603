// The GL back end: uploads an assembled frame and draws it with the shaders of shaders/
// into a multisampled framebuffer, then resolves and reads the pixels (docs/rendering.md).
#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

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
  static const std::vector<std::string> names = {"mesh", "line", "marker", "text", "shadow", "ground", "outline"};
  return names;
}

namespace {

// The text of a shader with each `#include "FILE"` line replaced by that embedded file, and
// `defines` (lines of `#define NAME VALUE`) put after its `#version` line.
Result<std::string> shaderSource(const std::string& file, const std::string& defines) {
  std::string src = embeddedShader(file);
  if (src.empty()) return Error::internal("shader " + file + ": not embedded (missing from shaders/?)");
  if (!defines.empty()) {
    const std::size_t eol = src.find('\n');
    if (src.rfind("#version", 0) != 0 || eol == std::string::npos)
      return Error::internal("shader " + file + ": defines need a first line of #version");
    src.insert(eol + 1, defines);
  }
  const std::string directive = "#include \"";
  for (std::size_t at = src.find(directive); at != std::string::npos; at = src.find(directive, at)) {
    const std::size_t close = src.find('"', at + directive.size());
    if (close == std::string::npos) return Error::internal("shader " + file + ": unterminated #include");
    const std::string name = src.substr(at + directive.size(), close - at - directive.size());
    const std::string text = embeddedShader(name);
    if (text.empty()) return Error::internal("shader " + file + ": #include \"" + name + "\" is not embedded");
    src.replace(at, close + 1 - at, text);
    at += text.size();  // no nested includes
  }
  return src;
}

Result<GLuint> compileShader(const GlFunctions& gl, GLenum type, const std::string& file, const std::string& defines) {
  auto source = shaderSource(file, defines);
  if (!source) return source.error();
  const std::string& src = *source;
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

// Whether a lit mesh is drawn with blending: a material or a vertex colour with alpha < 1.
bool blends(const DrawMesh& dm) {
  return dm.material.color.a < 1 ||
         std::any_of(dm.mesh->colors.begin(), dm.mesh->colors.end(), [](const Color& c) { return c.a < 1; });
}

// Whether a lit mesh is drawn with its back faces culled: a closed surface
// (DrawMesh::closed) drawn opaque, whose back faces lie behind its front faces from every
// point of view (a translucent one shows its far side through its near side).
bool culled(const DrawMesh& dm, bool blended) { return dm.closed && !blended; }

// Culls the back faces of a mesh where `culled` says so; a model matrix that mirrors turns
// the winding over. Otherwise draws both sides.
void setCulling(const GlFunctions& g, const DrawMesh& dm, bool blended) {
  if (!culled(dm, blended)) {
    g.Disable(GL_CULL_FACE);
    return;
  }
  g.Enable(GL_CULL_FACE);
  g.CullFace(GL_BACK);
  g.FrontFace(dm.model.linear().determinant() < 0 ? GL_CW : GL_CCW);
}

}  // namespace

Result<unsigned> buildProgram(const GlContext& context, const std::string& name, const std::string& defines) {
  const GlFunctions& gl = context.gl();
  auto vs = compileShader(gl, GL_VERTEX_SHADER, name + ".vert", defines);
  if (!vs) return vs.error();
  auto fs = compileShader(gl, GL_FRAGMENT_SHADER, name + ".frag", defines);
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
    // Its objects are deleted in its own context, which another renderer's may have
    // replaced as the current one since its last frame.
    if (!ctx->makeCurrent()) return;
    const GlFunctions& g = gl();
    for (auto& [n, p] : programs) g.DeleteProgram(p);
    if (meshShadowed) g.DeleteProgram(meshShadowed);
    if (meshVertexShadowed) g.DeleteProgram(meshVertexShadowed);
    if (groundLayerProg) g.DeleteProgram(groundLayerProg);
    if (groundResolveProg) g.DeleteProgram(groundResolveProg);
    for (auto& [s, t] : textures) g.DeleteTextures(1, &t);
    for (auto& [m, c] : meshCache) release(c.gpu);
    releaseFramebuffer();
    release(shadowMap);
    release(groundLayer);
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
    // The lit meshes of a frame with shadows (mesh.frag with its shadow code compiled in):
    // looked up at every pixel, or at every vertex (DrawMesh::vertexShadows).
    auto shadowed = buildProgram(*b->ctx, "mesh", "#define KB_SHADOWS 1\n");
    if (!shadowed) return shadowed.error();
    b->meshShadowed = shadowed.value();
    auto vertexShadowed = buildProgram(*b->ctx, "mesh", "#define KB_SHADOWS 2\n");
    if (!vertexShadowed) return vertexShadowed.error();
    b->meshVertexShadowed = vertexShadowed.value();
    // The ground's shadows at a coarser resolution (GroundPlane::layerScale), then read back.
    auto layer = buildProgram(*b->ctx, "ground", "#define KB_GROUND_LAYER 1\n");
    if (!layer) return layer.error();
    b->groundLayerProg = layer.value();
    auto resolve = buildProgram(*b->ctx, "ground", "#define KB_GROUND_RESOLVE 1\n");
    if (!resolve) return resolve.error();
    b->groundResolveProg = resolve.value();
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
  GLuint meshShadowed = 0;        // "mesh" built with KB_SHADOWS 1 (per pixel)
  GLuint meshVertexShadowed = 0;  // "mesh" built with KB_SHADOWS 2 (per vertex)
  GLuint groundLayerProg = 0, groundResolveProg = 0;  // "ground" with KB_GROUND_LAYER / _RESOLVE
  GLuint fbo = 0, colorRb = 0, depthRb = 0;
  int fbW = 0, fbH = 0, fbSamples = 0;
  std::map<int, GLuint> textures;  // the glyph atlas of each pixel size

  // A mesh uploaded for one frame (drawn by the shadow, outline and lit passes).
  struct GpuMesh {
    GLuint vao = 0, vbo = 0, ebo = 0;
    GLsizei count = 0;
  };
  // Lit meshes stay uploaded while frames keep drawing them: the frame assembler hands
  // out the same mesh for a node that did not change (a fixed rope of an orbit, the
  // fingers and posts of a weave), and the buffers hold the mesh's bytes and colour.
  struct CachedMesh {
    std::shared_ptr<const TriMesh> mesh;  // kept alive, so its address is not reused
    GpuMesh gpu;
    bool used = false;
  };
  // By mesh and the colour baked in (none when the mesh has its own colours).
  using MeshKey = std::pair<const TriMesh*, std::array<float, 4>>;
  std::map<MeshKey, CachedMesh> meshCache;

  // The uploaded buffers of a lit mesh, from the cache or uploaded now.
  GpuMesh cachedUpload(const DrawMesh& dm) {
    const Color& c = dm.material.color;
    const MeshKey key{dm.mesh.get(), dm.mesh->colors.empty() ? std::array<float, 4>{c.r, c.g, c.b, c.a}
                                                             : std::array<float, 4>{0, 0, 0, 0}};
    auto it = meshCache.find(key);
    if (it == meshCache.end()) it = meshCache.emplace(key, CachedMesh{dm.mesh, upload(*dm.mesh, c), false}).first;
    it->second.used = true;
    return it->second.gpu;
  }
  // Frees the meshes the last frame did not draw, and marks the rest unused.
  void sweepMeshCache() {
    for (auto it = meshCache.begin(); it != meshCache.end();) {
      if (!it->second.used) {
        release(it->second.gpu);
        it = meshCache.erase(it);
      } else {
        it->second.used = false;
        ++it;
      }
    }
  }

  const GlFunctions& gl() const { return ctx->gl(); }
  GLint loc(GLuint prog, const char* name) const { return gl().GetUniformLocation(prog, name); }

  void releaseFramebuffer() {
    const GlFunctions& g = gl();
    if (fbo) g.DeleteFramebuffers(1, &fbo);
    if (colorRb) g.DeleteRenderbuffers(1, &colorRb);
    if (depthRb) g.DeleteRenderbuffers(1, &depthRb);
    fbo = colorRb = depthRb = 0;
  }

  // A texture drawn into through its own framebuffer: the key light's depth map, the
  // ground's shadow layer.
  struct TextureTarget {
    GLuint fbo = 0, tex = 0;
    int w = 0, h = 0;
  };
  void release(TextureTarget& t) {
    const GlFunctions& g = gl();
    if (t.fbo) g.DeleteFramebuffers(1, &t.fbo);
    if (t.tex) g.DeleteTextures(1, &t.tex);
    t = {};
  }
  // Makes `t` a w×h texture of `internal` format (a depth map when `depth`, else one
  // colour attachment), sampled with `filter`; kept while the size is the same.
  Result<void> ensureTarget(TextureTarget& t, int w, int h, GLenum internal, bool depth, GLint filter,
                            const char* what) {
    if (t.fbo && w == t.w && h == t.h) return core::success();
    release(t);
    const GlFunctions& g = gl();
    g.GenTextures(1, &t.tex);
    g.BindTexture(GL_TEXTURE_2D, t.tex);
    g.TexImage2D(GL_TEXTURE_2D, 0, GLint(internal), w, h, 0, depth ? GL_DEPTH_COMPONENT : GL_RED,
                 depth ? GL_UNSIGNED_INT : GL_UNSIGNED_BYTE, nullptr);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    g.GenFramebuffers(1, &t.fbo);
    g.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    g.FramebufferTexture2D(GL_FRAMEBUFFER, depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.tex, 0);
    if (depth) {
      g.DrawBuffer(GL_NONE);
      g.ReadBuffer(GL_NONE);
    }
    if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      release(t);
      return Error::runtime("Renderer::render(): the " + std::to_string(w) + "x" + std::to_string(h) + " " + what +
                            " framebuffer is incomplete");
    }
    t.w = w, t.h = h;
    return core::success();
  }
  TextureTarget shadowMap;    // the key light's depth map (Effects::shadows)
  TextureTarget groundLayer;  // the ground's shadows at GroundPlane::layerScale

  // Reads back the ground's shadow layer (w×h texels, `scale` pixels of a W×H picture
  // each) and returns the rectangles of the picture, in normalized device coordinates (four
  // corners of x, y, 0 each), whose filtered read of the layer can be other than 0: the
  // runs of tiles of kTile texels with a texel above 0 in them or a texel around them.
  // Blending 0 leaves a pixel as it was, so the rest need not be drawn.
  std::vector<float> shadedRects(int w, int h, int scale, int W, int H) {
    constexpr int kTile = 16;
    const GlFunctions& g = gl();
    std::vector<std::uint8_t> texels(std::size_t(w) * std::size_t(h));
    g.ReadBuffer(GL_COLOR_ATTACHMENT0);
    g.PixelStorei(GL_PACK_ALIGNMENT, 1);
    g.ReadPixels(0, 0, w, h, GL_RED, GL_UNSIGNED_BYTE, texels.data());
    const int tw = (w + kTile - 1) / kTile, th = (h + kTile - 1) / kTile;
    auto shaded = [&](int tx, int ty) {
      for (int y = std::max(ty * kTile - 1, 0); y < std::min((ty + 1) * kTile + 1, h); ++y) {
        const std::uint8_t* row = texels.data() + std::size_t(y) * std::size_t(w);
        for (int x = std::max(tx * kTile - 1, 0); x < std::min((tx + 1) * kTile + 1, w); ++x)
          if (row[x]) return true;
      }
      return false;
    };
    std::vector<float> rects;
    auto ndc = [](int pixel, int size) { return float(2.0 * std::min(pixel, size) / size - 1.0); };
    for (int ty = 0; ty < th; ++ty)
      for (int tx = 0; tx < tw;) {
        if (!shaded(tx, ty)) {
          ++tx;
          continue;
        }
        int end = tx + 1;
        while (end < tw && shaded(end, ty)) ++end;
        const float x0 = ndc(tx * kTile * scale, W), x1 = ndc(end * kTile * scale, W);
        const float y0 = ndc(ty * kTile * scale, H), y1 = ndc((ty + 1) * kTile * scale, H);
        rects.insert(rects.end(), {x0, y0, 0, x1, y0, 0, x1, y1, 0, x0, y1, 0});
        tx = end + 1;  // the tile at `end`, if any, was found empty: not scanned again
      }
    return rects;
  }

  // Uploads a mesh (position, normal, colour: 10 floats a vertex) for this frame.
  GpuMesh upload(const TriMesh& m, const Color& color) {
    const GlFunctions& g = gl();
    std::vector<float> data;
    data.reserve(m.positions.size() * 10);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      const Color c = m.colors.empty() ? color : m.colors[i];
      data.insert(data.end(), {m.positions[i].x(), m.positions[i].y(), m.positions[i].z(), m.normals[i].x(),
                               m.normals[i].y(), m.normals[i].z(), c.r, c.g, c.b, c.a});
    }
    GpuMesh gm;
    gm.count = GLsizei(m.indices.size());
    g.GenVertexArrays(1, &gm.vao);
    g.BindVertexArray(gm.vao);
    g.GenBuffers(1, &gm.vbo);
    g.BindBuffer(GL_ARRAY_BUFFER, gm.vbo);
    g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    for (const auto& a : std::vector<std::array<int, 3>>{{{0, 3, 0}}, {{1, 3, 3}}, {{2, 4, 6}}}) {
      g.EnableVertexAttribArray(GLuint(a[0]));
      g.VertexAttribPointer(GLuint(a[0]), a[1], GL_FLOAT, GL_FALSE, GLsizei(10 * sizeof(float)),
                            reinterpret_cast<const void*>(std::uintptr_t(a[2]) * sizeof(float)));
    }
    g.GenBuffers(1, &gm.ebo);
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, gm.ebo);
    g.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
                 GL_STREAM_DRAW);
    g.BindVertexArray(0);
    return gm;
  }

  void drawUploaded(const GpuMesh& gm) {
    if (gm.count == 0) return;
    const GlFunctions& g = gl();
    g.BindVertexArray(gm.vao);
    g.DrawElements(GL_TRIANGLES, gm.count, GL_UNSIGNED_INT, nullptr);
    g.BindVertexArray(0);
  }

  void release(GpuMesh& gm) {
    const GlFunctions& g = gl();
    if (gm.ebo) g.DeleteBuffers(1, &gm.ebo);
    if (gm.vbo) g.DeleteBuffers(1, &gm.vbo);
    if (gm.vao) g.DeleteVertexArrays(1, &gm.vao);
    gm = {};
  }

  // The uniforms of shadow_lib.glsl, with the map on texture unit 1.
  void setShadowUniforms(GLuint prog, const ShadowSetup& sh) {
    const GlFunctions& g = gl();
    const Eigen::Matrix4f lvp = sh.lightViewProj.cast<float>();
    g.UniformMatrix4fv(loc(prog, "u_lightViewProjection"), 1, GL_FALSE, lvp.data());
    g.Uniform1i(loc(prog, "u_shadowMap"), 1);
    g.Uniform1f(loc(prog, "u_shadowTexel"), 1.0f / float(sh.size));
    g.Uniform1f(loc(prog, "u_uvPerWorld"), float(1.0 / (sh.texelWorld * sh.size)));
    g.Uniform1f(loc(prog, "u_depthSpan"), float(sh.depthSpan));
    g.Uniform1f(loc(prog, "u_contactRange"), float(sh.contactRange));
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

  // Every lit mesh once, for the shadow, outline and lit passes (kept for the next frame).
  std::vector<GpuMesh> litGpu;
  litGpu.reserve(frame.lit.size());
  for (const DrawMesh& dm : frame.lit) litGpu.push_back(cachedUpload(dm));
  // Whether each lit mesh blends (a scan of its vertex colours), once a frame.
  std::vector<char> litBlends;
  litBlends.reserve(frame.lit.size());
  for (const DrawMesh& dm : frame.lit) litBlends.push_back(blends(dm));
  struct Sweep {
    GlRenderBackend& b;
    ~Sweep() { b.sweepMeshCache(); }
  } sweep{*this};

  // The shadow pass: depth of the lit meshes along the key light.
  const ShadowSetup* shadow = frame.shadow ? &*frame.shadow : nullptr;
  if (shadow) {
    if (auto ok = ensureTarget(shadowMap, shadow->size, shadow->size, GL_DEPTH_COMPONENT24, true, GL_NEAREST,
                               "shadow map");
        !ok)
      return ok.error();
    g.BindFramebuffer(GL_FRAMEBUFFER, shadowMap.fbo);
    g.Viewport(0, 0, shadow->size, shadow->size);
    g.Clear(GL_DEPTH_BUFFER_BIT);
    g.Enable(GL_DEPTH_TEST);
    g.DepthFunc(GL_LESS);
    g.Enable(GL_POLYGON_OFFSET_FILL);
    g.PolygonOffset(1.5f, 2.0f);
    const GLuint prog = programs.at("shadow");
    g.UseProgram(prog);
    const Eigen::Matrix4f lvp = shadow->lightViewProj.cast<float>();
    g.UniformMatrix4fv(loc(prog, "u_lightViewProjection"), 1, GL_FALSE, lvp.data());
    // A closed mesh's nearest surface along the light faces the light, so its back faces
    // add nothing to the map but their cost (setCulling).
    for (std::size_t i = 0; i < frame.lit.size(); ++i) {
      const DrawMesh& dm = frame.lit[i];
      const Eigen::Matrix4f model = dm.model.matrix().cast<float>();
      g.UniformMatrix4fv(loc(prog, "u_model"), 1, GL_FALSE, model.data());
      setCulling(g, dm, litBlends[i]);
      drawUploaded(litGpu[i]);
    }
    g.Disable(GL_CULL_FACE);
    g.FrontFace(GL_CCW);
    g.Disable(GL_POLYGON_OFFSET_FILL);
    g.ActiveTexture(GL_TEXTURE1);
    g.BindTexture(GL_TEXTURE_2D, shadowMap.tex);
    g.ActiveTexture(GL_TEXTURE0);
  }

  // The ground's quad (where shadows can fall: GroundPlane::area, else the whole square)
  // drawn with one of the ground programs.
  auto drawGround = [&](GLuint prog) {
    const GroundPlane& gp = *frame.ground;
    g.UseProgram(prog);
    g.UniformMatrix4fv(loc(prog, "u_viewProjection"), 1, GL_FALSE, vpF.data());
    setShadowUniforms(prog, *shadow);
    g.Uniform2f(loc(prog, "u_groundCenter"), float(gp.center.x()), float(gp.center.y()));
    g.Uniform1f(loc(prog, "u_halfExtent"), float(gp.halfExtent));
    g.Uniform1f(loc(prog, "u_strength"), shadow->strength);
    const Eigen::AlignedBox2d area =
        gp.area.isEmpty() ? Eigen::AlignedBox2d(gp.center - Eigen::Vector2d::Constant(gp.halfExtent),
                                                gp.center + Eigen::Vector2d::Constant(gp.halfExtent))
                          : gp.area;
    std::vector<float> quad;
    for (auto [sx, sy] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}})
      quad.insert(quad.end(), {float(sx ? area.max().x() : area.min().x()), float(sy ? area.max().y() : area.min().y()),
                               float(gp.z)});
    const std::uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
    g.DepthMask(GL_FALSE);
    drawTriangles(quad.data(), quad.size(), 3, {{{0, 3, 0}}}, idx, 6);
    g.DepthMask(GL_TRUE);
  };
  // The ground's shadows into a layer of 1/layerScale the picture's resolution, one
  // sample a pixel: the taps are paid for a quarter of the pixels at layerScale 2.
  std::vector<float> layerRects;  // where the layer is not empty (shadedRects)
  const bool layered = shadow && frame.ground && frame.ground->layerScale > 1;
  if (layered) {
    const int s = frame.ground->layerScale;
    const int lw = (W + s - 1) / s, lh = (H + s - 1) / s;
    if (auto ok = ensureTarget(groundLayer, lw, lh, GL_R8, false, GL_LINEAR, "ground shadow layer"); !ok)
      return ok.error();
    g.BindFramebuffer(GL_FRAMEBUFFER, groundLayer.fbo);
    g.Viewport(0, 0, lw, lh);
    g.ClearColor(0, 0, 0, 0);
    g.Clear(GL_COLOR_BUFFER_BIT);
    g.Disable(GL_DEPTH_TEST);
    g.Disable(GL_BLEND);
    drawGround(groundLayerProg);
    layerRects = shadedRects(lw, lh, s, W, H);
  }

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

  // Shadows on the ground, blended over the background and the grid: taken at every
  // pixel, or read back from the layer drawn above.
  if (shadow && frame.ground) {
    if (layered) {
      g.UseProgram(groundResolveProg);
      g.ActiveTexture(GL_TEXTURE2);
      g.BindTexture(GL_TEXTURE_2D, groundLayer.tex);
      g.ActiveTexture(GL_TEXTURE0);
      g.Uniform1i(loc(groundResolveProg, "u_groundLayer"), 2);
      g.Uniform2f(loc(groundResolveProg, "u_viewport"), float(W), float(H));
      if (!layerRects.empty()) {
        std::vector<std::uint32_t> idx;
        for (std::uint32_t q = 0; q < layerRects.size() / 12; ++q)
          idx.insert(idx.end(), {4 * q, 4 * q + 1, 4 * q + 2, 4 * q, 4 * q + 2, 4 * q + 3});
        g.DepthMask(GL_FALSE);
        drawTriangles(layerRects.data(), layerRects.size(), 3, {{{0, 3, 0}}}, idx.data(), idx.size());
        g.DepthMask(GL_TRUE);
      }
    } else {
      drawGround(programs.at("ground"));
    }
  }

  // Meshes: flat diagram strokes, then the outline of the ropes, then lit meshes.
  {
    const Lights& lights = frame.lights;
    const Vector3d key = lights.key.direction.normalized(), rim = lights.rim.direction.normalized();
    auto lightColor = [](const Light& l) {
      return Eigen::Vector3f(l.color.r * l.intensity, l.color.g * l.intensity, l.color.b * l.intensity);
    };
    const Eigen::Vector3f kc = lightColor(lights.key), rc = lightColor(lights.rim);
    auto setCamera = [&](GLuint prog) {
      g.UniformMatrix4fv(loc(prog, "u_view"), 1, GL_FALSE, viewF.data());
      g.UniformMatrix4fv(loc(prog, "u_projection"), 1, GL_FALSE, projF.data());
      g.Uniform1i(loc(prog, "u_orthographic"), fc.orthographic ? 1 : 0);
    };
    auto setModel = [&](GLuint prog, const DrawMesh& dm) {
      const Eigen::Matrix4f model = dm.model.matrix().cast<float>();
      const Eigen::Matrix3f nm = (fc.view.topLeftCorner<3, 3>() * dm.model.linear().inverse().transpose()).cast<float>();
      g.UniformMatrix4fv(loc(prog, "u_model"), 1, GL_FALSE, model.data());
      g.UniformMatrix3fv(loc(prog, "u_normalMatrix"), 1, GL_FALSE, nm.data());
    };
    // The plain mesh program; the lit meshes of a frame with shadows use its shadowed variant.
    GLuint prog = programs.at("mesh");
    auto useMesh = [&](GLuint program) {
      prog = program;
      g.UseProgram(prog);
      setCamera(prog);
      g.Uniform3f(loc(prog, "u_keyDirection"), float(key.x()), float(key.y()), float(key.z()));
      g.Uniform3f(loc(prog, "u_keyColor"), kc.x(), kc.y(), kc.z());
      g.Uniform3f(loc(prog, "u_rimDirection"), float(rim.x()), float(rim.y()), float(rim.z()));
      g.Uniform3f(loc(prog, "u_rimColor"), rc.x(), rc.y(), rc.z());
    };
    auto drawMesh = [&](const DrawMesh& dm, const GpuMesh* uploaded) {
      const TriMesh& m = *dm.mesh;
      if (m.indices.empty()) return;
      const Material& mat = dm.material;
      setModel(prog, dm);
      g.Uniform1i(loc(prog, "u_lit"), mat.lit ? 1 : 0);
      g.Uniform1f(loc(prog, "u_ambient"), mat.ambient * lights.ambient);
      g.Uniform1f(loc(prog, "u_diffuse"), mat.diffuse);
      g.Uniform1f(loc(prog, "u_specular"), mat.specular);
      g.Uniform1f(loc(prog, "u_shininess"), mat.shininess);
      g.Uniform1f(loc(prog, "u_rim"), mat.rim);
      if (uploaded) {
        drawUploaded(*uploaded);
        return;
      }
      GpuMesh once = upload(m, mat.color);
      drawUploaded(once);
      release(once);
    };
    // Opaque meshes skip blending (with 4x MSAA its read-modify-write is a large share of
    // the frame); a material with alpha < 1 blends.
    auto setBlend = [&](bool blended) {
      if (blended) g.Enable(GL_BLEND);
      else g.Disable(GL_BLEND);
    };
    const GLuint plain = prog;
    useMesh(plain);
    for (const DrawMesh& dm : frame.flat) {
      setBlend(blends(dm));
      drawMesh(dm, nullptr);
    }
    g.Enable(GL_BLEND);
    if (frame.effects.outline &&
        std::any_of(frame.lit.begin(), frame.lit.end(), [](const DrawMesh& dm) { return dm.outline; })) {
      // The ropes widened and pushed back a little, in the outline colour; the ropes
      // drawn next cover all but the rim.
      const GLuint op = programs.at("outline");
      g.UseProgram(op);
      setCamera(op);
      const double perPixel = fc.orthographic ? fc.source.orthoHeight / H
                                              : 2 * std::tan(fc.source.fovYDeg * 3.14159265358979323846 / 360) / H;
      g.Uniform1f(loc(op, "u_pixelWorld"), float(perPixel));
      g.Uniform1f(loc(op, "u_outlinePixels"), frame.effects.outlinePixels);
      const Color& oc = frame.effects.outlineColor;
      g.Uniform4f(loc(op, "u_color"), oc.r, oc.g, oc.b, 1.0f);
      g.Disable(GL_BLEND);
      g.Enable(GL_POLYGON_OFFSET_FILL);
      g.PolygonOffset(2.0f, 8.0f);
      for (std::size_t i = 0; i < frame.lit.size(); ++i) {
        if (!frame.lit[i].outline) continue;
        setModel(op, frame.lit[i]);
        drawUploaded(litGpu[i]);
      }
      g.Disable(GL_POLYGON_OFFSET_FILL);
      g.Enable(GL_BLEND);
      useMesh(plain);
    }
    // With shadows, each lit mesh takes the program of its lookup: at each vertex where
    // the mesh asks for it and is drawn with its back faces culled (mesh.vert), else at
    // every pixel.
    auto useLit = [&](const DrawMesh& dm, bool blended) {
      if (!shadow) return;
      const GLuint want = dm.vertexShadows && culled(dm, blended) ? meshVertexShadowed : meshShadowed;
      if (want == prog) return;
      useMesh(want);
      setShadowUniforms(prog, *shadow);
    };
    // The back faces of an opaque closed mesh are hidden behind its front faces, so they
    // are culled: about a third of a shadowed 720p tying frame's CPU time, which goes to
    // shading the 4x4 blocks each triangle touches, for 3 to 8 pixels changed (where a
    // tight fillet's inner wall folds through itself; docs/rendering.md). A model matrix
    // that mirrors turns the winding over.
    for (std::size_t i = 0; i < frame.lit.size(); ++i) {
      useLit(frame.lit[i], litBlends[i]);
      setBlend(litBlends[i]);
      setCulling(g, frame.lit[i], litBlends[i]);
      drawMesh(frame.lit[i], &litGpu[i]);
    }
    g.Disable(GL_CULL_FACE);
    g.FrontFace(GL_CCW);
    g.Enable(GL_BLEND);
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
