#pragma once
// The line of the tip drag of an aligned diagram (ALIGN, paper §5.4, Algorithm 5): a
// thin tube along the aligned stretch, reaching past both of its ends, with a ring round
// each aligned weft crossing.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/weave/align.hpp"
#include "render/scene.hpp"

namespace knot::render {

// Colour of the tip-drag line and its rings.
Color dragLineColor();

// The aligned crossings' points in the diagram plane (z = 0).
std::vector<Eigen::Vector3d> alignedCrossingPoints(const core::AlignedDiagram& aligned);

// The radius of the rings round the crossings at `centres`: `ring`, or half the distance
// to the nearest other ring less the tube (of radius `tube`), at least 2 tubes.
double dragRingRadius(const std::vector<Eigen::Vector3d>& centres, double tube, double ring);

// The two ends of the drawn line in the diagram plane: the stretch's line, reaching past
// both of its ends by 0.12 of the diagram's diameter.
std::pair<Eigen::Vector3d, Eigen::Vector3d> dragLineEnds(const core::AlignedDiagram& aligned);

// The line as a node: a tube of radius `radius` and a ring (a tube too, so it scales with
// the image) of radius `ring` (or less where crossings on the line are closer) round each
// aligned crossing; flat in the diagram plane (`flat`) or a collar round the rope in 3D.
// Heights are scaled by `zScale` (the lift's display scale) and raised by `zLift` (to lie
// on a flat diagram).
Node dragLineNode(const core::AlignedDiagram& aligned, double zScale, double zLift, double radius, double ring,
                  bool flat);

// Boxes (centre, half size, diagram units) that crossing labels keep clear of, so that
// numbers do not sit on the rings or on the line where it reaches past the string, for a
// diagram drawn with strokes of width `stroke`.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> dragLineLabelAvoid(const core::AlignedDiagram& aligned,
                                                                             double stroke);

}  // namespace knot::render
