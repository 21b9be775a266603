#pragma once
// Where the crossing numbers of a printed diagram go: beside their crossing, clear of
// every stroke, end marker and other label, so that no number sits on the string.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "render/diagram_geometry.hpp"

namespace knot::render {

// The size of a label's box in diagram units (the renderer and the SVG writer convert
// from pixels or page units).
struct LabelBoxSize {
  double digitHalfWidth = 0;  // half the advance of one digit
  double halfHeight = 0;      // half the height of a digit
  double margin = 0;          // free space wanted between a label and anything else
};

// The centre of each crossing's label, in the order of drawing.crossings (diagram units).
// Candidates lie around the crossing at growing distances; the nearest one whose box keeps
// `margin` from every stroke of `polyline` (the whole string, gaps included, drawn
// drawing.strokeWidth wide), the end markers, the labels placed before it and `avoid`
// boxes (e.g. cell letters, given by centre and half size) wins, ties going to the widest
// free angle; a candidate must also be nearer its own crossing than any other and, given
// `inFrame` (box centre and half size), lie in the image. If no candidate is clear, the
// one with the most room among those clear of the other labels is used (a number over a
// stroke stays readable, two numbers on each other do not), looking twice as far out if
// need be; if none is clear of them, the nearest one that is, even nearer another crossing
// (two crossings closer than their numbers); else the one with the most room.
using LabelFrameTest = std::function<bool(const Eigen::Vector2d& centre, const Eigen::Vector2d& half)>;
std::vector<Eigen::Vector2d> placeCrossingLabels(
    const DiagramDrawing& drawing, const std::vector<Eigen::Vector2d>& polyline, const LabelBoxSize& size,
    const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& avoid = {}, const LabelFrameTest& inFrame = {});

}  // namespace knot::render
