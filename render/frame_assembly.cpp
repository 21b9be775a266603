#include "render/frame_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "render/crossing_labels.hpp"
#include "render/diagram_geometry.hpp"

namespace knot::render {

using core::Error;
using core::Result;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// On-screen pixels per world unit at the target (for adaptive tessellation).
double pixelsPerUnit(const Camera& cam, int height) {
  if (cam.projection == Projection::Orthographic) return height / std::max(cam.orthoHeight, 1e-12);
  return height / (2 * std::max(cam.distance, 1e-12) * std::tan(cam.fovYDeg * 3.14159265358979323846 / 360));
}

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
  fc.orthographic = camera.projection == Projection::Orthographic;
  fc.source = camera;
  return fc;
}

// The world bounds of meshes.
Eigen::AlignedBox3d meshBounds(const std::vector<DrawMesh>& meshes) {
  Eigen::AlignedBox3d box;
  for (const DrawMesh& dm : meshes)
    for (const Eigen::Vector3f& p : dm.mesh->positions) box.extend(dm.model * p.cast<double>());
  return box;
}

void setColor(float* dst, const Color& c) { dst[0] = c.r, dst[1] = c.g, dst[2] = c.b, dst[3] = c.a; }

// A label waiting to be laid out, with its world anchor.
struct PendingLabel {
  Label label;
  Vector3d anchor;
  Vector3d offsetDirection;  // world
  bool screen = false;       // anchor.x(), anchor.y() are pixels of the image
};

// The bytes of what a mesh is made from: equal keys give equal meshes.
class Key {
 public:
  explicit Key(char kind) { bytes_.push_back(kind); }
  template <class T>
  Key& add(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes_.append(p, sizeof(T));
    return *this;
  }
  Key& add(const std::vector<Vector3d>& pts) {
    add(pts.size());
    for (const Vector3d& p : pts) add(p.x()).add(p.y()).add(p.z());
    return *this;
  }
  Key& add(const Color& c) { return add(c.r).add(c.g).add(c.b).add(c.a); }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

}  // namespace

struct FrameAssembler::Impl {
  // Meshes of the last frame and of this one, by key: a mesh not used in a frame is
  // dropped after the next.
  std::map<std::string, std::shared_ptr<const TriMesh>> previous, current;
  std::map<int, FontAtlas> fonts;
  CacheStats stats;

  template <class Make>
  Result<std::shared_ptr<const TriMesh>> mesh(std::string key, Make make) {
    if (auto it = current.find(key); it != current.end()) {
      ++stats.reused;
      return it->second;
    }
    if (auto it = previous.find(key); it != previous.end()) {
      ++stats.reused;
      return current.emplace(std::move(key), it->second).first->second;
    }
    Result<TriMesh> built = make();
    if (!built) return built.error();
    ++stats.built;
    auto m = std::make_shared<const TriMesh>(std::move(built).value());
    current.emplace(std::move(key), m);
    return m;
  }

  Result<const FontAtlas*> font(int pixelSize) {
    auto it = fonts.find(pixelSize);
    if (it != fonts.end()) return &it->second;
    auto atlas = FontAtlas::build(fontPath(), pixelSize);
    if (!atlas) return atlas.error();
    return &fonts.emplace(pixelSize, std::move(atlas).value()).first->second;
  }

  Result<Frame> assemble(const Scene& scene, const Camera& camera, int W, int H);
};

FrameAssembler::FrameAssembler() : impl_(std::make_unique<Impl>()) {}
FrameAssembler::~FrameAssembler() = default;

const FrameAssembler::CacheStats& FrameAssembler::lastStats() const { return impl_->stats; }

Result<Frame> FrameAssembler::assemble(const Scene& scene, const Camera& camera, int width, int height) {
  if (width <= 0 || height <= 0) return Error::input("FrameAssembler::assemble(): the image size must be positive");
  return impl_->assemble(scene, camera, width, height);
}

Result<Frame> FrameAssembler::Impl::assemble(const Scene& scene, const Camera& camera, int W, int H) {
  stats = {};
  previous.swap(current);
  current.clear();
  Frame fg;
  fg.camera = frameCamera(scene, camera, W, H);
  fg.lights = scene.lights;
  const FrameCamera& fc = fg.camera;
  auto& lines = fg.lines;
  auto& lineIdx = fg.lineIdx;
  const double ppu = fc.ppu;
  std::vector<PendingLabel> labels;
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
    if (lineIdx.size() > first) fg.lineBatches.push_back({first, lineIdx.size() - first, width});
  };
  auto addMarker = [](std::vector<MarkerVertex>& markers, std::vector<std::uint32_t>& idx, const Vector3d& p,
                      float radius, float ring, const Color& c, const Vector2d& offset = Vector2d::Zero()) {
    const auto base = static_cast<std::uint32_t>(markers.size());
    for (auto [cx, cy] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
      MarkerVertex v{};
      for (int k = 0; k < 3; ++k) v.center[k] = float(p[k]);
      v.corner[0] = cx, v.corner[1] = cy;
      setColor(v.color, c);
      v.shape[0] = radius, v.shape[1] = ring;
      v.shape[2] = float(offset.x()), v.shape[3] = float(offset.y());
      markers.push_back(v);
    }
    idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  };
  auto addMesh = [&](std::vector<DrawMesh>& list, Result<std::shared_ptr<const TriMesh>> m, const Eigen::Affine3d& xf,
                     const Material& material, const std::string& node, bool outline = false, bool closed = false,
                     bool vertexShadows = false) {
    if (!m) {
      status = m.error();
      return;
    }
    list.push_back({std::move(m).value(), xf, material, node, outline, closed, vertexShadows});
  };
  // For the shadows: the ground (the first visible grid's plane) and the thinnest rope.
  std::optional<GroundPlane> grid;
  double thinnestRope = 0;

  forEachVisible(scene.root, Eigen::Affine3d::Identity(), [&](const Node& node, const Eigen::Affine3d& xf) {
    if (!status) return;
    const double scale = xf.linear().norm() / std::sqrt(3.0);
    if (const auto* dn = std::get_if<DiagramNode>(&node.kind)) {
      const DiagramStyle& st = dn->style;
      const DiagramDrawing dd = drawDiagram(dn->diagram, st);
      Material flatMat = node.material;
      flatMat.lit = false;
      TriMesh strokes;
      for (const StrokeRun& run : dd.runs) {
        const bool hi = run.exterior;
        strokes.append(strokeMesh(run, dd.strokeWidth, hi ? st.exteriorColor : st.strokeColor, st.gradient && !hi,
                                  st.startColor, st.endColor));
      }
      if (st.endMarkers && !dd.runs.empty()) {
        strokes.append(discMesh(dd.start, dd.strokeWidth * 1.0, st.gradient ? st.startColor : st.strokeColor));
        strokes.append(discMesh(dd.end, dd.strokeWidth * 1.0, st.gradient ? st.endColor : st.strokeColor));
      }
      fg.flat.push_back({std::make_shared<const TriMesh>(std::move(strokes)), xf, flatMat, node.name});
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
          addMarker(fg.markers, fg.markerIdx, p, std::clamp(strokePx * 1.6f, 6.0f, 0.8f * st.labelPixelSize),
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
      const double radiusPixels = o.radius * scale * ppu;
      o.sides = rn->sides > 0 ? rn->sides : adaptiveSides(radiusPixels);
      o.smooth = rn->smooth;
      // The bends' rings, like the sides, as few as keep the silhouette within a quarter
      // pixel of the true tube's (smoothed curves keep the default: their bends are wider).
      o.angleTolerance = rn->angleTolerance > 0 ? rn->angleTolerance
                         : rn->smooth           ? kDefaultAngleTolerance
                                                : adaptiveRingAngle(radiusPixels);
      o.gradient = rn->gradient;
      o.startColor = rn->startColor;
      o.endColor = rn->endColor;
      Key key('r');
      key.add(rn->points).add(o.radius).add(o.sides).add(o.smooth).add(o.angleTolerance).add(o.gradient);
      if (o.gradient) key.add(o.startColor).add(o.endColor);
      addMesh(fg.lit, mesh(key.take(), [&]() -> Result<TriMesh> { return tubeMesh(rn->points, o); }), xf, node.material,
              node.name, scene.effects.outline, o.caps);
      const double worldRadius = o.radius * scale;
      if (worldRadius > 0 && (thinnestRope == 0 || worldRadius < thinnestRope)) thinnestRope = worldRadius;
    } else if (const auto* fn = std::get_if<FingersNode>(&node.kind)) {
      const double size = fingerSize(*fn);
      // A fingertip that covers few pixels is drawn with fewer triangles (its radius in
      // pixels at the camera's target; a sphere has one level).
      const int level = fn->shape == FingerShape::Fingertip ? fingertipLevel(size * scale * ppu) : 0;
      Key key('f');
      key.add(fn->tips).add(fn->directions).add(static_cast<int>(fn->shape)).add(size).add(level);
      addMesh(fg.lit, mesh(key.take(), [&] { return fingersMesh(*fn, size, level); }), xf, node.material, node.name,
              false, true, true);
    } else if (const auto* fx = std::get_if<FixturesNode>(&node.kind)) {
      Key key('x');
      key.add(fx->posts.size());
      for (const Post& p : fx->posts) key.add(p.base.x()).add(p.base.y()).add(p.base.z()).add(p.height).add(p.radius);
      key.add(fx->rods.size());
      for (const Rod& r : fx->rods)
        key.add(r.a.x()).add(r.a.y()).add(r.a.z()).add(r.b.x()).add(r.b.y()).add(r.b.z()).add(r.radius);
      addMesh(fg.lit, mesh(key.take(), [&]() -> Result<TriMesh> { return fixturesMesh(*fx); }), xf, node.material,
              node.name, false, true);
    } else if (const auto* g = std::get_if<GridNode>(&node.kind)) {
      if (!grid) {
        const Vector3d c = xf * Vector3d::Zero();
        grid = GroundPlane{c.z(), c.head<2>(), g->halfExtent * scale, {}, 1};
      }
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
        pl.screen = ln->screen;
        pl.anchor = ln->screen ? l.position : Vector3d(xf * l.position);
        pl.offsetDirection = ln->screen ? Vector3d(Vector3d::Zero()) : Vector3d(xf.linear() * l.offsetDirection);
        labels.push_back(pl);
      }
    } else if (const auto* mn = std::get_if<MarkersNode>(&node.kind)) {
      for (const Vector3d& p : mn->points)
        addMarker(fg.markers, fg.markerIdx, xf * p, mn->pixelRadius, mn->ring ? std::max(1.5f, mn->pixelRadius * 0.35f) : 0.0f,
                  mn->color);
    }
  });
  if (!status) return status.error();
  fg.effects = scene.effects;
  if (scene.effects.shadows && !fg.lit.empty()) {
    // Without a grid the ground lies just under the lowest lit mesh.
    GroundPlane ground;
    if (grid) {
      ground = *grid;
      ground.halfExtent *= 1.6;  // shadows may fall past the grid's last line
    } else {
      const Eigen::AlignedBox3d box = meshBounds(fg.lit);
      const double size = std::max(box.diagonal().norm(), 1e-9);
      ground = GroundPlane{box.min().z() - 0.02 * size, box.center().head<2>(), size, {}, 1};
    }
    const double contact = thinnestRope > 0 ? 6 * thinnestRope : 0.03 * 2 * ground.halfExtent;
    fg.shadow = shadowSetup(fg.lit, scene.lights, camera, ground, contact, W, H);
    if (fg.shadow) {
      fg.shadow->strength = scene.effects.shadowStrength;
      // Where shadows can fall: the casters' bounds, and their corners cast along the
      // light onto the ground, grown by the widest penumbra and the blocker search.
      const Eigen::AlignedBox3d casters = meshBounds(fg.lit);
      const Vector3d l = fg.shadow->toLight;
      Eigen::AlignedBox2d area;
      for (int i = 0; i < 8; ++i) {
        const Vector3d c = casters.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
        area.extend(Eigen::Vector2d(c.head<2>()));
        area.extend(Eigen::Vector2d((c - l * (c.z() - ground.z) / std::max(l.z(), 1e-9)).head<2>()));
      }
      const double grow = 0.5 * fg.shadow->contactRange + 4 * fg.shadow->texelWorld;
      area.min() -= Eigen::Vector2d::Constant(grow);
      area.max() += Eigen::Vector2d::Constant(grow);
      const Eigen::AlignedBox2d square(ground.center - Eigen::Vector2d::Constant(ground.halfExtent),
                                       ground.center + Eigen::Vector2d::Constant(ground.halfExtent));
      ground.area = area.intersection(square);
      // (Without a rope, every pixel: the rule is the rope's.)
      ground.layerScale = thinnestRope > 0 && thinnestRope * ppu >= kGroundLayerRopePixels ? 2 : 1;
      fg.ground = ground;
    }
  }

  // Every label laid out in pixels; badges are markers drawn before the text.
  std::map<int, TextBatch> textBySize;
  for (const PendingLabel& pl : labels) {
    const int size = std::max(6, int(std::lround(pl.label.pixelSize)));
    auto f = font(size);
    if (!f) return f.error();
    const FontAtlas& atlas = *f.value();
    const Vector3d a = pl.screen ? Vector3d(pl.anchor.x(), pl.anchor.y(), 0) : projectToPixels(fc.viewProj, pl.anchor, W, H);
    if (a.z() < -1 || a.z() > 1) continue;
    Vector2d pos(a.x(), a.y());
    if (pl.offsetDirection.norm() > 0 && pl.label.offsetPixels != 0) {
      const double eps = std::max(fc.depthRadius, 1e-9) * 1e-3;
      const Vector3d b = projectToPixels(fc.viewProj, pl.anchor + pl.offsetDirection.normalized() * eps, W, H);
      Vector2d d(b.x() - a.x(), b.y() - a.y());
      if (d.norm() > 1e-9) pos += d.normalized() * pl.label.offsetPixels;
    }
    const int tw = atlas.textWidth(pl.label.text);
    const int x = int(std::lround(pos.x() - tw / 2.0));
    const int baseline = int(std::lround(pos.y() + atlas.capHeight() / 2.0));
    if (pl.label.badge && !pl.screen) {
      const float r = float(std::max(tw, atlas.capHeight())) * 0.5f + 0.45f * size;
      addMarker(fg.badges, fg.badgeIdx, pl.anchor, r, 0, pl.label.badgeColor, pos - Vector2d(a.x(), a.y()));
    }
    TextBatch& batch = textBySize[size];
    batch.pixelSize = size;
    batch.atlas = &atlas;
    for (const FontAtlas::Quad& q : atlas.layout(pl.label.text, x, baseline)) {
      const auto base = static_cast<std::uint32_t>(batch.vertices.size());
      for (auto [px, py, u, v] : {std::array<float, 4>{q.x0, q.y0, q.u0, q.v0}, {q.x1, q.y0, q.u1, q.v0},
                                  {q.x1, q.y1, q.u1, q.v1}, {q.x0, q.y1, q.u0, q.v1}}) {
        TextVertex t{};
        t.pixel[0] = px, t.pixel[1] = py, t.uv[0] = u, t.uv[1] = v;
        setColor(t.color, pl.label.color);
        batch.vertices.push_back(t);
      }
      batch.indices.insert(batch.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    fg.labels.push_back({pl.label.text, pos, size, pl.label.color});
  }
  for (auto& [size, batch] : textBySize) fg.text.push_back(std::move(batch));
  return fg;
}

int shadowMapSize(const Eigen::AlignedBox3d& casters, const GroundPlane& ground, const Camera& camera, double across,
                  int W, int H) {
  // Pixels per world unit where the shadows are nearest the eye: at the point of the
  // casters' bounds, taken down to the ground, closest to it (in perspective; everywhere
  // the same in orthographic), but never nearer than a quarter of the camera's distance.
  double ppu = pixelsPerUnit(camera, H);
  if (camera.projection != Projection::Orthographic) {
    Eigen::AlignedBox3d near = casters;
    near.extend(Vector3d(casters.min().x(), casters.min().y(), ground.z));
    const Vector3d eye = camera.eye();
    const double d = std::max((eye - eye.cwiseMax(near.min()).cwiseMin(near.max())).norm(), 0.25 * camera.distance);
    ppu *= camera.distance / d;
  }
  // (16 more: the margin that shadowSetup adds around the casters, 16 texels in all.)
  const double wanted = std::min(kShadowTexelsPerPixel * across * ppu + 16, 4096.0);
  const int imageBound = 1 << int(std::ceil(std::log2(kShadowTexelsPerPixel * std::max(W, H))));
  const int size = int(std::ceil(wanted / kShadowMapStep)) * kShadowMapStep;
  return std::clamp(size, 512, std::clamp(imageBound, 512, 4096));
}

std::optional<ShadowSetup> shadowSetup(const std::vector<DrawMesh>& lit, const Lights& lights, const Camera& camera,
                                       const GroundPlane& ground, double contactRange, int W, int H) {
  const Eigen::AlignedBox3d casters = meshBounds(lit);
  if (casters.isEmpty()) return std::nullopt;
  // The key light in world coordinates (it is fixed to the camera), raised to at least
  // 55 degrees above the ground.
  const Eigen::Matrix3d viewRot = camera.viewMatrix().topLeftCorner<3, 3>();
  Vector3d l = viewRot.transpose() * lights.key.direction.normalized();
  const double flat = l.head<2>().norm();
  const double minRise = std::tan(55.0 * 3.14159265358979323846 / 180);
  if (!(l.z() >= minRise * flat)) l.z() = std::max(minRise * flat, 1e-9);
  if (flat < 1e-9) l = Vector3d::UnitZ();
  l.normalize();
  // The light's basis: back = toward the light, right and up across it.
  const Vector3d back = l;
  const Vector3d helper = std::abs(back.z()) < 0.99 ? Vector3d(Vector3d::UnitZ()) : Vector3d(Vector3d::UnitX());
  const Vector3d right = helper.cross(back).normalized();
  const Vector3d up = back.cross(right);
  // Extents in light space: every caster, and for the depth range the ground's corners.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, z0 = 1e300, z1 = -1e300;
  auto extend = [&](const Vector3d& p, bool across) {
    if (across) {
      x0 = std::min(x0, p.dot(right)), x1 = std::max(x1, p.dot(right));
      y0 = std::min(y0, p.dot(up)), y1 = std::max(y1, p.dot(up));
    }
    z0 = std::min(z0, p.dot(back)), z1 = std::max(z1, p.dot(back));
  };
  for (int i = 0; i < 8; ++i) extend(casters.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)), true);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      extend(Vector3d(ground.center.x() + sx * ground.halfExtent, ground.center.y() + sy * ground.halfExtent, ground.z),
             false);
  // A square map with a margin of a few texels, so the PCF taps near its edge stay inside.
  const int size = shadowMapSize(casters, ground, camera, std::max({x1 - x0, y1 - y0, 1e-9}), W, H);
  const double half = 0.5 * std::max({x1 - x0, y1 - y0, 1e-9}) * (1 + 16.0 / size);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const double pad = 0.01 * std::max(z1 - z0, 1e-9);
  const double zNear = z1 + pad, zFar = z0 - pad;  // along `back`: larger is nearer the light
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = back.transpose();
  Eigen::Matrix4d proj = Eigen::Matrix4d::Identity();
  proj(0, 0) = 1 / half, proj(0, 3) = -cx / half;
  proj(1, 1) = 1 / half, proj(1, 3) = -cy / half;
  // Light-space depth z maps to NDC −1 at zNear and +1 at zFar.
  proj(2, 2) = -2 / (zNear - zFar), proj(2, 3) = (zNear + zFar) / (zNear - zFar);
  ShadowSetup s;
  s.lightViewProj = proj * view;
  s.toLight = back;
  s.depthSpan = zNear - zFar;
  s.texelWorld = 2 * half / size;
  s.contactRange = std::max(contactRange, 2 * s.texelWorld);
  s.size = size;
  return s;
}

Result<std::vector<NamedMesh>> frameMeshes(const Scene& scene, const Camera& camera, int width, int height) {
  FrameAssembler assembler;
  auto frame = assembler.assemble(scene, camera, width, height);
  if (!frame) return frame.error();
  std::vector<NamedMesh> out;
  for (const auto* list : {&frame->flat, &frame->lit}) {
    for (const DrawMesh& dm : *list) {
      NamedMesh nm;
      nm.material = dm.material;
      nm.mesh.append(*dm.mesh, dm.model);
      if (nm.mesh.colors.empty()) nm.mesh.paint(dm.material.color);
      out.push_back(std::move(nm));
    }
  }
  return out;
}

}  // namespace knot::render
