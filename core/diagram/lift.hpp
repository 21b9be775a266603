#pragma once
// 3D lifts of certified diagrams (paper §3.3, Theorem 11): polygonal chains whose
// projection is the diagram and whose heights put every over pass above its under pass.

#include "core/diagram/diagram.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// Theorem 11's lift: the diagram's own vertices, z = +1 at over passes, −1 at under
// passes, 0 at degree-2 vertices. Where a pass lies inside a segment (Lemma 9's
// rerouting) and those heights would not order it, the heights of as few vertices as
// needed are changed by a small exact linear program (least total change, every over
// pass at least 1 above its under pass, |z| ≤ 8). Some straight-line diagrams have no
// such lift (e.g. a 4-segment overhand, cf. Theorem 13): then an internal error. A diagram
// of another layout than the paper's or ALIGN's (the compact and minimal layouts put most
// passes inside segments) gets its heights from the relaxation method for linear
// inequalities first, in floating point, and the exact program only if that finds none
// and `exactFallback`. Certified with
// certifyLift.
Result<Lift> liftPolygonal(const Diagram& diagram, bool exactFallback = true);

// A smooth rope lift for rendering: each segment subdivided into `samplesPerSegment`
// pieces (plus a vertex at every pass inside a segment), heights blended along arc length
// with cosines from ±1 at passes to 0 midway between them (and 0 at the string's ends).
// On a diagram certified only by rounding-size margins (a vertex within 1e-9 of the
// diameter of a segment it does not cross at, or a crossing whose strands' directions
// nearly coincide), a rounded point on those "fragile" segments can change the
// crossings; if the full subdivision fails its certificate, they get only vertices at
// their passes, then none. Its projection is the diagram's polyline; certified with
// certifyLift.
Result<Lift> liftSmooth(const Diagram& diagram, int samplesPerSegment = 8);

}  // namespace knot::core
