#pragma once
// The exact certificate (paper §3): a diagram or lift is accepted only if exact
// arithmetic (CGAL) shows that it realises its Gauss code.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/diagram/diagram.hpp"
#include "core/codes/gauss_code.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// Certifies a planar polyline as a diagram of `code` and returns it with its pass sites
// and quality figures filled in and certified = true. The check passes only if the
// polyline's self-intersections are exactly the code's crossings, in order along the
// string; there are no other intersections and no overlapping segments; every crossing
// is transversal (a crossing at a shared vertex counts only if the strands really cross
// there). On failure: Error::internal("certificate: <what and where>").
Result<Diagram> certifyDiagram(const GaussCode& code, std::vector<Eigen::Vector2d> vertices,
                               std::string method);

// Certifies a 3D chain as a lift of `diagram`: its projection to z = 0 is the diagram's
// polyline — the same vertices in the same order, or a subdivision of it (extra vertices
// on the diagram's segments, to rounding) — and that projection is itself certified
// exactly as a diagram of the code; at every crossing the over pass is strictly above
// the under pass (heights interpolated exactly along segments), which with the certified
// projection makes the chain simple. Returns it with passes located on its own segments
// and certified = true. On failure: Error::internal("certificate: …").
Result<Lift> certifyLift(const Diagram& diagram, std::vector<Eigen::Vector3d> vertices, std::string method);

// The sign of every crossing of a certified lift, read exactly from its projection: +1
// (positive, right-handed) where the over-strand's outgoing ray lies counter-clockwise
// between the under-strand's incoming and outgoing rays, else -1; signs[label-1] for the
// labels of lift.code. Error::internal if the projection is no certified diagram of it.
Result<std::vector<int>> crossingSigns(const Lift& lift);

}  // namespace knot::core
