#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "render/crossing_labels.hpp"
#include "render/diagram_geometry.hpp"
#include "render/embedded_shaders.hpp"
#include "render/gl_functions.hpp"
#include "render/tessellate.hpp"
#include "render/text.hpp"

namespace knot::render {

using core::Error;
using core::Result;
using Eigen::Matrix4d;
using Eigen::Vector2d;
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

// Vertex of the line program.
struct LineVertex {
  float pos[3], other[3], side, color[4];
};
// Vertex of the marker program.
struct MarkerVertex {
  float center[3], corner[2], color[4], shape[4];  // shape: radius, ring width, pixel offset x, y
};
// Vertex of the text program.
struct TextVertex {
  float pixel[2], uv[2], color[4];
};

// A label waiting to be drawn, with its world anchor.
struct PendingLabel {
  Label label;
  Vector3d anchor;
  Vector3d offsetDirection;  // world
};

// A lit or flat mesh waiting to be drawn.
struct PendingMesh {
  TriMesh mesh;
  Eigen::Affine3d model;
  Material material;
};

void setColor(float* dst, const Color& c) {
  dst[0] = c.r, dst[1] = c.g, dst[2] = c.b, dst[3] = c.a;
}

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<GlContext> ctx;
  RendererInfo info;
  std::map<std::string, GLuint> programs;
  GLuint fbo = 0, colorRb = 0, depthRb = 0;
  int fbW = 0, fbH = 0, fbSamples = 0;
  std::map<int, std::pair<FontAtlas, GLuint>> fonts;

  const GlFunctions& gl() const { return ctx->gl(); }
  GLint loc(GLuint prog, const char* name) const { return gl().GetUniformLocation(prog, name); }

  ~Impl() {
    if (!ctx) return;
    const GlFunctions& g = gl();
    for (auto& [n, p] : programs) g.DeleteProgram(p);
    for (auto& [s, f] : fonts) g.DeleteTextures(1, &f.second);
    releaseFramebuffer();
  }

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

  Result<const std::pair<FontAtlas, GLuint>*> font(int pixelSize) {
    auto it = fonts.find(pixelSize);
    if (it != fonts.end()) return &it->second;
    auto atlas = FontAtlas::build(fontPath(), pixelSize);
    if (!atlas) return atlas.error();
    const GlFunctions& g = gl();
    GLuint tex = 0;
    g.GenTextures(1, &tex);
    g.BindTexture(GL_TEXTURE_2D, tex);
    g.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    g.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas->width(), atlas->height(), 0, GL_RED, GL_UNSIGNED_BYTE,
                 atlas->alpha().data());
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    g.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    auto [pos, inserted] = fonts.emplace(pixelSize, std::make_pair(std::move(atlas).value(), tex));
    return &pos->second;
  }

  // Uploads interleaved vertex data and 32-bit indices; draws triangles; frees the buffers.
  // `attribs`: (location, components, float offset) over a stride of `stride` floats.
  void drawTriangles(const std::vector<float>& data, int stride, const std::vector<std::array<int, 3>>& attribs,
                     const std::vector<std::uint32_t>& indices) {
    if (indices.empty()) return;
    const GlFunctions& g = gl();
    GLuint vao = 0, vbo = 0, ebo = 0;
    g.GenVertexArrays(1, &vao);
    g.BindVertexArray(vao);
    g.GenBuffers(1, &vbo);
    g.BindBuffer(GL_ARRAY_BUFFER, vbo);
    g.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    for (const auto& a : attribs) {
      g.EnableVertexAttribArray(GLuint(a[0]));
      g.VertexAttribPointer(GLuint(a[0]), a[1], GL_FLOAT, GL_FALSE, GLsizei(stride * sizeof(float)),
                            reinterpret_cast<const void*>(std::uintptr_t(a[2]) * sizeof(float)));
    }
    g.GenBuffers(1, &ebo);
    g.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    g.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STREAM_DRAW);
    g.DrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, nullptr);
    g.BindVertexArray(0);
    g.DeleteBuffers(1, &ebo);
    g.DeleteBuffers(1, &vbo);
    g.DeleteVertexArrays(1, &vao);
  }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

const RendererInfo& Renderer::info() const { return impl_->info; }

std::vector<std::string> Renderer::programNames() const {
  std::vector<std::string> out;
  for (const auto& [n, p] : impl_->programs) out.push_back(n);
  return out;
}

Result<std::unique_ptr<Renderer>> Renderer::create(GlBackend backend) {
  auto impl = std::make_unique<Impl>();
  auto ctx = createGlContext(backend);
  if (!ctx) return ctx.error();
  impl->ctx = std::move(ctx).value();
  impl->info.backend = backendName(backend);
  impl->info.glRenderer = impl->ctx->rendererString();
  impl->info.glVersion = impl->ctx->versionString();
  impl->gl().GetIntegerv(GL_MAX_SAMPLES, &impl->info.maxSamples);
  for (const std::string& name : shaderProgramNames()) {
    auto prog = buildProgram(*impl->ctx, name);
    if (!prog) return prog.error();
    impl->programs[name] = prog.value();
  }
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

namespace {

// On-screen pixels per world unit at the target (for adaptive tessellation).
double pixelsPerUnit(const Camera& cam, int height) {
  if (cam.projection == Projection::Orthographic) return height / std::max(cam.orthoHeight, 1e-12);
  return height / (2 * std::max(cam.distance, 1e-12) * std::tan(cam.fovYDeg * 3.14159265358979323846 / 360));
}

// What a frame draws, collected from the scene (no GL).
struct LineBatch {
  std::size_t firstIndex, count;
  float width;
};
struct FrameGeometry {
  std::vector<PendingMesh> lit, flat;
  std::vector<LineVertex> lines;
  std::vector<std::uint32_t> lineIdx;
  std::vector<LineBatch> lineBatches;
  std::vector<MarkerVertex> markers;
  std::vector<std::uint32_t> markerIdx;
  std::vector<PendingLabel> labels;
};
struct FrameCamera {
  Matrix4d view, proj, viewProj;
  double depthRadius = 1, ppu = 1;
  int width = 1, height = 1;  // of the image, in pixels
};

// Matrices, depth range and pixel scale of a frame.
FrameCamera frameCamera(const Scene& scene, const Camera& camera, int W, int H) {
  const double aspect = double(W) / H;
  Eigen::AlignedBox3d depthBox = sceneBounds(scene);
  forEachVisible(scene.root, Eigen::Affine3d::Identity(), [&](const Node& n, const Eigen::Affine3d& xf) {
    if (const auto* g = std::get_if<GridNode>(&n.kind)) {
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0}) depthBox.extend(xf * Vector3d(sx * g->halfExtent, sy * g->halfExtent, 0));
    } else if (const auto* a = std::get_if<AxesNode>(&n.kind)) {
      depthBox.extend(xf * Vector3d::Zero());
      depthBox.extend(xf * Vector3d::Constant(a->length));
    }
  });
  double depthRadius = 1.0;
  if (!depthBox.isEmpty()) {
    depthRadius = 1e-9;
    for (int i = 0; i < 8; ++i)
      depthRadius = std::max(depthRadius,
                             (depthBox.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - camera.target).norm());
    depthRadius *= 1.05;
  }
  FrameCamera fc;
  fc.depthRadius = depthRadius;
  fc.view = camera.viewMatrix();
  fc.proj = camera.projectionMatrix(aspect, depthRadius);
  fc.viewProj = fc.proj * fc.view;
  fc.ppu = pixelsPerUnit(camera, H);
  fc.width = W;
  fc.height = H;
  return fc;

}

// Builds every mesh, line, marker and label of a frame.
Result<FrameGeometry> collectFrame(const Scene& scene, const FrameCamera& fc) {
  FrameGeometry fg;
  auto& lit = fg.lit;
  auto& flat = fg.flat;
  auto& lines = fg.lines;
  auto& lineIdx = fg.lineIdx;
  auto& lineBatches = fg.lineBatches;
  auto& markers = fg.markers;
  auto& markerIdx = fg.markerIdx;
  auto& labels = fg.labels;
  const double ppu = fc.ppu;
  Result<void> status = core::success();

  auto addLine = [&](const Vector3d& a, const Vector3d& b, const Color& c) {
    const auto base = static_cast<std::uint32_t>(lines.size());
    for (int end = 0; end < 2; ++end) {
      const Vector3d& p = end == 0 ? a : b;
      const Vector3d& o = end == 0 ? b : a;
      for (float side : {-1.0f, 1.0f}) {
        LineVertex v{};
        for (int k = 0; k < 3; ++k) v.pos[k] = float(p[k]), v.other[k] = float(o[k]);
        v.side = end == 0 ? side : -side;
        setColor(v.color, c);
        lines.push_back(v);
      }
    }
    lineIdx.insert(lineIdx.end(), {base, base + 1, base + 3, base, base + 3, base + 2});
  };
  auto beginLines = [&]() { return lineIdx.size(); };
  auto endLines = [&](std::size_t first, float width) {
    if (lineIdx.size() > first) lineBatches.push_back({first, lineIdx.size() - first, width});
  };
  auto addMarker = [&](const Vector3d& p, float radius, float ring, const Color& c) {
    const auto base = static_cast<std::uint32_t>(markers.size());
    for (auto [cx, cy] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
      MarkerVertex v{};
      for (int k = 0; k < 3; ++k) v.center[k] = float(p[k]);
      v.corner[0] = cx, v.corner[1] = cy;
      setColor(v.color, c);
      v.shape[0] = radius, v.shape[1] = ring;
      markers.push_back(v);
    }
    markerIdx.insert(markerIdx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  };

  forEachVisible(scene.root, Eigen::Affine3d::Identity(), [&](const Node& node, const Eigen::Affine3d& xf) {
    if (!status) return;
    const double scale = xf.linear().norm() / std::sqrt(3.0);
    if (const auto* dn = std::get_if<DiagramNode>(&node.kind)) {
      const DiagramStyle& st = dn->style;
      const DiagramDrawing dd = drawDiagram(dn->diagram, st);
      Material flatMat = node.material;
      flatMat.lit = false;
      PendingMesh pm{TriMesh{}, xf, flatMat};
      for (const StrokeRun& run : dd.runs) {
        const bool hi = run.exterior;
        pm.mesh.append(strokeMesh(run, dd.strokeWidth, hi ? st.exteriorColor : st.strokeColor, st.gradient && !hi,
                                  st.startColor, st.endColor));
      }
      if (st.endMarkers && !dd.runs.empty()) {
        pm.mesh.append(discMesh(dd.start, dd.strokeWidth * 1.0, st.gradient ? st.startColor : st.strokeColor));
        pm.mesh.append(discMesh(dd.end, dd.strokeWidth * 1.0, st.gradient ? st.endColor : st.strokeColor));
      }
      flat.push_back(std::move(pm));
      const float strokePx = float(dd.strokeWidth * scale * ppu);
      // Label boxes in diagram units (DejaVu Sans digits: 0.64 em wide, 0.73 em tall).
      const double unitsPerPx = 1.0 / std::max(scale * ppu, 1e-300);
      const double cellPx = st.labelPixelSize * 1.1;
      std::vector<std::pair<Vector2d, Vector2d>> cellBoxes;
      if (st.cellLabels)
        for (const CellMark& c : dd.cells)
          cellBoxes.push_back({c.labelPoint, Vector2d(0.36 * cellPx * double(c.name.size()), 0.37 * cellPx) * unitsPerPx});
      cellBoxes.insert(cellBoxes.end(), st.labelAvoid.begin(), st.labelAvoid.end());
      // A label must lie in the image, a pixel clear of its edge (else it is cut off).
      const LabelFrameTest inFrame = [&](const Vector2d& c, const Vector2d& half) {
        for (double sx : {-1.0, 1.0})
          for (double sy : {-1.0, 1.0}) {
            const Vector3d q = projectToPixels(fc.viewProj, xf * Vector3d(c.x() + sx * half.x(), c.y() + sy * half.y(), 0),
                                               fc.width, fc.height);
            if (q.x() < 1 || q.y() < 1 || q.x() > fc.width - 1 || q.y() > fc.height - 1) return false;
          }
        return true;
      };
      const std::vector<Vector2d> labelAt =
          st.crossingLabels ? placeCrossingLabels(dd, dn->diagram.vertices,
                                                  {0.32 * st.labelPixelSize * unitsPerPx, 0.37 * st.labelPixelSize * unitsPerPx,
                                                   std::max(2.0, 0.15 * st.labelPixelSize) * unitsPerPx},
                                                  cellBoxes, inFrame)
                            : std::vector<Vector2d>{};
      for (std::size_t ci = 0; ci < dd.crossings.size(); ++ci) {
        const CrossingMark& c = dd.crossings[ci];
        const Vector3d p = xf * Vector3d(c.point.x(), c.point.y(), 0);
        if (st.highlightExterior && c.exterior)
          addMarker(p, std::clamp(strokePx * 1.6f, 6.0f, 0.8f * st.labelPixelSize),
                    std::clamp(strokePx * 0.4f, 2.0f, 0.2f * st.labelPixelSize), st.exteriorColor);
        if (!st.crossingLabels) continue;
        PendingLabel pl;
        pl.label.text = std::to_string(c.label);
        pl.label.pixelSize = st.labelPixelSize;
        pl.label.color = st.labelColor;
        pl.anchor = xf * Vector3d(labelAt[ci].x(), labelAt[ci].y(), 0);
        pl.offsetDirection = Vector3d::Zero();
        labels.push_back(pl);
      }
      if (st.cellLabels) {
        for (const CellMark& c : dd.cells) {
          PendingLabel pl;
          pl.label.text = c.name;
          pl.label.pixelSize = st.labelPixelSize * 1.1f;
          pl.label.color = Color::hex(0x5a5f66);
          pl.anchor = xf * Vector3d(c.labelPoint.x(), c.labelPoint.y(), 0);
          pl.offsetDirection = Vector3d::Zero();
          labels.push_back(pl);
        }
      }
    } else if (const auto* rn = std::get_if<RopeNode>(&node.kind)) {
      TubeOptions o;
      o.radius = ropeRadius(*rn);
      o.sides = rn->sides > 0 ? rn->sides : adaptiveSides(o.radius * scale * ppu);
      o.smooth = rn->smooth;
      o.angleTolerance = rn->angleTolerance;
      o.gradient = rn->gradient;
      o.startColor = rn->startColor;
      o.endColor = rn->endColor;
      PendingMesh pm{tubeMesh(rn->points, o), xf, node.material};
      lit.push_back(std::move(pm));
    } else if (const auto* fn = std::get_if<FingersNode>(&node.kind)) {
      auto m = fingersMesh(*fn, fingerSize(*fn));
      if (!m) {
        status = m.error();
        return;
      }
      lit.push_back({std::move(m).value(), xf, node.material});
    } else if (const auto* fx = std::get_if<FixturesNode>(&node.kind)) {
      lit.push_back({fixturesMesh(*fx), xf, node.material});
    } else if (const auto* g = std::get_if<GridNode>(&node.kind)) {
      const int n = std::max(1, int(std::floor(g->halfExtent / std::max(g->spacing, 1e-12) + 1e-9)));
      for (int pass = 0; pass < 2; ++pass) {
        const std::size_t first = beginLines();
        for (int i = -n; i <= n; ++i) {
          const bool major = g->majorEvery > 0 && i % g->majorEvery == 0;
          if (major != (pass == 1)) continue;
          const double c = i * g->spacing, e = g->halfExtent;
          const Color col = major ? g->majorColor : g->color;
          addLine(xf * Vector3d(c, -e, 0), xf * Vector3d(c, e, 0), col);
          addLine(xf * Vector3d(-e, c, 0), xf * Vector3d(e, c, 0), col);
        }
        endLines(first, pass == 1 ? g->lineWidthPx * 1.5f : g->lineWidthPx);
      }
    } else if (const auto* ax = std::get_if<AxesNode>(&node.kind)) {
      const std::size_t first = beginLines();
      const Color cols[3] = {Color::hex(0xd62728), Color::hex(0x2ca02c), Color::hex(0x1f5fd6)};
      const char* names[3] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) {
        const Vector3d tip = xf * (Vector3d::Unit(a) * ax->length);
        addLine(xf * Vector3d::Zero(), tip, cols[a]);
        if (ax->labels) {
          PendingLabel pl;
          pl.label.text = names[a];
          pl.label.color = cols[a];
          pl.label.pixelSize = 15;
          pl.anchor = tip;
          pl.offsetDirection = xf.linear() * Vector3d::Unit(a);
          pl.label.offsetPixels = 10;
          labels.push_back(pl);
        }
      }
      endLines(first, ax->lineWidthPx);
    } else if (const auto* ln = std::get_if<LabelsNode>(&node.kind)) {
      for (const Label& l : ln->labels) {
        PendingLabel pl;
        pl.label = l;
        pl.anchor = xf * l.position;
        pl.offsetDirection = xf.linear() * l.offsetDirection;
        labels.push_back(pl);
      }
    } else if (const auto* mn = std::get_if<MarkersNode>(&node.kind)) {
      for (const Vector3d& p : mn->points)
        addMarker(xf * p, mn->pixelRadius, mn->ring ? std::max(1.5f, mn->pixelRadius * 0.35f) : 0.0f, mn->color);
    }
  });
  if (!status) return status.error();
  return fg;
}

}  // namespace

Result<std::vector<NamedMesh>> frameMeshes(const Scene& scene, const Camera& camera, int width, int height) {
  if (width <= 0 || height <= 0) return Error::input("frameMeshes(): the image size must be positive");
  auto fg = collectFrame(scene, frameCamera(scene, camera, width, height));
  if (!fg) return fg.error();
  std::vector<NamedMesh> out;
  for (const auto* list : {&fg->flat, &fg->lit}) {
    for (const PendingMesh& pm : *list) {
      NamedMesh nm;
      nm.material = pm.material;
      nm.mesh.append(pm.mesh, pm.model);
      if (nm.mesh.colors.empty()) nm.mesh.paint(pm.material.color);
      out.push_back(std::move(nm));
    }
  }
  return out;
}

Result<Image> Renderer::render(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  Impl& im = *impl_;
  const int W = settings.width, H = settings.height;
  if (W <= 0 || H <= 0 || W > 16384 || H > 16384)
    return Error::input("Renderer::render(): image size " + std::to_string(W) + "x" + std::to_string(H) +
                        " is out of range (1 … 16384)");
  auto prepared = im.ctx->prepare(W, H);
  if (!prepared) return prepared.error();
  const int samples = std::clamp(settings.samples, 1, std::max(1, im.info.maxSamples));
  auto fb = im.ensureFramebuffer(W, H, samples);
  if (!fb) return fb.error();
  const GlFunctions& gl = im.gl();

  const FrameCamera fc = frameCamera(scene, camera, W, H);
  const Matrix4d& view = fc.view;
  const Matrix4d& viewProj = fc.viewProj;
  const double depthRadius = fc.depthRadius;
  const Eigen::Matrix4f viewF = fc.view.cast<float>(), projF = fc.proj.cast<float>(), vpF = fc.viewProj.cast<float>();
  auto collected = collectFrame(scene, fc);
  if (!collected) return collected.error();
  FrameGeometry& fg = collected.value();
  auto& lit = fg.lit;
  auto& flat = fg.flat;
  auto& lines = fg.lines;
  auto& lineIdx = fg.lineIdx;
  auto& lineBatches = fg.lineBatches;
  auto& markers = fg.markers;
  auto& markerIdx = fg.markerIdx;
  auto& labels = fg.labels;

  // ---- Draw ---------------------------------------------------------------------------
  gl.BindFramebuffer(GL_FRAMEBUFFER, im.fbo);
  gl.Viewport(0, 0, W, H);
  const Color& bg = settings.background;
  gl.ClearColor(bg.r, bg.g, bg.b, bg.a);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  // Lines (grid first: later opaque geometry covers it).
  auto drawLines = [&]() {
    if (lineBatches.empty()) return;
    const GLuint prog = im.programs.at("line");
    gl.UseProgram(prog);
    gl.UniformMatrix4fv(im.loc(prog, "u_viewProjection"), 1, GL_FALSE, vpF.data());
    gl.Uniform2f(im.loc(prog, "u_viewport"), float(W), float(H));
    gl.DepthMask(GL_FALSE);
    std::vector<float> data(reinterpret_cast<const float*>(lines.data()),
                            reinterpret_cast<const float*>(lines.data()) + lines.size() * (sizeof(LineVertex) / sizeof(float)));
    for (const LineBatch& b : lineBatches) {
      gl.Uniform1f(im.loc(prog, "u_width"), b.width);
      std::vector<std::uint32_t> idx(lineIdx.begin() + std::ptrdiff_t(b.firstIndex),
                                     lineIdx.begin() + std::ptrdiff_t(b.firstIndex + b.count));
      im.drawTriangles(data, 11, {{{0, 3, 0}}, {{1, 3, 3}}, {{2, 1, 6}}, {{3, 4, 7}}}, idx);
    }
    gl.DepthMask(GL_TRUE);
  };
  drawLines();

  // Meshes: flat diagram strokes, then lit meshes.
  {
    const GLuint prog = im.programs.at("mesh");
    gl.UseProgram(prog);
    gl.UniformMatrix4fv(im.loc(prog, "u_view"), 1, GL_FALSE, viewF.data());
    gl.UniformMatrix4fv(im.loc(prog, "u_projection"), 1, GL_FALSE, projF.data());
    gl.Uniform1i(im.loc(prog, "u_orthographic"), camera.projection == Projection::Orthographic ? 1 : 0);
    const Vector3d key = scene.lights.key.direction.normalized(), rim = scene.lights.rim.direction.normalized();
    auto lightColor = [](const Light& l) {
      return Eigen::Vector3f(l.color.r * l.intensity, l.color.g * l.intensity, l.color.b * l.intensity);
    };
    const Eigen::Vector3f kc = lightColor(scene.lights.key), rc = lightColor(scene.lights.rim);
    gl.Uniform3f(im.loc(prog, "u_keyDirection"), float(key.x()), float(key.y()), float(key.z()));
    gl.Uniform3f(im.loc(prog, "u_keyColor"), kc.x(), kc.y(), kc.z());
    gl.Uniform3f(im.loc(prog, "u_rimDirection"), float(rim.x()), float(rim.y()), float(rim.z()));
    gl.Uniform3f(im.loc(prog, "u_rimColor"), rc.x(), rc.y(), rc.z());
    auto drawMesh = [&](const PendingMesh& pm) {
      const TriMesh& m = pm.mesh;
      if (m.indices.empty()) return;
      const Material& mat = pm.material;
      const Eigen::Matrix4f model = pm.model.matrix().cast<float>();
      const Eigen::Matrix3f nm =
          (view.topLeftCorner<3, 3>() * pm.model.linear().inverse().transpose()).cast<float>();
      gl.UniformMatrix4fv(im.loc(prog, "u_model"), 1, GL_FALSE, model.data());
      gl.UniformMatrix3fv(im.loc(prog, "u_normalMatrix"), 1, GL_FALSE, nm.data());
      gl.Uniform1i(im.loc(prog, "u_lit"), mat.lit ? 1 : 0);
      gl.Uniform1f(im.loc(prog, "u_ambient"), mat.ambient * scene.lights.ambient);
      gl.Uniform1f(im.loc(prog, "u_diffuse"), mat.diffuse);
      gl.Uniform1f(im.loc(prog, "u_specular"), mat.specular);
      gl.Uniform1f(im.loc(prog, "u_shininess"), mat.shininess);
      gl.Uniform1f(im.loc(prog, "u_rim"), mat.rim);
      std::vector<float> data;
      data.reserve(m.positions.size() * 10);
      for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const Color c = m.colors.empty() ? mat.color : m.colors[i];
        data.insert(data.end(), {m.positions[i].x(), m.positions[i].y(), m.positions[i].z(), m.normals[i].x(),
                                 m.normals[i].y(), m.normals[i].z(), c.r, c.g, c.b, c.a});
      }
      im.drawTriangles(data, 10, {{{0, 3, 0}}, {{1, 3, 3}}, {{2, 4, 6}}}, m.indices);
    };
    // Opaque meshes skip blending (with 4x MSAA its read-modify-write is a large share of
    // the frame); a material with alpha < 1 blends.
    auto drawAll = [&](const std::vector<PendingMesh>& list) {
      for (const PendingMesh& pm : list) {
        const bool blend = pm.material.color.a < 1 ||
                           std::any_of(pm.mesh.colors.begin(), pm.mesh.colors.end(), [](const Color& c) { return c.a < 1; });
        if (blend) gl.Enable(GL_BLEND);
        else gl.Disable(GL_BLEND);
        drawMesh(pm);
      }
      gl.Enable(GL_BLEND);
    };
    drawAll(flat);
    drawAll(lit);
  }

  // Overlays: markers and labels, on top of everything.
  gl.Disable(GL_DEPTH_TEST);
  auto drawMarkers = [&](const std::vector<MarkerVertex>& mv, const std::vector<std::uint32_t>& idx) {
    if (idx.empty()) return;
    const GLuint prog = im.programs.at("marker");
    gl.UseProgram(prog);
    gl.UniformMatrix4fv(im.loc(prog, "u_viewProjection"), 1, GL_FALSE, vpF.data());
    gl.Uniform2f(im.loc(prog, "u_viewport"), float(W), float(H));
    std::vector<float> data(reinterpret_cast<const float*>(mv.data()),
                            reinterpret_cast<const float*>(mv.data()) + mv.size() * (sizeof(MarkerVertex) / sizeof(float)));
    im.drawTriangles(data, 13, {{{0, 3, 0}}, {{1, 2, 3}}, {{2, 4, 5}}, {{3, 4, 9}}}, idx);
  };
  drawMarkers(markers, markerIdx);

  if (!labels.empty()) {
    // Lay out every label in pixels; badges are markers drawn before the text.
    std::map<int, std::vector<TextVertex>> textBySize;
    std::map<int, std::vector<std::uint32_t>> idxBySize;
    std::vector<MarkerVertex> badges;
    std::vector<std::uint32_t> badgeIdx;
    const Eigen::Matrix4d vp = viewProj;
    for (const PendingLabel& pl : labels) {
      const int size = std::max(6, int(std::lround(pl.label.pixelSize)));
      auto f = im.font(size);
      if (!f) return f.error();
      const FontAtlas& atlas = f.value()->first;
      const Vector3d a = projectToPixels(vp, pl.anchor, W, H);
      if (a.z() < -1 || a.z() > 1) continue;
      Vector2d pos(a.x(), a.y());
      if (pl.offsetDirection.norm() > 0 && pl.label.offsetPixels != 0) {
        const double eps = std::max(depthRadius, 1e-9) * 1e-3;
        const Vector3d b = projectToPixels(vp, pl.anchor + pl.offsetDirection.normalized() * eps, W, H);
        Vector2d d(b.x() - a.x(), b.y() - a.y());
        if (d.norm() > 1e-9) pos += d.normalized() * pl.label.offsetPixels;
      }
      const int tw = atlas.textWidth(pl.label.text);
      const int x = int(std::lround(pos.x() - tw / 2.0));
      const int baseline = int(std::lround(pos.y() + atlas.capHeight() / 2.0));
      if (pl.label.badge) {
        const float r = float(std::max(tw, atlas.capHeight())) * 0.5f + 0.45f * size;
        const auto base = static_cast<std::uint32_t>(badges.size());
        for (auto [cx, cy] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
          MarkerVertex v{};
          for (int k = 0; k < 3; ++k) v.center[k] = float(pl.anchor[k]);
          v.corner[0] = cx, v.corner[1] = cy;
          setColor(v.color, pl.label.badgeColor);
          v.shape[0] = r, v.shape[1] = 0;
          v.shape[2] = float(pos.x() - a.x()), v.shape[3] = float(pos.y() - a.y());
          badges.push_back(v);
        }
        badgeIdx.insert(badgeIdx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      }
      auto& tv = textBySize[size];
      auto& ti = idxBySize[size];
      for (const FontAtlas::Quad& q : atlas.layout(pl.label.text, x, baseline)) {
        const auto base = static_cast<std::uint32_t>(tv.size());
        for (auto [px, py, u, v] : {std::array<float, 4>{q.x0, q.y0, q.u0, q.v0}, {q.x1, q.y0, q.u1, q.v0},
                                    {q.x1, q.y1, q.u1, q.v1}, {q.x0, q.y1, q.u0, q.v1}}) {
          TextVertex t{};
          t.pixel[0] = px, t.pixel[1] = py, t.uv[0] = u, t.uv[1] = v;
          setColor(t.color, pl.label.color);
          tv.push_back(t);
        }
        ti.insert(ti.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      }
    }
    drawMarkers(badges, badgeIdx);
    const GLuint prog = im.programs.at("text");
    gl.UseProgram(prog);
    gl.Uniform2f(im.loc(prog, "u_viewport"), float(W), float(H));
    gl.Uniform1i(im.loc(prog, "u_atlas"), 0);
    gl.Uniform4f(im.loc(prog, "u_haloColor"), bg.r, bg.g, bg.b, 0.9f);
    gl.ActiveTexture(GL_TEXTURE0);
    for (auto& [size, tv] : textBySize) {
      auto f = im.font(size);
      if (!f) return f.error();
      gl.BindTexture(GL_TEXTURE_2D, f.value()->second);
      gl.Uniform2f(im.loc(prog, "u_texel"), 1.0f / f.value()->first.width(), 1.0f / f.value()->first.height());
      gl.Uniform1f(im.loc(prog, "u_haloRadius"), std::max(1.5f, size * 0.14f));
      std::vector<float> data(reinterpret_cast<const float*>(tv.data()),
                              reinterpret_cast<const float*>(tv.data()) + tv.size() * (sizeof(TextVertex) / sizeof(float)));
      im.drawTriangles(data, 8, {{{0, 2, 0}}, {{1, 2, 2}}, {{2, 4, 4}}}, idxBySize[size]);
    }
  }
  gl.Enable(GL_DEPTH_TEST);

  // ---- Resolve and read ---------------------------------------------------------------
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, im.fbo);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, im.ctx->resolveFramebuffer());
  gl.BlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  if (const GLenum err = gl.GetError(); err != GL_NO_ERROR)
    return Error::runtime("Renderer::render(): GL error 0x" + std::to_string(err) + " while drawing");
  auto pixels = im.ctx->readPixels();
  if (!pixels) return pixels.error();
  Image img;
  img.width = W;
  img.height = H;
  img.rgba = std::move(pixels).value();
  return img;
}

}  // namespace knot::render
