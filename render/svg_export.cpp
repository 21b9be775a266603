#include "render/svg_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/base/markup.hpp"
#include "render/crossing_labels.hpp"
#include "render/diagram_geometry.hpp"
#include "render/image.hpp"
#include "render/text.hpp"

namespace knot::render {

namespace {

std::string hexColor(const Color& c) {
  char buf[8];
  auto ch = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", ch(c.r), ch(c.g), ch(c.b));
  return buf;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", std::abs(v) < 5e-4 ? 0.0 : v);
  return buf;
}

}  // namespace

std::string diagramSvg(const core::Diagram& diagram, const DiagramStyle& style, const SvgOptions& o) {
  const DiagramDrawing dd = drawDiagram(diagram, style);
  const double W = o.width, H = o.height;
  // Page coordinates: the diagram scaled into the page with a margin, y flipped (SVG y runs down).
  Eigen::AlignedBox2d box = dd.bounds;
  if (box.isEmpty()) box.extend(Eigen::Vector2d::Zero());
  const Eigen::Vector2d size = box.sizes().cwiseMax(1e-9);
  const double scale = std::min(W * (1 - 2 * o.margin) / size.x(), H * (1 - 2 * o.margin) / size.y());
  const Eigen::Vector2d c = box.center();
  auto X = [&](const Eigen::Vector2d& p) { return W / 2 + (p.x() - c.x()) * scale; };
  auto Y = [&](const Eigen::Vector2d& p) { return H / 2 - (p.y() - c.y()) * scale; };
  const double sw = dd.strokeWidth * scale;

  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << o.width << "\" height=\"" << o.height
    << "\" viewBox=\"0 0 " << o.width << " " << o.height << "\">\n"
    << "  <title>" << core::escapeMarkup(diagram.code.toString()) << "</title>\n"
    << "  <desc>Knot diagram drawn by knotbench (method: " << core::escapeMarkup(diagram.method)
    << "); gaps mark under-crossings.</desc>\n"
    << "  <rect width=\"100%\" height=\"100%\" fill=\"" << hexColor(o.background) << "\"/>\n";
  s << "  <g id=\"strokes\" fill=\"none\" stroke-linejoin=\"round\" stroke-width=\"" << num(sw) << "\">\n";
  for (const StrokeRun& run : dd.runs) {
    const Color base = run.exterior ? style.exteriorColor : style.strokeColor;
    if (style.gradient && !run.exterior) {
      // One short line per segment so the colour can follow the string.
      for (std::size_t i = 0; i + 1 < run.points.size(); ++i) {
        const bool capRound = (i > 0 || run.roundStart) && (i + 2 < run.points.size() || run.roundEnd);
        s << "    <line x1=\"" << num(X(run.points[i])) << "\" y1=\"" << num(Y(run.points[i])) << "\" x2=\""
          << num(X(run.points[i + 1])) << "\" y2=\"" << num(Y(run.points[i + 1])) << "\" stroke=\""
          << hexColor(mixColor(style.startColor, style.endColor, (run.along[i] + run.along[i + 1]) / 2))
          << "\" stroke-linecap=\"" << (capRound ? "round" : "butt") << "\"/>\n";
      }
      continue;
    }
    s << "    <polyline stroke=\"" << hexColor(base) << "\" stroke-linecap=\"butt\" points=\"";
    for (std::size_t i = 0; i < run.points.size(); ++i)
      s << (i ? " " : "") << num(X(run.points[i])) << "," << num(Y(run.points[i]));
    s << "\"/>\n";
    for (int end = 0; end < 2; ++end) {
      if (!(end == 0 ? run.roundStart : run.roundEnd)) continue;
      const Eigen::Vector2d& p = end == 0 ? run.points.front() : run.points.back();
      s << "    <circle cx=\"" << num(X(p)) << "\" cy=\"" << num(Y(p)) << "\" r=\"" << num(sw / 2) << "\" fill=\""
        << hexColor(base) << "\" stroke=\"none\"/>\n";
    }
  }
  s << "  </g>\n";
  if (style.endMarkers && !dd.runs.empty()) {
    s << "  <g id=\"ends\" stroke=\"none\">\n";
    for (int end = 0; end < 2; ++end) {
      const Eigen::Vector2d& p = end == 0 ? dd.start : dd.end;
      const Color col = style.gradient ? (end == 0 ? style.startColor : style.endColor) : style.strokeColor;
      s << "    <circle cx=\"" << num(X(p)) << "\" cy=\"" << num(Y(p)) << "\" r=\"" << num(sw * 1.0) << "\" fill=\""
        << hexColor(col) << "\"/>\n";
    }
    s << "  </g>\n";
  }
  if (style.highlightExterior) {
    s << "  <g id=\"exterior-crossings\" fill=\"none\" stroke=\"" << hexColor(style.exteriorColor) << "\" stroke-width=\""
      << num(std::clamp(sw * 0.4, 2.0, 0.2 * style.labelPixelSize)) << "\">\n";
    for (const CrossingMark& m : dd.crossings)
      if (m.exterior)
        s << "    <circle cx=\"" << num(X(m.point)) << "\" cy=\"" << num(Y(m.point)) << "\" r=\""
          << num(std::clamp(sw * 1.6, 6.0, 0.8 * style.labelPixelSize)) << "\"/>\n";
    s << "  </g>\n";
  }
  const double fs = style.labelPixelSize;
  s << "  <g id=\"labels\" font-family=\"" << fontFamily() << ", sans-serif\" text-anchor=\"middle\" "
    << "dominant-baseline=\"central\" paint-order=\"stroke\" stroke=\"" << hexColor(o.background)
    << "\" stroke-width=\"" << num(fs * 0.25) << "\" stroke-linejoin=\"round\">\n";
  if (style.crossingLabels) {
    // Label boxes in diagram units, as the renderer sizes them.
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> cellBoxes;
    if (style.cellLabels)
      for (const CellMark& cm : dd.cells)
        cellBoxes.push_back({cm.labelPoint, Eigen::Vector2d(0.36 * fs * 1.1 * double(cm.name.size()), 0.37 * fs * 1.1) / scale});
    const std::vector<Eigen::Vector2d> at =
        placeCrossingLabels(dd, diagram.vertices, {0.32 * fs / scale, 0.37 * fs / scale, std::max(2.0, 0.15 * fs) / scale},
                            cellBoxes);
    for (std::size_t i = 0; i < dd.crossings.size(); ++i) {
      const CrossingMark& m = dd.crossings[i];
      const double x = X(at[i]), y = Y(at[i]);
      s << "    <text class=\"crossing\" x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-size=\"" << num(fs)
        << "\" fill=\"" << hexColor(style.labelColor) << "\">" << m.label << "</text>\n";
    }
  }
  if (style.cellLabels) {
    for (const CellMark& cm : dd.cells)
      s << "    <text class=\"cell\" x=\"" << num(X(cm.labelPoint)) << "\" y=\"" << num(Y(cm.labelPoint))
        << "\" font-size=\"" << num(fs * 1.1) << "\" fill=\"#5a5f66\">" << core::escapeMarkup(cm.name) << "</text>\n";
  }
  s << "  </g>\n</svg>\n";
  return s.str();
}

core::Result<void> writeDiagramSvg(const core::Diagram& diagram, const DiagramStyle& style, const std::string& path,
                                   const SvgOptions& options) {
  return writeFileAtomic(path, diagramSvg(diagram, style, options));
}

}  // namespace knot::render
