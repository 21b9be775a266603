#pragma once
// Hand-made test data for the renderer: knot diagrams built from closed parametric curves
// cut open on their outer boundary, with every crossing inserted as a vertex (as in the
// paper's polygonal diagrams), and simple lifts of them. Floating point is fine here: the
// data only feeds drawing tests, never a certificate.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "core/diagram/diagram.hpp"
#include "core/codes/gauss_code.hpp"
#include "core/pipeline/pipeline.hpp"

namespace knot::test {

// Builds an alternating diagram from an open polyline: finds its self-crossings, inserts
// each as a vertex, labels crossings by first appearance, over first.
inline core::Diagram alternatingDiagram(std::vector<Eigen::Vector2d> pts, const std::string& method) {
  struct Hit {
    std::size_t seg;
    double t;
    int id;
  };
  std::vector<Hit> hits;
  int id = 0;
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    for (std::size_t j = i + 2; j + 1 < pts.size(); ++j) {
      const Eigen::Vector2d p = pts[i], r = pts[i + 1] - pts[i], q = pts[j], s = pts[j + 1] - pts[j];
      const double den = cross(r, s);
      if (std::abs(den) < 1e-14) continue;
      const double t = cross(q - p, s) / den, u = cross(q - p, r) / den;
      if (t <= 0 || t >= 1 || u <= 0 || u >= 1) continue;
      hits.push_back({i, t, id});
      hits.push_back({j, u, id});
      ++id;
    }
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.seg < b.seg || (a.seg == b.seg && a.t < b.t); });
  std::vector<Eigen::Vector2d> verts;
  std::vector<int> crossingAt;  // per pass: crossing id
  std::vector<std::size_t> passVertex;
  std::size_t h = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    verts.push_back(pts[i]);
    while (h < hits.size() && hits[h].seg == i) {
      verts.push_back((1 - hits[h].t) * pts[i] + hits[h].t * pts[i + 1]);
      passVertex.push_back(verts.size() - 1);
      crossingAt.push_back(hits[h].id);
      ++h;
    }
  }
  std::vector<int> label(static_cast<std::size_t>(id), 0);
  int next = 1;
  std::vector<core::Pass> passes;
  for (std::size_t i = 0; i < crossingAt.size(); ++i) {
    int& l = label[static_cast<std::size_t>(crossingAt[i])];
    if (l == 0) l = next++;
    passes.push_back({l, i % 2 == 0});
  }
  core::Diagram d;
  d.code = core::GaussCode::fromPasses(passes).value();
  d.vertices = verts;
  for (std::size_t v : passVertex) d.passes.push_back({v, 0.0});
  d.method = method;
  return d;
}

// Samples a closed curve at n points and cuts it open at parameter t = cut (the two ends
// lie a little apart on the outer boundary).
inline std::vector<Eigen::Vector2d> openCurve(const std::function<Eigen::Vector2d(double)>& f, int n, double cut) {
  const double pi = 3.14159265358979323846;
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) pts.push_back(f(cut + 2 * pi * (i + 0.5) / n));
  return pts;
}

// The overhand knot (1+ 2- 3+ 1- 2+ 3-): a trefoil curve cut open at its lowest lobe.
inline core::Diagram overhandDiagram(int samples = 30) {
  auto f = [](double t) { return Eigen::Vector2d(std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t)); };
  return alternatingDiagram(openCurve(f, samples, 3.14159265358979323846), "test-trefoil");
}

// The double-coin knot's shadow as an alternating 8-crossing curve: a (3, 4) Lissajous-like
// rosette is not needed; we use the closed curve of 8_18's standard picture, a 4-petal
// rose laced with a circle: r(t) = 2 + cos(4t) turned by sin terms (8 crossings).
inline core::Diagram roseDiagram(int samples = 64) {
  auto f = [](double t) {
    const double r = 2.0 + 0.9 * std::cos(3 * t);
    return Eigen::Vector2d(r * std::cos(2 * t), r * std::sin(2 * t));
  };
  return alternatingDiagram(openCurve(f, samples, 0.0), "test-rose");
}

// A lift of a diagram: over-crossing vertices raised by h, under-crossing vertices lowered
// by h/2, every other vertex at 0.
inline core::Lift simpleLift(const core::Diagram& d, double h) {
  core::Lift l;
  l.code = d.code;
  l.passes = d.passes;
  l.method = "test";
  for (const auto& v : d.vertices) l.vertices.emplace_back(v.x(), v.y(), 0.0);
  for (std::size_t i = 0; i < d.passes.size(); ++i) l.vertices[d.passes[i].segment].z() = d.code[i].over ? h : -h / 2;
  return l;
}

// A pipeline result holding a hand-made diagram and lift (the lift is also the grasp),
// for drawing through render/scene_spec.hpp.
inline core::BuildResult built(const core::Diagram& d, const core::Lift& l) {
  core::BuildResult b;
  b.knot.code.open = d.code;
  b.diagram = d;
  b.lift = b.grasp = l;
  return b;
}

}  // namespace knot::test
