// The exact certificate (paper §3): whether segments meet, where, and in what order along
// the string is decided with CGAL's exact predicates and exact rational parameters.
#include "core/diagram/certificate.hpp"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

namespace knot::core {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Rational = CGAL::Exact_rational;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;

constexpr double kPi = 3.14159265358979323846;

// A place on the polyline: vertex `seg` when t == 0, else the inside of segment `seg`
// at parameter t in (0, 1). Ordered along the string.
struct Visit {
  std::size_t seg = 0;
  Rational t = 0;
  bool atVertex() const { return CGAL::is_zero(t); }
  bool operator<(const Visit& o) const { return seg != o.seg ? seg < o.seg : t < o.t; }
  bool operator==(const Visit& o) const { return seg == o.seg && t == o.t; }
};

// The self-intersections of a polyline: its crossing visits in string order, and for
// each the index of the other visit of the same crossing point.
struct PolylineCrossings {
  std::vector<Visit> visits;
  std::vector<std::size_t> partner;
};

std::string str(std::size_t i) { return std::to_string(i); }

std::string describeVisit(const Visit& v) {
  if (v.atVertex()) return "vertex " + str(v.seg);
  std::ostringstream os;
  os << "segment " << v.seg << " at t≈" << CGAL::to_double(v.t);
  return os.str();
}

Error fail(const std::string& what) { return Error::internal("certificate: " + what); }

// Exact parameter along p0p1 of its intersection with the (non-parallel) line q0q1.
Rational paramOn(const Point& p0, const Point& p1, const Point& q0, const Point& q1) {
  const Rational px(p0.x()), py(p0.y());
  const Rational dx = Rational(p1.x()) - px, dy = Rational(p1.y()) - py;
  const Rational ex = Rational(q1.x()) - Rational(q0.x()), ey = Rational(q1.y()) - Rational(q0.y());
  const Rational wx = Rational(q0.x()) - px, wy = Rational(q0.y()) - py;
  return (wx * ey - wy * ex) / (dx * ey - dy * ex);
}

// True if ray x (from c) lies strictly inside the counter-clockwise sector from ray a
// to ray b (both from c, a ≠ b). Exact orientation tests only.
bool strictlyInSector(const Point& c, const Point& a, const Point& b, const Point& x) {
  const CGAL::Orientation ab = CGAL::orientation(c, a, b);
  if (ab == CGAL::LEFT_TURN) {
    return CGAL::orientation(c, a, x) == CGAL::LEFT_TURN && CGAL::orientation(c, x, b) == CGAL::LEFT_TURN;
  }
  if (ab == CGAL::RIGHT_TURN) {
    const bool inClosedComplement =
        CGAL::orientation(c, b, x) != CGAL::RIGHT_TURN && CGAL::orientation(c, x, a) != CGAL::RIGHT_TURN;
    // The closed complement is the sector from b to a (< 180°); x opposite to a or b
    // satisfies one test with equality but fails the other, so it is correctly inside.
    return !inClosedComplement;
  }
  // a and b opposite (a == b direction is excluded by the fold-back check): half-plane.
  return CGAL::orientation(c, a, x) == CGAL::LEFT_TURN;
}

// True if the strand a–c–b and the strand x–c–y cross at c: x and y lie strictly in the
// two different open sectors bounded by the rays ca and cb.
bool strandsInterleave(const Point& c, const Point& a, const Point& b, const Point& x, const Point& y) {
  return (strictlyInSector(c, a, b, x) && strictlyInSector(c, b, a, y)) ||
         (strictlyInSector(c, b, a, x) && strictlyInSector(c, a, b, y));
}

// Finds and checks every self-intersection of the polyline. Accepts only transversal
// crossings of exactly two strands; rejects overlaps, touchings and string ends lying on
// the string. Candidate pairs come from box intersection, so the work is near-linear in
// the number of segments plus the number of candidate pairs.
Result<PolylineCrossings> findCrossings(const std::vector<Point>& v) {
  const std::size_t n = v.size();
  if (n < 2) return fail("a polyline needs at least two vertices, got " + str(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i].x()) || !std::isfinite(v[i].y())) return fail("vertex " + str(i) + " is not finite");
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (v[i] == v[i + 1]) return fail("segment " + str(i) + " has zero length");
  }
  // Adjacent segments share their common vertex; they overlap only if the string folds back.
  for (std::size_t i = 0; i + 2 < n; ++i) {
    if (CGAL::orientation(v[i], v[i + 1], v[i + 2]) == CGAL::COLLINEAR &&
        CGAL::angle(v[i], v[i + 1], v[i + 2]) == CGAL::ACUTE) {
      return fail("segments " + str(i) + " and " + str(i + 1) + " overlap (the string folds back at vertex " +
                  str(i + 1) + ")");
    }
  }

  std::vector<Box> boxes;
  boxes.reserve(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) boxes.emplace_back(v[i].bbox() + v[i + 1].bbox(), i);
  std::vector<std::pair<std::size_t, std::size_t>> candidates;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    std::size_t i = a.info(), j = b.info();
    if (i > j) std::swap(i, j);
    if (j >= i + 2) candidates.emplace_back(i, j);
  });
  std::sort(candidates.begin(), candidates.end());

  // Every contact between two non-adjacent segments, as a pair of visits.
  std::map<Visit, std::vector<Visit>> contacts;
  auto addContact = [&](const Visit& a, const Visit& b) {
    auto& pa = contacts[a];
    if (std::find(pa.begin(), pa.end(), b) == pa.end()) pa.push_back(b);
    auto& pb = contacts[b];
    if (std::find(pb.begin(), pb.end(), a) == pb.end()) pb.push_back(a);
  };
  for (const auto& [i, j] : candidates) {
    const Point &p0 = v[i], &p1 = v[i + 1], &q0 = v[j], &q1 = v[j + 1];
    const CGAL::Orientation o1 = CGAL::orientation(p0, p1, q0), o2 = CGAL::orientation(p0, p1, q1);
    if (o1 == CGAL::COLLINEAR && o2 == CGAL::COLLINEAR) {
      // Collinear: they may meet in a single shared endpoint, pointing apart, or overlap.
      std::optional<std::pair<std::size_t, std::size_t>> shared;
      for (std::size_t a : {i, i + 1}) {
        for (std::size_t b : {j, j + 1}) {
          if (v[a] == v[b]) shared = std::make_pair(a, b);
        }
      }
      if (shared) {
        const std::size_t a = shared->first, b = shared->second;
        const Point& pa = v[a == i ? i + 1 : i];
        const Point& qb = v[b == j ? j + 1 : j];
        if (CGAL::angle(pa, v[a], qb) != CGAL::OBTUSE) {
          return fail("segments " + str(i) + " and " + str(j) + " overlap");
        }
        addContact(Visit{a, 0}, Visit{b, 0});
        continue;
      }
      if (CGAL::do_intersect(Kernel::Segment_2(p0, p1), Kernel::Segment_2(q0, q1))) {
        return fail("segments " + str(i) + " and " + str(j) + " overlap");
      }
      continue;
    }
    const CGAL::Orientation o3 = CGAL::orientation(q0, q1, p0), o4 = CGAL::orientation(q0, q1, p1);
    if (o1 == o2 || o3 == o4) continue;  // both ends strictly on one side: no contact
    // The segments meet in exactly one point; an endpoint on the other's line is that point.
    Visit a, b;
    if (o3 == CGAL::COLLINEAR) a = Visit{i, 0};
    else if (o4 == CGAL::COLLINEAR) a = Visit{i + 1, 0};
    else a = Visit{i, paramOn(p0, p1, q0, q1)};
    if (o1 == CGAL::COLLINEAR) b = Visit{j, 0};
    else if (o2 == CGAL::COLLINEAR) b = Visit{j + 1, 0};
    else b = Visit{j, paramOn(q0, q1, p0, p1)};
    addContact(a, b);
  }

  PolylineCrossings out;
  out.visits.reserve(contacts.size());
  for (const auto& c : contacts) {
    if (c.second.size() > 1) {
      std::string who = describeVisit(c.first);
      for (const Visit& w : c.second) who += ", " + describeVisit(w);
      return fail("three or more strands meet at one point (" + who + ")");
    }
    out.visits.push_back(c.first);
  }
  out.partner.resize(out.visits.size());
  for (std::size_t k = 0; k < out.visits.size(); ++k) {
    const Visit& other = contacts[out.visits[k]].front();
    out.partner[k] = static_cast<std::size_t>(
        std::lower_bound(out.visits.begin(), out.visits.end(), other) - out.visits.begin());
  }

  // Transversality of each contact (checked once per pair, from its first visit).
  for (std::size_t k = 0; k < out.visits.size(); ++k) {
    const std::size_t l = out.partner[k];
    if (l < k) continue;
    const Visit &a = out.visits[k], &b = out.visits[l];
    for (const Visit* e : {&a, &b}) {
      if (e->atVertex() && (e->seg == 0 || e->seg == n - 1)) {
        const Visit& o = e == &a ? b : a;
        return fail("the end of the string (vertex " + str(e->seg) + ") lies on the string (" + describeVisit(o) +
                    ")");
      }
    }
    if (a.atVertex() && b.atVertex()) {
      const std::size_t m = a.seg, w = b.seg;
      if (!strandsInterleave(v[m], v[m - 1], v[m + 1], v[w - 1], v[w + 1])) {
        return fail("vertices " + str(m) + " and " + str(w) +
                    " coincide but the strands do not cross there (not transversal)");
      }
    } else if (a.atVertex() || b.atVertex()) {
      const Visit& vert = a.atVertex() ? a : b;
      const Visit& in = a.atVertex() ? b : a;
      const std::size_t m = vert.seg, s = in.seg;
      const CGAL::Orientation before = CGAL::orientation(v[s], v[s + 1], v[m - 1]);
      const CGAL::Orientation after = CGAL::orientation(v[s], v[s + 1], v[m + 1]);
      if (before == CGAL::COLLINEAR || after == CGAL::COLLINEAR || before == after) {
        return fail("vertex " + str(m) + " touches segment " + str(s) + " without crossing it (not transversal)");
      }
    }
    // Two segment insides meeting in one point, not collinear: a proper crossing.
  }
  return out;
}

std::vector<Point> toPoints(const std::vector<Eigen::Vector2d>& v) {
  std::vector<Point> p;
  p.reserve(v.size());
  for (const auto& x : v) p.emplace_back(x.x(), x.y());
  return p;
}

// Passes are numbered from 1 as in the rest of knotbench; vertices and segments from 0,
// as indices into the polyline.
std::string describePass(const GaussCode& code, std::size_t i) {
  return "pass " + str(i + 1) + " (" + formatPass(code[i], Notation::Paper) + ")";
}

// Checks that the crossings, in string order, are the code's passes: as many, and each
// crossing's two visits are the two passes of one label.
Result<void> matchCode(const GaussCode& code, const PolylineCrossings& c) {
  if (c.visits.size() != code.size()) {
    std::string where;
    if (c.visits.size() > code.size()) {
      // Name the first crossing the code has no room for.
      for (std::size_t k = 0; k < c.visits.size(); ++k) {
        if (k >= code.size() || c.partner[k] >= code.size() ||
            code[k].label != code[c.partner[k]].label) {
          where = "; first unmatched: " + describeVisit(c.visits[k]) + " meets " +
                  describeVisit(c.visits[c.partner[k]]);
          break;
        }
      }
    }
    return fail("the polyline has " + str(c.visits.size() / 2) + " crossings (" + str(c.visits.size()) +
                " passes), the code has " + str(code.size() / 2) + " (" + str(code.size()) + " passes)" + where);
  }
  for (std::size_t k = 0; k < c.visits.size(); ++k) {
    const std::size_t l = c.partner[k];
    if (code[k].label != code[l].label) {
      const auto pos = code.positionsOf(code[k].label);
      const std::size_t expected = pos[0] == k ? pos[1] : pos[0];
      return fail(describePass(code, k) + " at " + describeVisit(c.visits[k]) + " crosses " + describePass(code, l) +
                  " at " + describeVisit(c.visits[l]) + ", but the code pairs it with " +
                  describePass(code, expected));
    }
  }
  return success();
}

double toSiteParam(const Rational& t) {
  if (CGAL::is_zero(t)) return 0.0;
  double d = CGAL::to_double(t);
  if (d <= 0.0) d = std::nextafter(0.0, 1.0);
  if (d >= 1.0) d = std::nextafter(1.0, 0.0);
  return d;
}

// The rays (directions away from the point) of the strand at a visit.
std::vector<Eigen::Vector2d> strandRays(const std::vector<Eigen::Vector2d>& v, const Visit& x) {
  if (x.atVertex()) return {v[x.seg - 1] - v[x.seg], v[x.seg + 1] - v[x.seg]};
  const Eigen::Vector2d d = v[x.seg + 1] - v[x.seg];
  return {d, -d};
}

double angleDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)) * 180.0 / kPi;
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  double t = len2 > 0 ? (p - a).dot(d) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

// Quality figures (floating point, for reporting only).
DiagramQuality measureQuality(const std::vector<Eigen::Vector2d>& v, const PolylineCrossings& c) {
  DiagramQuality q;
  q.segments = v.size() - 1;
  double minAngle = 90.0;
  for (std::size_t k = 0; k < c.visits.size(); ++k) {
    const std::size_t l = c.partner[k];
    if (l < k) continue;
    for (const auto& a : strandRays(v, c.visits[k])) {
      for (const auto& b : strandRays(v, c.visits[l])) minAngle = std::min(minAngle, angleDeg(a, b));
    }
  }
  q.minCrossingAngleDeg = c.visits.empty() ? 90.0 : minAngle;
  // A strand that turns at its crossing reads as two strands meeting at a corner.
  for (const Visit& x : c.visits) {
    if (!x.atVertex()) continue;
    const Eigen::Vector2d in = v[x.seg] - v[x.seg - 1], out = v[x.seg + 1] - v[x.seg];
    q.maxStrandTurnDeg = std::max(q.maxStrandTurnDeg, angleDeg(in, out));
  }

  // Diameter: the largest distance between convex-hull vertices.
  std::vector<Kernel::Point_2> pts = toPoints(v), hull;
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  double diameter = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    for (std::size_t j = i + 1; j < hull.size(); ++j) {
      diameter = std::max(diameter, std::sqrt(CGAL::to_double(CGAL::squared_distance(hull[i], hull[j]))));
    }
  }
  if (v.size() < 3 || diameter <= 0) {
    q.minClearance = 1.0;
    return q;
  }

  // Segments a vertex is allowed to touch: its own two, and the other strand's at a
  // crossing placed at that vertex.
  std::map<std::size_t, std::vector<std::size_t>> crossingSegments;
  for (std::size_t k = 0; k < c.visits.size(); ++k) {
    if (!c.visits[k].atVertex()) continue;
    const Visit& o = c.visits[c.partner[k]];
    auto& s = crossingSegments[c.visits[k].seg];
    if (o.atVertex()) {
      s.push_back(o.seg - 1);
      s.push_back(o.seg);
    } else {
      s.push_back(o.seg);
    }
  }
  auto excluded = [&](std::size_t vert, std::size_t seg) {
    if (seg == vert || seg + 1 == vert) return true;
    auto it = crossingSegments.find(vert);
    return it != crossingSegments.end() && std::find(it->second.begin(), it->second.end(), seg) != it->second.end();
  };

  // Vertex–segment pairs closer than r have overlapping boxes once vertices are grown by
  // r; grow r until some allowed pair lies within it, then that pair's distance is the minimum.
  using VBox = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<VBox> segBoxes;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    segBoxes.emplace_back(CGAL::Bbox_2(std::min(v[i].x(), v[i + 1].x()), std::min(v[i].y(), v[i + 1].y()),
                                       std::max(v[i].x(), v[i + 1].x()), std::max(v[i].y(), v[i + 1].y())),
                          i);
  }
  // Start near the spacing of n points on a curve of that size: few candidates, and
  // usually a hit within a couple of rounds.
  double r = diameter / static_cast<double>(v.size());
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    std::vector<VBox> vertBoxes;
    for (std::size_t i = 0; i < v.size(); ++i) {
      vertBoxes.emplace_back(CGAL::Bbox_2(v[i].x() - r, v[i].y() - r, v[i].x() + r, v[i].y() + r), i);
    }
    CGAL::box_intersection_d(vertBoxes.begin(), vertBoxes.end(), segBoxes.begin(), segBoxes.end(),
                             [&](const VBox& vb, const VBox& sb) {
                               if (excluded(vb.info(), sb.info())) return;
                               best = std::min(best, pointSegmentDistance(v[vb.info()], v[sb.info()],
                                                                          v[sb.info() + 1]));
                             });
    if (best <= r || r > 2 * diameter) break;
    r *= 4;
  }
  q.minClearance = std::isfinite(best) ? best / diameter : 1.0;
  return q;
}

std::vector<PassSite> toSites(const PolylineCrossings& c) {
  std::vector<PassSite> sites;
  sites.reserve(c.visits.size());
  for (const Visit& x : c.visits) sites.push_back(PassSite{x.seg, toSiteParam(x.t)});
  return sites;
}

}  // namespace

Result<Diagram> certifyDiagram(const GaussCode& code, std::vector<Eigen::Vector2d> vertices, std::string method) {
  auto crossings = findCrossings(toPoints(vertices));
  if (!crossings) return crossings.error();
  if (auto m = matchCode(code, *crossings); !m) return m.error();
  Diagram d;
  d.code = code;
  d.passes = toSites(*crossings);
  d.quality = measureQuality(vertices, *crossings);
  d.vertices = std::move(vertices);
  d.method = std::move(method);
  d.certified = true;
  return d;
}

Result<Lift> certifyLift(const Diagram& diagram, std::vector<Eigen::Vector3d> vertices, std::string method) {
  if (!diagram.certified) return fail("the diagram to lift is not certified");
  const auto& dv = diagram.vertices;
  std::vector<Eigen::Vector2d> proj;
  proj.reserve(vertices.size());
  for (const auto& x : vertices) {
    if (!std::isfinite(x.z())) return fail("lift vertex " + str(proj.size()) + " has a non-finite height");
    proj.emplace_back(x.x(), x.y());
  }
  // The projection must be the diagram's polyline, possibly with extra vertices on its
  // segments (a subdivision): diagram vertices appear exactly, in order, and every extra
  // vertex lies on the current diagram segment (to rounding), moving forward along it.
  if (proj.empty() || dv.empty() || proj.front() != dv.front() || proj.back() != dv.back()) {
    return fail("the lift's projection does not start and end at the diagram's ends");
  }
  if (proj.size() < dv.size()) return fail("the lift has fewer vertices than the diagram");
  if (proj.size() == dv.size()) {
    for (std::size_t i = 0; i < proj.size(); ++i) {
      if (proj[i] != dv[i]) return fail("lift vertex " + str(i) + " does not project to diagram vertex " + str(i));
    }
  } else {
    Eigen::Vector2d lo = dv.front(), hi = dv.front();
    for (const auto& p : dv) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double tol = 1e-12 * std::max(1.0, (hi - lo).norm());
    std::size_t a = 0;  // current diagram vertex
    double lastT = 0;
    for (std::size_t i = 1; i < proj.size(); ++i) {
      if (a + 1 < dv.size() && proj[i] == dv[a + 1]) {
        ++a;
        lastT = 0;
        continue;
      }
      if (a + 1 >= dv.size()) return fail("lift vertex " + str(i) + " lies beyond the diagram's last vertex");
      const Eigen::Vector2d d = dv[a + 1] - dv[a];
      const double t = (proj[i] - dv[a]).dot(d) / d.squaredNorm();
      if (pointSegmentDistance(proj[i], dv[a], dv[a + 1]) > tol || t <= lastT || t >= 1) {
        return fail("lift vertex " + str(i) + " is not on diagram segment " + str(a) + " after the previous one");
      }
      lastT = t;
    }
    if (a + 1 != dv.size()) return fail("the lift's projection skips diagram vertex " + str(a + 1));
  }
  // The projection, certified exactly as a diagram of the code in its own right.
  auto crossings = findCrossings(toPoints(proj));
  if (!crossings) return crossings.error();
  if (auto m = matchCode(diagram.code, *crossings); !m) return m.error();

  // Over above under at every crossing, heights interpolated exactly along segments.
  auto heightAt = [&](const Visit& x) -> Rational {
    if (x.atVertex()) return Rational(vertices[x.seg].z());
    const Rational z0(vertices[x.seg].z()), z1(vertices[x.seg + 1].z());
    return z0 + x.t * (z1 - z0);
  };
  const GaussCode& code = diagram.code;
  for (std::size_t k = 0; k < crossings->visits.size(); ++k) {
    if (!code[k].over) continue;
    const std::size_t l = crossings->partner[k];
    const Rational zo = heightAt(crossings->visits[k]), zu = heightAt(crossings->visits[l]);
    if (!(zo > zu)) {
      std::ostringstream os;
      os << "at crossing " << code[k].label << " the over " << describePass(code, k) << " (z=" << CGAL::to_double(zo)
         << ") is not above the under " << describePass(code, l) << " (z=" << CGAL::to_double(zu) << ")";
      return fail(os.str());
    }
  }
  // Simplicity of the 3D chain follows: two 3D segments can meet only where their
  // projections meet. Adjacent segments' projections meet only at their shared vertex
  // (no fold-back), and every other contact of projections is a certified crossing, where
  // the two strands' heights differ strictly. Vertical segments are excluded because no
  // projected segment has zero length.
  Lift lift;
  lift.code = code;
  lift.vertices = std::move(vertices);
  lift.passes = toSites(*crossings);
  lift.method = std::move(method);
  lift.certified = true;
  return lift;
}

Result<std::vector<int>> crossingSigns(const Lift& lift) {
  if (!lift.certified) return fail("the lift whose crossing signs are read is not certified");
  std::vector<Point> v;
  v.reserve(lift.vertices.size());
  for (const auto& x : lift.vertices) v.emplace_back(x.x(), x.y());
  auto crossings = findCrossings(v);
  if (!crossings) return crossings.error();
  const GaussCode& code = lift.code;
  if (auto m = matchCode(code, *crossings); !m) return m.error();
  // The points a strand comes from and goes to at a visit: its neighbours at a vertex,
  // the ends of its segment inside one.
  auto from = [&](const Visit& x) { return x.atVertex() ? v[x.seg - 1] : v[x.seg]; };
  auto to = [&](const Visit& x) { return v[x.seg + 1]; };
  std::vector<int> signs(static_cast<std::size_t>(code.crossingCount()), 0);
  for (std::size_t k = 0; k < crossings->visits.size(); ++k) {
    if (!code[k].over) continue;
    const Visit& over = crossings->visits[k];
    const Visit& under = crossings->visits[crossings->partner[k]];
    bool positive = false;
    if (!over.atVertex() && !under.atVertex()) {
      // Straight through both: the sign of (over direction) × (under direction).
      const Rational ox = Rational(to(over).x()) - Rational(from(over).x());
      const Rational oy = Rational(to(over).y()) - Rational(from(over).y());
      const Rational ux = Rational(to(under).x()) - Rational(from(under).x());
      const Rational uy = Rational(to(under).y()) - Rational(from(under).y());
      positive = ox * uy - oy * ux > 0;
    } else {
      const Point& c = over.atVertex() ? v[over.seg] : v[under.seg];
      positive = strictlyInSector(c, from(under), to(under), to(over));
    }
    signs[static_cast<std::size_t>(code[k].label - 1)] = positive ? 1 : -1;
  }
  return signs;
}

}  // namespace knot::core
