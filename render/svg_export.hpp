#pragma once
// SVG export of a knot diagram, with gaps at under-crossings and labels, for teaching
// documents. Uses the same stroke geometry as the GL renderer.

#include <string>

#include "core/diagram/diagram.hpp"
#include "core/base/result.hpp"
#include "render/scene.hpp"

namespace knot::render {

// Page settings of the SVG.
struct SvgOptions {
  int width = 800;    // in px (the viewBox is the diagram's, scaled to fit)
  int height = 800;
  Color background = Color::hex(0xffffff);
  double margin = 0.08;  // share of the page left free around the diagram
};

// The diagram as a standalone SVG document (UTF-8 XML).
std::string diagramSvg(const core::Diagram& diagram, const DiagramStyle& style, const SvgOptions& options = {});

// Writes diagramSvg(...) to `path` atomically.
core::Result<void> writeDiagramSvg(const core::Diagram& diagram, const DiagramStyle& style,
                                   const std::string& path, const SvgOptions& options = {});

}  // namespace knot::render
