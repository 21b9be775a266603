#include "render/diagram_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace knot::render {

using Eigen::Vector2d;

namespace {
constexpr double kPi = 3.14159265358979323846;

double cross2(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The string as a polyline parametrised by arc length.
struct StringPath {
  const std::vector<Vector2d>& v;
  std::vector<double> cum;
  explicit StringPath(const std::vector<Vector2d>& verts) : v(verts), cum(verts.size(), 0.0) {
    for (std::size_t i = 1; i < v.size(); ++i) cum[i] = cum[i - 1] + (v[i] - v[i - 1]).norm();
  }
  double length() const { return cum.empty() ? 0.0 : cum.back(); }
  Vector2d at(double s) const {
    if (v.size() == 1) return v[0];
    const auto it = std::upper_bound(cum.begin(), cum.end(), s);
    std::size_t i = it == cum.begin() ? 0 : std::size_t(it - cum.begin()) - 1;
    i = std::min(i, v.size() - 2);
    const double len = cum[i + 1] - cum[i];
    const double t = len > 0 ? std::clamp((s - cum[i]) / len, 0.0, 1.0) : 0.0;
    return (1 - t) * v[i] + t * v[i + 1];
  }
  // Points of the string from arc length a to b (both ends included).
  void extract(double a, double b, std::vector<Vector2d>& pts, std::vector<double>& s) const {
    pts.push_back(at(a));
    s.push_back(a);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (cum[i] > a + 1e-12 && cum[i] < b - 1e-12) {
        pts.push_back(v[i]);
        s.push_back(cum[i]);
      }
    }
    pts.push_back(at(b));
    s.push_back(b);
  }
};

// Arc length of a pass site.
double siteLength(const StringPath& sp, const core::PassSite& site) {
  const std::size_t i = std::min(site.segment, sp.v.size() - 1);
  if (i + 1 >= sp.v.size()) return sp.cum[i];
  return sp.cum[i] + site.t * (sp.cum[i + 1] - sp.cum[i]);
}

// Unit direction of the string at a pass site (the mean direction at a vertex).
Vector2d siteDirection(const std::vector<Vector2d>& v, const core::PassSite& site) {
  const std::size_t i = site.segment;
  Vector2d out = i + 1 < v.size() ? Vector2d(v[i + 1] - v[i]) : Vector2d(v[i] - v[i - 1]);
  if (out.norm() > 0) out.normalize();
  if (site.atVertex() && i > 0 && i + 1 < v.size()) {
    Vector2d in = v[i] - v[i - 1];
    if (in.norm() > 0) out = (out + in.normalized());
    if (out.norm() > 0) out.normalize();
  }
  return out;
}

// First direction of a polyline leaving its first point.
Vector2d leaving(const std::vector<Vector2d>& pts, bool forward) {
  const std::size_t m = pts.size();
  for (std::size_t k = 1; k < m; ++k) {
    const Vector2d d = forward ? Vector2d(pts[k] - pts[0]) : Vector2d(pts[m - 1 - k] - pts[m - 1]);
    if (d.norm() > 1e-12) return d.normalized();
  }
  return Vector2d::UnitX();
}

double signedArea(const std::vector<Vector2d>& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return a / 2;
}

double segmentDistance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

bool inside(const std::vector<Vector2d>& poly, const Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
        p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) + poly[i].x())
      in = !in;
  }
  return in;
}

// An interior point far from the boundary (grid search, refined twice).
Vector2d labelPoint(const std::vector<Vector2d>& poly) {
  Eigen::AlignedBox2d box;
  for (const auto& p : poly) box.extend(p);
  auto clearance = [&](const Vector2d& q) {
    double d = 1e300;
    for (std::size_t i = 0; i < poly.size(); ++i) d = std::min(d, segmentDistance(q, poly[i], poly[(i + 1) % poly.size()]));
    return d;
  };
  Vector2d best = box.center();
  double bestD = inside(poly, best) ? clearance(best) : -1;
  Vector2d lo = box.min(), hi = box.max();
  for (int level = 0; level < 3; ++level) {
    const int n = 24;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const Vector2d q(lo.x() + (hi.x() - lo.x()) * i / n, lo.y() + (hi.y() - lo.y()) * j / n);
        if (!inside(poly, q)) continue;
        const double d = clearance(q);
        if (d > bestD) bestD = d, best = q;
      }
    }
    const Vector2d half = (hi - lo) / 8;
    lo = best - half;
    hi = best + half;
  }
  return best;
}

std::string cellName(std::size_t i) {
  std::string s;
  ++i;
  while (i > 0) {
    s.insert(s.begin(), char('A' + (i - 1) % 26));
    i = (i - 1) / 26;
  }
  return s;
}

}  // namespace

double diagramStrokeWidth(const core::Diagram& d, const DiagramStyle& style) {
  if (style.strokeWidth > 0) return style.strokeWidth;
  Eigen::AlignedBox2d box;
  for (const auto& v : d.vertices) box.extend(v);
  const double diam = box.isEmpty() ? 1.0 : box.diagonal().norm();
  return 0.014 * (diam > 0 ? diam : 1.0);
}

DiagramDrawing drawDiagram(const core::Diagram& d, const DiagramStyle& style) {
  DiagramDrawing out;
  out.strokeWidth = diagramStrokeWidth(d, style);
  const double w = out.strokeWidth;
  if (d.vertices.size() < 2) return out;
  for (const auto& v : d.vertices) out.bounds.extend(v);
  out.start = d.vertices.front();
  out.end = d.vertices.back();
  const StringPath sp(d.vertices);
  const double L = sp.length();
  const std::size_t P = std::min(d.passes.size(), d.code.size());
  std::vector<double> s(P);
  for (std::size_t i = 0; i < P; ++i) s[i] = siteLength(sp, d.passes[i]);

  // ---- Arcs and the cells of the plane (half-edge face tracing) -----------------------
  const int k = static_cast<int>(P / 2);
  const std::size_t arcs = P + 1;
  std::vector<std::vector<Vector2d>> arcPts(arcs);
  for (std::size_t a = 0; a < arcs; ++a) {
    std::vector<double> ss;
    sp.extract(a == 0 ? 0.0 : s[a - 1], a == P ? L : s[a], arcPts[a], ss);
  }
  // Vertex of each arc end: crossing label-1, or k (start) / k+1 (end).
  auto tailOf = [&](std::size_t a) { return a == 0 ? k : d.code[a - 1].label - 1; };
  auto headOf = [&](std::size_t a) { return a == P ? k + 1 : d.code[a].label - 1; };
  const std::size_t H = 2 * arcs;  // half-edge 2a: along the string; 2a+1: against it
  std::vector<int> tail(H), head(H);
  std::vector<double> angle(H);
  for (std::size_t a = 0; a < arcs; ++a) {
    tail[2 * a] = tailOf(a), head[2 * a] = headOf(a);
    tail[2 * a + 1] = headOf(a), head[2 * a + 1] = tailOf(a);
    const Vector2d f = leaving(arcPts[a], true), b = leaving(arcPts[a], false);
    angle[2 * a] = std::atan2(f.y(), f.x());
    angle[2 * a + 1] = std::atan2(b.y(), b.x());
  }
  std::vector<std::vector<std::size_t>> outgoing(static_cast<std::size_t>(k) + 2);
  for (std::size_t h = 0; h < H; ++h) outgoing[static_cast<std::size_t>(tail[h])].push_back(h);
  for (auto& o : outgoing)
    std::sort(o.begin(), o.end(), [&](std::size_t x, std::size_t y) { return angle[x] < angle[y] || (angle[x] == angle[y] && x < y); });
  auto next = [&](std::size_t h) {
    const auto& o = outgoing[static_cast<std::size_t>(head[h])];
    const std::size_t twin = h ^ 1;
    const std::size_t i = std::size_t(std::find(o.begin(), o.end(), twin) - o.begin());
    return o[(i + o.size() - 1) % o.size()];
  };
  std::vector<int> faceOf(H, -1);
  std::vector<std::vector<Vector2d>> faces;
  for (std::size_t h0 = 0; h0 < H; ++h0) {
    if (faceOf[h0] >= 0) continue;
    std::vector<Vector2d> poly;
    std::size_t h = h0;
    for (std::size_t guard = 0; guard <= H && faceOf[h] < 0; ++guard) {
      faceOf[h] = static_cast<int>(faces.size());
      const auto& pts = arcPts[h / 2];
      if (h % 2 == 0) poly.insert(poly.end(), pts.begin(), pts.end() - 1);
      else poly.insert(poly.end(), pts.rbegin(), pts.rend() - 1);
      h = next(h);
    }
    faces.push_back(std::move(poly));
  }
  int exterior = -1;
  double minArea = 1e300;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const double a = signedArea(faces[f]);
    if (a < minArea) minArea = a, exterior = static_cast<int>(f);
  }
  // Interior cells named in the order the string first meets them (left side first).
  std::map<int, std::size_t> named;
  for (std::size_t a = 0; a < arcs; ++a) {
    for (std::size_t h : {2 * a, 2 * a + 1}) {
      const int f = faceOf[h];
      if (f == exterior || named.count(f)) continue;
      named[f] = out.cells.size();
      CellMark c;
      c.name = cellName(out.cells.size());
      c.boundary = faces[static_cast<std::size_t>(f)];
      c.area = signedArea(c.boundary);
      c.labelPoint = labelPoint(c.boundary);
      out.cells.push_back(std::move(c));
    }
  }
  std::vector<bool> extArc(arcs, false);
  for (std::size_t a = 1; a + 1 < arcs; ++a) {
    if (faceOf[2 * a] == exterior || faceOf[2 * a + 1] == exterior) {
      extArc[a] = true;
      out.exteriorArcs.push_back(static_cast<int>(a));
    }
  }
  std::vector<bool> extCrossing(static_cast<std::size_t>(k), false);
  for (std::size_t h = 0; h < H; ++h)
    if (faceOf[h] == exterior && tail[h] < k) extCrossing[static_cast<std::size_t>(tail[h])] = true;

  // ---- Crossing marks -----------------------------------------------------------------
  for (int c = 0; c < k; ++c) {
    CrossingMark m;
    m.label = c + 1;
    const std::size_t over = d.code.overPosition(c + 1);
    m.point = sp.at(s[over]);
    m.exterior = extCrossing[static_cast<std::size_t>(c)];
    std::vector<double> angs;
    for (std::size_t h : outgoing[static_cast<std::size_t>(c)]) angs.push_back(angle[h]);
    if (!angs.empty()) {
      double bestGap = -1, bestMid = kPi / 2;
      for (std::size_t i = 0; i < angs.size(); ++i) {
        const double a0 = angs[i], a1 = i + 1 < angs.size() ? angs[i + 1] : angs[0] + 2 * kPi;
        if (a1 - a0 > bestGap + 1e-9) bestGap = a1 - a0, bestMid = (a0 + a1) / 2;
      }
      m.labelDirection = Vector2d(std::cos(bestMid), std::sin(bestMid));
    }
    out.crossings.push_back(m);
  }

  // ---- Gaps at under passes, visible runs ---------------------------------------------
  struct Gap {
    double a, b;
  };
  std::vector<Gap> gaps;
  for (std::size_t i = 0; i < P; ++i) {
    if (d.code[i].over) continue;
    const std::size_t other = d.code.overPosition(d.code[i].label);
    const Vector2d du = siteDirection(d.vertices, d.passes[i]);
    const Vector2d dov = siteDirection(d.vertices, d.passes[other]);
    const double sinA = std::max(0.3, std::abs(cross2(du, dov)));
    const double half = (0.5 + style.gapMargin) * w / sinA;
    const double before = i == 0 ? s[i] : s[i] - s[i - 1];
    const double after = i + 1 == P ? L - s[i] : s[i + 1] - s[i];
    gaps.push_back({s[i] - std::min(half, 0.45 * before), s[i] + std::min(half, 0.45 * after)});
  }
  std::sort(gaps.begin(), gaps.end(), [](const Gap& x, const Gap& y) { return x.a < y.a; });
  // Runs end at gap ends (butt caps) and are split at over passes (round caps), where the
  // string changes arc.
  std::vector<std::pair<double, double>> visible;
  double cur = 0;
  for (const Gap& g : gaps) {
    if (g.a > cur) visible.push_back({cur, g.a});
    cur = std::max(cur, g.b);
  }
  if (cur < L) visible.push_back({cur, L});
  for (const auto& [a0, b0] : visible) {
    std::vector<double> splits{a0};
    for (std::size_t i = 0; i < P; ++i)
      if (d.code[i].over && s[i] > a0 + 1e-12 && s[i] < b0 - 1e-12) splits.push_back(s[i]);
    splits.push_back(b0);
    for (std::size_t j = 0; j + 1 < splits.size(); ++j) {
      const double a = splits[j], b = splits[j + 1];
      if (b - a < 1e-12) continue;
      StrokeRun run;
      std::vector<double> ss;
      sp.extract(a, b, run.points, ss);
      for (double x : ss) run.along.push_back(L > 0 ? x / L : 0.0);
      const double mid = (a + b) / 2;
      run.arc = static_cast<int>(std::count_if(s.begin(), s.end(), [&](double x) { return x < mid; }));
      run.exterior = style.highlightExterior && run.arc > 0 && std::size_t(run.arc) < arcs && extArc[std::size_t(run.arc)];
      const bool atGapStart = std::any_of(gaps.begin(), gaps.end(), [&](const Gap& g) { return std::abs(g.b - a) < 1e-12; });
      const bool atGapEnd = std::any_of(gaps.begin(), gaps.end(), [&](const Gap& g) { return std::abs(g.a - b) < 1e-12; });
      run.roundStart = !atGapStart;
      run.roundEnd = !atGapEnd;
      out.runs.push_back(std::move(run));
    }
  }
  return out;
}

TriMesh discMesh(const Vector2d& c, double r, const Color& color, int segments) {
  TriMesh m;
  m.positions.emplace_back(float(c.x()), float(c.y()), 0.0f);
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * kPi * i / segments;
    m.positions.emplace_back(float(c.x() + r * std::cos(a)), float(c.y() + r * std::sin(a)), 0.0f);
  }
  m.normals.assign(m.positions.size(), Eigen::Vector3f::UnitZ());
  m.colors.assign(m.positions.size(), color);
  for (std::uint32_t i = 0; i < std::uint32_t(segments); ++i)
    m.indices.insert(m.indices.end(), {0u, 1 + i, 1 + (i + 1) % std::uint32_t(segments)});
  return m;
}

TriMesh strokeMesh(const StrokeRun& run, double width, const Color& color, bool gradient, const Color& start,
                   const Color& end) {
  TriMesh m;
  const double h = width / 2;
  auto col = [&](std::size_t i) { return gradient ? mixColor(start, end, run.along[i]) : color; };
  for (std::size_t i = 0; i + 1 < run.points.size(); ++i) {
    const Vector2d p0 = run.points[i], p1 = run.points[i + 1];
    Vector2d dir = p1 - p0;
    if (dir.norm() < 1e-15) continue;
    dir.normalize();
    const Vector2d n(-dir.y() * h, dir.x() * h);
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const Vector2d& q : {Vector2d(p0 - n), Vector2d(p1 - n), Vector2d(p1 + n), Vector2d(p0 + n)})
      m.positions.emplace_back(float(q.x()), float(q.y()), 0.0f);
    const Color c0 = col(i), c1 = col(i + 1);
    m.colors.insert(m.colors.end(), {c0, c1, c1, c0});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  m.normals.assign(m.positions.size(), Eigen::Vector3f::UnitZ());
  const int seg = 20;
  for (std::size_t i = 0; i < run.points.size(); ++i) {
    const bool first = i == 0, last = i + 1 == run.points.size();
    if ((first && !run.roundStart) || (last && !run.roundEnd)) continue;
    m.append(discMesh(run.points[i], h, col(i), seg));
  }
  return m;
}

}  // namespace knot::render
