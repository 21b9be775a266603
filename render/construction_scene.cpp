#include "render/construction_scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace knot::render {

using Eigen::Vector2d;
using Eigen::Vector3d;

bool parseConstructionStep(const std::string& name, ConstructionStep& step) {
  if (name == "exterior") step = ConstructionStep::Exterior;
  else if (name == "interior") step = ConstructionStep::Interior;
  else if (name == "final") step = ConstructionStep::Final;
  else return false;
  return true;
}

namespace {

// Stroke width of the figures, in the construction's units (the unit circle).
constexpr double kStroke = 0.018;

// A plain polyline drawn as diagram strokes: no code, so no gaps and no labels.
Node polylineNode(const std::string& name, std::vector<Vector2d> pts, double width, Color colour) {
  core::Diagram d;
  d.vertices = std::move(pts);
  d.method = "figure";
  DiagramStyle st;
  st.strokeWidth = width;
  st.strokeColor = colour;
  st.crossingLabels = false;
  st.endMarkers = false;
  return makeNode(name, DiagramNode{d, st});
}

std::vector<Vector2d> circle(double r) {
  std::vector<Vector2d> pts;
  const int n = 180;
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * M_PI * i / n;
    pts.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return pts;
}

// A crossing number beside `p`, pushed along `away` (off the strokes that meet there).
void addLabel(LabelsNode& labels, const Vector2d& p, const Vector2d& away, const std::string& text,
              const DiagramStyle& st) {
  Label l;
  l.position = Vector3d(p.x(), p.y(), 0);
  l.text = text;
  l.pixelSize = st.labelPixelSize;
  l.color = st.labelColor;
  const double n = away.norm();
  l.offsetDirection = n > 1e-9 ? Vector3d(away.x() / n, away.y() / n, 0) : Vector3d(0, 1, 0);
  l.offsetPixels = st.labelPixelSize * 0.9f + 4;
  labels.labels.push_back(l);
}

// The bisector of the widest angular gap between `angles` (radians); `fallback` if none.
Vector2d widestGapDirection(std::vector<double> angles, const Vector2d& fallback) {
  if (angles.empty()) return fallback;
  std::sort(angles.begin(), angles.end());
  double best = -1, at = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double a = angles[i];
    const double b = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2 * M_PI;
    if (b - a > best) {
      best = b - a;
      at = (a + b) / 2;
    }
  }
  return {std::cos(at), std::sin(at)};
}

}  // namespace

Scene constructionScene(const core::PaperLayoutTrace& trace, const core::GaussCode& code,
                                ConstructionStep step, const DiagramStyle& style) {
  Scene s;
  s.root.name = "construction";
  const Color faint = Color::hex(0xc3c8cf);
  const Color accent = style.exteriorColor;
  // The circles the crossings are placed on: radius 1 (Algorithm 2), 1/2, 1/4, ... (Algorithm 3).
  s.root.add(polylineNode("circle-1", circle(1.0), kStroke * 0.35, faint));
  // An invisible ring just outside, so that framing the scene leaves room for the labels.
  s.root.add(polylineNode("frame", circle(1.18), kStroke * 0.35, Color{1, 1, 1, 0}));
  const std::size_t rings = step == ConstructionStep::Exterior ? 0 : trace.rings.size();
  for (std::size_t i = 0; i < rings; ++i)
    s.root.add(polylineNode("circle-" + std::to_string(i + 2), circle(std::ldexp(1.0, -int(i) - 1)), kStroke * 0.35, faint));

  std::map<int, Vector2d> at;
  for (const core::PaperPlacement& p : trace.exterior) at[p.label] = p.point;
  MarkersNode exteriorMarks, ringMarks;
  exteriorMarks.color = style.strokeColor;
  exteriorMarks.pixelRadius = 6;
  ringMarks.color = accent;
  ringMarks.pixelRadius = 6;
  LabelsNode labels;

  if (step == ConstructionStep::Final) {
    // Fig. 6: every pass at its crossing's placement, with the code's over/under gaps.
    core::Diagram d;
    d.code = code;
    d.vertices = trace.straightVertices;
    for (std::size_t i = 0; i < trace.straightVertices.size() && i < code.size(); ++i) d.passes.push_back({i, 0.0});
    d.method = "paper (before Lemma 9)";
    DiagramStyle st = style;
    if (st.strokeWidth <= 0) st.strokeWidth = kStroke;
    s.root.add(makeNode("diagram", DiagramNode{d, st}));
    return s;
  }

  // Fig. 3: the exterior knot paths join exterior crossings adjacent in the code.
  for (const core::PaperKnotPath& kp : trace.exteriorPaths) {
    auto a = at.find(kp.from.label), b = at.find(kp.to.label);
    if (a == at.end() || b == at.end()) continue;
    s.root.add(polylineNode("exterior-path", {a->second, b->second}, kStroke, style.strokeColor));
  }
  for (const auto& [label, p] : at) {
    exteriorMarks.points.emplace_back(p.x(), p.y(), 0);
    addLabel(labels, p, p, std::to_string(label), style);  // outwards from the centre o
  }
  // Fig. 5: each crossing of V_i on its circle, joined to the crossings it connects to.
  if (step == ConstructionStep::Interior) {
    std::map<int, Vector2d> placed = at;
    for (const auto& ring : trace.rings) {
      for (const core::PaperPlacement& v : ring) placed[v.label] = v.point;
      for (const core::PaperPlacement& v : ring) {
        for (int a : v.anchors) {
          auto it = placed.find(a);
          if (it != placed.end()) s.root.add(polylineNode("ring-path", {v.point, it->second}, kStroke, accent));
        }
        ringMarks.points.emplace_back(v.point.x(), v.point.y(), 0);
        // In the widest wedge between the strokes that meet at v, so the number stays clear.
        std::vector<double> angles;
        for (int a : v.anchors)
          if (auto it = placed.find(a); it != placed.end()) {
            const Vector2d d = it->second - v.point;
            angles.push_back(std::atan2(d.y(), d.x()));
          }
        addLabel(labels, v.point, widestGapDirection(angles, v.point), std::to_string(v.label), style);
      }
    }
  }
  MarkersNode origin;
  origin.points.emplace_back(0, 0, 0);
  origin.pixelRadius = 3;
  origin.color = faint;
  s.root.add(makeNode("origin", origin));
  s.root.add(makeNode("exterior-crossings", exteriorMarks));
  if (!ringMarks.points.empty()) s.root.add(makeNode("ring-crossings", ringMarks));
  s.root.add(makeNode("labels", labels));
  return s;
}

}  // namespace knot::render
