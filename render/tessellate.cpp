#include "render/tessellate.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <mutex>
#include <optional>

#include "render/embedded_assets.hpp"

namespace knot::render {

using Eigen::Vector3d;
using Eigen::Vector3f;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Drops consecutive duplicate points.
std::vector<Vector3d> dedup(const std::vector<Vector3d>& chain) {
  std::vector<Vector3d> out;
  for (const Vector3d& p : chain)
    if (out.empty() || (p - out.back()).norm() > 1e-12) out.push_back(p);
  return out;
}

// A unit vector perpendicular to t.
Vector3d perpendicular(const Vector3d& t) {
  Vector3d axis = std::abs(t.x()) < 0.6 ? Vector3d::UnitX() : (std::abs(t.y()) < 0.6 ? Vector3d::UnitY() : Vector3d::UnitZ());
  return (axis - t * t.dot(axis)).normalized();
}
}  // namespace

void TriMesh::append(const TriMesh& m, const Eigen::Affine3d& xf) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  const Eigen::Matrix3d nm = xf.linear().inverse().transpose();
  const bool hadColors = !colors.empty() || positions.empty();
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    positions.push_back((xf * m.positions[i].cast<double>()).cast<float>());
    normals.push_back((nm * m.normals[i].cast<double>()).normalized().cast<float>());
  }
  if (!m.colors.empty() && hadColors) {
    colors.insert(colors.end(), m.colors.begin(), m.colors.end());
  } else if (!colors.empty()) {
    colors.resize(positions.size(), Color::hex(0xffffff));
  }
  for (std::uint32_t i : m.indices) indices.push_back(base + i);
}

void TriMesh::paint(const Color& c) { colors.assign(positions.size(), c); }

CenterLine tubeCenterLine(const std::vector<Vector3d>& chainIn, const TubeOptions& o) {
  CenterLine cl;
  const std::vector<Vector3d> p = dedup(chainIn);
  if (p.size() < 2) return cl;
  const std::size_t n = p.size();
  std::vector<double> cum(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) cum[i] = cum[i - 1] + (p[i] - p[i - 1]).norm();
  const double total = cum.back();
  const double tolRad = std::max(0.5, o.angleTolerance) * kPi / 180.0;

  auto push = [&](const Vector3d& q, const Vector3d& t, double s) {
    cl.points.push_back(q);
    cl.tangents.push_back(t.normalized());
    cl.along.push_back(std::clamp(s / total, 0.0, 1.0));
  };

  if (!o.smooth) {
    push(p[0], p[1] - p[0], 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const Vector3d din = (p[i] - p[i - 1]).normalized();
      const Vector3d dout = (p[i + 1] - p[i]).normalized();
      const double phi = std::acos(std::clamp(din.dot(dout), -1.0, 1.0));
      if (phi < 1e-6) {
        push(p[i], din, cum[i]);
        continue;
      }
      // A fillet arc of 1.5 tube radii, but never leaving the vertex by more than one tube
      // radius (so the rope still reaches its grasp vertex at hairpins), kept short on short
      // segments. Radii near one tube radius are avoided: there the inner wall would
      // collapse to a point.
      const double c2 = std::cos(phi / 2);
      double rho = std::min(1.5 * o.radius, o.radius * c2 / std::max(1 - c2, 1e-12));
      if (rho > 0.8 * o.radius && rho < 1.2 * o.radius) rho = 0.8 * o.radius;
      double t = rho * std::tan(phi / 2);
      const double lin = cum[i] - cum[i - 1], lout = cum[i + 1] - cum[i];
      t = std::min(t, 0.45 * std::min(lin, lout));
      rho = t / std::tan(phi / 2);
      Vector3d bis = dout - din;
      bis = bis.norm() > 1e-12 ? bis.normalized() : perpendicular(din);
      const Vector3d center = p[i] + bis * (t / std::sin(phi / 2));
      const Vector3d a = p[i] - din * t;
      const Vector3d u = (a - center) / std::max(rho, 1e-300);
      const int steps = std::max(1, static_cast<int>(std::ceil(phi / tolRad)));
      for (int k = 0; k <= steps; ++k) {
        const double th = phi * k / steps;
        const Vector3d q = rho > 0 ? Vector3d(center + rho * (std::cos(th) * u + std::sin(th) * din)) : p[i];
        const Vector3d tan = -std::sin(th) * u + std::cos(th) * din;
        push(q, rho > 0 ? tan : (k == 0 ? din : dout), cum[i] + (2.0 * k / steps - 1.0) * t);
      }
    }
    push(p[n - 1], p[n - 1] - p[n - 2], total);
    return cl;
  }

  // Centripetal Catmull-Rom through every vertex, sampled finely, then thinned so that
  // consecutive kept samples turn by at most the tolerance.
  auto at = [&](long i) {
    if (i < 0) return Vector3d(2 * p[0] - p[1]);
    if (i >= static_cast<long>(n)) return Vector3d(2 * p[n - 1] - p[n - 2]);
    return p[static_cast<std::size_t>(i)];
  };
  std::vector<Vector3d> fine;
  std::vector<double> fineS;
  const int per = 48;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vector3d P0 = at(long(i) - 1), P1 = p[i], P2 = p[i + 1], P3 = at(long(i) + 2);
    auto knot = [](const Vector3d& a, const Vector3d& b) { return std::sqrt(std::max((b - a).norm(), 1e-12)); };
    const double t0 = 0, t1 = t0 + knot(P0, P1), t2 = t1 + knot(P1, P2), t3 = t2 + knot(P2, P3);
    for (int k = (i == 0 ? 0 : 1); k <= per; ++k) {
      const double t = t1 + (t2 - t1) * k / per;
      const Vector3d A1 = (t1 - t) / (t1 - t0) * P0 + (t - t0) / (t1 - t0) * P1;
      const Vector3d A2 = (t2 - t) / (t2 - t1) * P1 + (t - t1) / (t2 - t1) * P2;
      const Vector3d A3 = (t3 - t) / (t3 - t2) * P2 + (t - t2) / (t3 - t2) * P3;
      const Vector3d B1 = (t2 - t) / (t2 - t0) * A1 + (t - t0) / (t2 - t0) * A2;
      const Vector3d B2 = (t3 - t) / (t3 - t1) * A2 + (t - t1) / (t3 - t1) * A3;
      fine.push_back((t2 - t) / (t2 - t1) * B1 + (t - t1) / (t2 - t1) * B2);
      fineS.push_back(cum[i] + (cum[i + 1] - cum[i]) * k / per);
    }
  }
  const std::size_t m = fine.size();
  auto tangentAt = [&](std::size_t j) {
    const Vector3d d = fine[std::min(j + 1, m - 1)] - fine[j > 0 ? j - 1 : 0];
    return Vector3d(d.normalized());
  };
  std::size_t last = 0;
  push(fine[0], tangentAt(0), fineS[0]);
  for (std::size_t j = 1; j + 1 < m; ++j) {
    const double turn = std::acos(std::clamp(tangentAt(last).dot(tangentAt(j + 1)), -1.0, 1.0));
    if (turn > tolRad) {
      push(fine[j], tangentAt(j), fineS[j]);
      last = j;
    }
  }
  push(fine[m - 1], tangentAt(m - 1), fineS[m - 1]);
  return cl;
}

TriMesh tubeMesh(const std::vector<Vector3d>& chain, const TubeOptions& o) {
  TriMesh mesh;
  const CenterLine cl = tubeCenterLine(chain, o);
  const std::size_t rings = cl.points.size();
  if (rings < 2) return mesh;
  const int S = std::max(3, o.sides);
  // Rotation-minimising frames by double reflection.
  std::vector<Vector3d> r(rings);
  r[0] = perpendicular(cl.tangents[0]);
  for (std::size_t j = 0; j + 1 < rings; ++j) {
    const Vector3d v1 = cl.points[j + 1] - cl.points[j];
    const double c1 = v1.dot(v1);
    if (c1 < 1e-24) {
      r[j + 1] = r[j];
      continue;
    }
    const Vector3d rL = r[j] - (2 / c1) * v1.dot(r[j]) * v1;
    const Vector3d tL = cl.tangents[j] - (2 / c1) * v1.dot(cl.tangents[j]) * v1;
    const Vector3d v2 = cl.tangents[j + 1] - tL;
    const double c2 = v2.dot(v2);
    Vector3d rn = c2 < 1e-24 ? rL : Vector3d(rL - (2 / c2) * v2.dot(rL) * v2);
    rn -= cl.tangents[j + 1] * rn.dot(cl.tangents[j + 1]);
    r[j + 1] = rn.norm() > 1e-12 ? rn.normalized() : perpendicular(cl.tangents[j + 1]);
  }
  auto colorAt = [&](double s) { return mixColor(o.startColor, o.endColor, s); };
  for (std::size_t j = 0; j < rings; ++j) {
    const Vector3d b = cl.tangents[j].cross(r[j]);
    for (int k = 0; k < S; ++k) {
      const double a = 2 * kPi * k / S;
      const Vector3d dir = std::cos(a) * r[j] + std::sin(a) * b;
      mesh.positions.push_back((cl.points[j] + o.radius * dir).cast<float>());
      mesh.normals.push_back(dir.cast<float>());
      if (o.gradient) mesh.colors.push_back(colorAt(cl.along[j]));
    }
  }
  for (std::uint32_t j = 0; j + 1 < rings; ++j) {
    for (std::uint32_t k = 0; k < std::uint32_t(S); ++k) {
      const std::uint32_t k1 = (k + 1) % S;
      const std::uint32_t a = j * S + k, bb = j * S + k1, c = (j + 1) * S + k1, d = (j + 1) * S + k;
      mesh.indices.insert(mesh.indices.end(), {a, bb, c, a, c, d});
    }
  }
  if (o.caps) {
    for (int end = 0; end < 2; ++end) {
      const std::size_t j = end == 0 ? 0 : rings - 1;
      const Vector3d nrm = end == 0 ? Vector3d(-cl.tangents[j]) : cl.tangents[j];
      const auto center = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.push_back(cl.points[j].cast<float>());
      mesh.normals.push_back(nrm.cast<float>());
      if (o.gradient) mesh.colors.push_back(colorAt(cl.along[j]));
      const Vector3d b = cl.tangents[j].cross(r[j]);
      for (int k = 0; k < S; ++k) {
        const double a = 2 * kPi * k / S;
        mesh.positions.push_back((cl.points[j] + o.radius * (std::cos(a) * r[j] + std::sin(a) * b)).cast<float>());
        mesh.normals.push_back(nrm.cast<float>());
        if (o.gradient) mesh.colors.push_back(colorAt(cl.along[j]));
      }
      for (std::uint32_t k = 0; k < std::uint32_t(S); ++k) {
        const std::uint32_t k1 = (k + 1) % S;
        if (end == 0) mesh.indices.insert(mesh.indices.end(), {center, center + 1 + k1, center + 1 + k});
        else mesh.indices.insert(mesh.indices.end(), {center, center + 1 + k, center + 1 + k1});
      }
    }
  }
  return mesh;
}

double ropeAngleTolerance(const RopeNode& rope) {
  return rope.angleTolerance > 0 ? rope.angleTolerance : kDefaultAngleTolerance;
}

double ropeRadius(const RopeNode& rope) {
  if (rope.radius > 0) return rope.radius;
  Eigen::AlignedBox3d box;
  for (const Vector3d& p : rope.points) box.extend(p);
  const double d = box.isEmpty() ? 1.0 : box.diagonal().norm();
  return 0.012 * (d > 0 ? d : 1.0);
}

int sidesForSilhouette(double radiusPixels) {
  // A regular polygon of s sides inscribed in a circle of radius r departs from it by
  // r (1 - cos(pi / s)), its sagitta; with 4x MSAA a quarter pixel is one sample's step.
  const double r = std::max(0.0, radiusPixels);
  if (r <= kSilhouettePixels) return 3;
  return std::max(3, static_cast<int>(std::ceil(kPi / std::acos(1.0 - kSilhouettePixels / r) - 1e-9)));
}

int adaptiveSides(double radiusPixels) {
  int s = std::clamp(sidesForSilhouette(radiusPixels), 8, 40);
  return s + (s % 2);
}

double adaptiveRingAngle(double radiusPixels) {
  const double outer = 2.5 * std::max(0.0, radiusPixels);
  const double most = outer <= kSilhouettePixels ? 180.0 : 2 * std::acos(1.0 - kSilhouettePixels / outer) * 180.0 / kPi;
  // n rings a full turn: the fewest with no more than `most` degrees each.
  const int n = std::clamp(static_cast<int>(std::ceil(360.0 / most - 1e-9)), 8, 90);
  return 360.0 / n;
}

TriMesh sphereMesh(const Vector3d& c, double radius, int rings, int segments) {
  // Poles are single vertices and the seam is shared, so no two vertices coincide.
  TriMesh m;
  rings = std::max(rings, 3);
  segments = std::max(segments, 4);
  auto vertex = [&](const Vector3d& n) {
    m.positions.push_back((c + radius * n).cast<float>());
    m.normals.push_back(n.cast<float>());
  };
  vertex(Vector3d::UnitZ());
  for (int i = 1; i < rings; ++i) {
    const double th = kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double ph = 2 * kPi * j / segments;
      vertex(Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  vertex(-Vector3d::UnitZ());
  const auto S = std::uint32_t(segments);
  const auto bottom = std::uint32_t(m.positions.size() - 1);
  auto at = [&](int ring, std::uint32_t j) { return 1 + std::uint32_t(ring - 1) * S + j % S; };
  for (std::uint32_t j = 0; j < S; ++j) m.indices.insert(m.indices.end(), {0u, at(1, j), at(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i) {
    for (std::uint32_t j = 0; j < S; ++j) {
      const std::uint32_t a = at(i, j), b = at(i, j + 1), cc = at(i + 1, j + 1), d = at(i + 1, j);
      m.indices.insert(m.indices.end(), {a, d, cc, a, cc, b});
    }
  }
  for (std::uint32_t j = 0; j < S; ++j)
    m.indices.insert(m.indices.end(), {bottom, at(rings - 1, j + 1), at(rings - 1, j)});
  return m;
}

TriMesh cylinderMesh(const Vector3d& a, const Vector3d& b, double radius, int sides) {
  TubeOptions o;
  o.radius = radius;
  o.sides = sides;
  o.caps = true;
  return tubeMesh({a, b}, o);
}

namespace {

// The assets are PLY rather than OBJ: assimp's OBJ reader sets up a 16 MB stream buffer
// (its IOStreamBuffer's default cache) however small the file, which costs a process about
// 35 ms of first-touch page faults here; its PLY reader reads the full fingertip in about
// 2 ms (docs/performance.md, "Fixed costs of a process"). The PLY files list each part's
// vertices in the order its faces first use them, so the mesh is the same, bit for bit, as
// the OBJ import it replaces.
core::Result<TriMesh> readFingertip(const std::string& file) {
  const std::string text = embeddedAsset(file);
  if (text.empty()) return core::Error::internal("fingertipMesh(): assets/" + file + " is not embedded");
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFileFromMemory(
      text.data(), text.size(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals,
      "ply");
  if (!s || s->mNumMeshes == 0)
    return core::Error::internal("fingertipMesh(): assimp cannot read " + file + ": " + importer.GetErrorString());
  TriMesh out;
  for (unsigned mi = 0; mi < s->mNumMeshes; ++mi) {
    const aiMesh* am = s->mMeshes[mi];
    TriMesh m;
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      m.positions.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
      m.normals.emplace_back(am->mNormals[v].x, am->mNormals[v].y, am->mNormals[v].z);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      if (am->mFaces[f].mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) m.indices.push_back(am->mFaces[f].mIndices[k]);
    }
    out.append(m);
  }
  return out;
}

}  // namespace

core::Result<TriMesh> fingertipMesh(int level) {
  // Each level is read once, when first asked for, so that a picture pays only for the
  // level it draws.
  static const char* const files[kFingertipLevels] = {"fingertip.ply", "fingertip-lod1.ply", "fingertip-lod2.ply"};
  static std::once_flag read[kFingertipLevels];
  static std::optional<core::Result<TriMesh>> meshes[kFingertipLevels];
  const int l = std::clamp(level, 0, kFingertipLevels - 1);
  std::call_once(read[l], [l] { meshes[l] = readFingertip(files[l]); });
  return *meshes[l];
}

int fingertipLevel(double radiusPixels) {
  // Vertices around each level (assets/make_fingertip.py), finest first.
  constexpr int around[kFingertipLevels] = {24, 16, 10};
  const int wanted = sidesForSilhouette(radiusPixels);
  int level = 0;
  while (level + 1 < kFingertipLevels && around[level + 1] >= wanted) ++level;
  return level;
}

double fingerSize(const FingersNode& f) {
  if (f.size > 0) return f.size;
  Eigen::AlignedBox3d box;
  for (const Vector3d& p : f.tips) box.extend(p);
  const double d = box.isEmpty() ? 0.0 : box.diagonal().norm();
  return 0.022 * (d > 0 ? d : 1.0);
}

core::Result<TriMesh> fingersMesh(const FingersNode& f, double size, int level) {
  TriMesh out;
  TriMesh unit;
  if (f.shape == FingerShape::Fingertip) {
    auto tip = fingertipMesh(level);
    if (!tip) return tip.error();
    unit = tip.value();
  } else {
    unit = sphereMesh(Vector3d(0, 0, 1), 1.0, 12, 20);
  }
  for (std::size_t i = 0; i < f.tips.size(); ++i) {
    Vector3d dir = i < f.directions.size() ? f.directions[i] : Vector3d::UnitZ();
    dir = dir.norm() > 1e-12 ? dir.normalized() : Vector3d::UnitZ();
    Eigen::Affine3d xf = Eigen::Affine3d::Identity();
    xf.translate(f.tips[i]);
    xf.rotate(Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), dir));
    xf.scale(size);
    out.append(unit, xf);
  }
  return out;
}

TriMesh fixturesMesh(const FixturesNode& fx, int sides) {
  TriMesh out;
  for (const Post& p : fx.posts) out.append(cylinderMesh(p.base, p.base + Vector3d(0, 0, p.height), p.radius, sides));
  for (const Rod& r : fx.rods) out.append(cylinderMesh(r.a, r.b, r.radius, sides));
  return out;
}

}  // namespace knot::render
