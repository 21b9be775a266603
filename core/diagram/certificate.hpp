#pragma once
// The exact certificate (paper §3): a diagram or lift is accepted only if exact
// arithmetic (CGAL) shows that it realises its Gauss code.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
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

// The exact certificate kept up to date while vertices are deleted from a certified
// diagram one at a time (ALIGN's deletion of bends towards Lemma 18). A trial runs the
// certificate's own tests (the same segment meetings, the same checks of folds, triple
// points and transversality, the code matched in string order) on what the deletion
// changes: the new segment, the contacts of the two it replaces, and the neighbours of
// its ends; where the order of the passes along the string would shift, or the drawing's
// diameter could grow, it certifies the whole polyline instead. Vertices are named by
// their index in the diagram given at construction. Near-linear over a whole sequence of
// trials where certifying each candidate would be quadratic.
class VertexDeletion {
 public:
  // A pass whose site the deletion changes.
  struct MovedPass {
    std::size_t index = 0;     // into the code
    std::size_t vertex = 0;    // at this vertex (t == 0), or inside the segment starting at it
    double t = 0;              // as PassSite::t
    Eigen::Vector2d point;     // as Diagram::passPoint
  };
  struct Trial {
    bool certified = false;    // certifyDiagram accepts the polyline without the vertex
    // Set when the whole polyline was certified (the local tests could not decide): the
    // diagram certifyDiagram returns. Otherwise the figures below describe the change.
    std::optional<Diagram> whole;
    std::vector<MovedPass> moved;
    double minCrossingAngleDeg = 90;  // over the crossings whose strands change
    // Over the vertex–segment pairs that are new or newly counted (as DiagramQuality's
    // minClearance, before division by the diameter), among those closer than the
    // `clearanceBound` given times the diameter; infinity if none is. Every other pair
    // keeps its distance, and the diameter does not grow.
    double minDistance = std::numeric_limits<double>::infinity();
    double diameter = 0;
  };

  explicit VertexDeletion(const Diagram& d);
  ~VertexDeletion();
  VertexDeletion(const VertexDeletion&) = delete;
  VertexDeletion& operator=(const VertexDeletion&) = delete;

  // Tries deleting vertex `v` (present, neither end of the string). Nothing changes until
  // commit().
  Trial tryDelete(std::size_t v, double clearanceBound);
  // Applies the last trial, which must have been certified.
  void commit();
  // The vertex before v on the current polyline.
  std::size_t before(std::size_t v) const;
  std::size_t first() const;
  std::size_t last() const;
  // The current polyline, and the index in it of present vertex v.
  std::vector<Eigen::Vector2d> vertices() const;
  std::size_t indexOf(std::size_t v) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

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
