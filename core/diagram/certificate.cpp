// The exact certificate (paper §3): whether segments meet, where, and in what order along
// the string is decided with CGAL's exact predicates and exact rational parameters.
#include "core/diagram/certificate.hpp"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cassert>
#include <optional>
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

// Whether the contact a–b (visits of two different strands) is transversal: at a shared
// vertex the strands interleave, a vertex on a segment has its neighbours strictly on two
// sides of it; two segment insides meeting in one point, not collinear, always cross.
// at(m) is vertex m, before(m) and after(m) its neighbours along the string.
template <class At, class Before, class After>
bool transversal(const Visit& a, const Visit& b, At at, Before before, After after) {
  if (a.atVertex() && b.atVertex())
    return strandsInterleave(at(a.seg), before(a.seg), after(a.seg), before(b.seg), after(b.seg));
  if (!a.atVertex() && !b.atVertex()) return true;
  const Visit& vert = a.atVertex() ? a : b;
  const Visit& in = a.atVertex() ? b : a;
  const CGAL::Orientation o1 = CGAL::orientation(at(in.seg), after(in.seg), before(vert.seg));
  const CGAL::Orientation o2 = CGAL::orientation(at(in.seg), after(in.seg), after(vert.seg));
  return !(o1 == CGAL::COLLINEAR || o2 == CGAL::COLLINEAR || o1 == o2);
}

// How two non-adjacent segments p0p1 (from vertex i0 to i1) and q0q1 (j0 to j1) meet:
// not at all, in one point (its visit on each, a vertex visit where an endpoint lies on
// the other segment), or in an overlap, which the certificate refuses.
enum class Meet { None, Contact, Overlap };
Meet meetSegments(const Point& p0, const Point& p1, const Point& q0, const Point& q1, std::size_t i0, std::size_t i1,
                  std::size_t j0, std::size_t j1, Visit& a, Visit& b) {
  const CGAL::Orientation o1 = CGAL::orientation(p0, p1, q0), o2 = CGAL::orientation(p0, p1, q1);
  if (o1 == CGAL::COLLINEAR && o2 == CGAL::COLLINEAR) {
    // Collinear: they may meet in a single shared endpoint, pointing apart, or overlap.
    const Point* pv[2] = {&p0, &p1};
    const Point* qv[2] = {&q0, &q1};
    const std::size_t pi[2] = {i0, i1}, qi[2] = {j0, j1};
    std::optional<std::pair<int, int>> shared;
    for (int x : {0, 1})
      for (int y : {0, 1})
        if (*pv[x] == *qv[y]) shared = std::make_pair(x, y);
    if (shared) {
      const auto [x, y] = *shared;
      if (CGAL::angle(*pv[1 - x], *pv[x], *qv[1 - y]) != CGAL::OBTUSE) return Meet::Overlap;
      a = Visit{pi[x], 0};
      b = Visit{qi[y], 0};
      return Meet::Contact;
    }
    if (CGAL::do_intersect(Kernel::Segment_2(p0, p1), Kernel::Segment_2(q0, q1))) return Meet::Overlap;
    return Meet::None;
  }
  const CGAL::Orientation o3 = CGAL::orientation(q0, q1, p0), o4 = CGAL::orientation(q0, q1, p1);
  if (o1 == o2 || o3 == o4) return Meet::None;  // both ends strictly on one side: no contact
  // The segments meet in exactly one point; an endpoint on the other's line is that point.
  if (o3 == CGAL::COLLINEAR) a = Visit{i0, 0};
  else if (o4 == CGAL::COLLINEAR) a = Visit{i1, 0};
  else a = Visit{i0, paramOn(p0, p1, q0, q1)};
  if (o1 == CGAL::COLLINEAR) b = Visit{j0, 0};
  else if (o2 == CGAL::COLLINEAR) b = Visit{j1, 0};
  else b = Visit{j0, paramOn(q0, q1, p0, p1)};
  return Meet::Contact;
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
  // A pair whose boxes meet but where one segment lies strictly on one side of the
  // other's line cannot meet (meetSegments would say None): dropped here, exactly, so that
  // crowded drawings (long, nearly parallel segments whose boxes all overlap) do not sort
  // and test millions of pairs.
  auto apart = [&](std::size_t i, std::size_t j) {
    const CGAL::Orientation o1 = CGAL::orientation(v[i], v[i + 1], v[j]);
    if (o1 != CGAL::COLLINEAR && o1 == CGAL::orientation(v[i], v[i + 1], v[j + 1])) return true;
    const CGAL::Orientation o3 = CGAL::orientation(v[j], v[j + 1], v[i]);
    return o3 != CGAL::COLLINEAR && o3 == CGAL::orientation(v[j], v[j + 1], v[i + 1]);
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    std::size_t i = a.info(), j = b.info();
    if (i > j) std::swap(i, j);
    if (j >= i + 2 && !apart(i, j)) candidates.emplace_back(i, j);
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
    Visit a, b;
    switch (meetSegments(v[i], v[i + 1], v[j], v[j + 1], i, i + 1, j, j + 1, a, b)) {
      case Meet::None: break;
      case Meet::Contact: addContact(a, b); break;
      case Meet::Overlap: return fail("segments " + str(i) + " and " + str(j) + " overlap");
    }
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
    if (!transversal(a, b, [&](std::size_t m) -> const Point& { return v[m]; },
                     [&](std::size_t m) -> const Point& { return v[m - 1]; },
                     [&](std::size_t m) -> const Point& { return v[m + 1]; })) {
      if (a.atVertex() && b.atVertex())
        return fail("vertices " + str(a.seg) + " and " + str(b.seg) +
                    " coincide but the strands do not cross there (not transversal)");
      const Visit& vert = a.atVertex() ? a : b;
      const Visit& in = a.atVertex() ? b : a;
      return fail("vertex " + str(vert.seg) + " touches segment " + str(in.seg) +
                  " without crossing it (not transversal)");
    }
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

// ---------------------------------------------------------------------------------------
// VertexDeletion: the certificate's tests on what deleting one vertex changes.

namespace {

constexpr std::size_t kNoVertex = static_cast<std::size_t>(-1);

// Counts per index with prefix sums (a Fenwick tree).
class Counts {
 public:
  explicit Counts(std::size_t n = 0) : t_(n + 1, 0) {}
  void add(std::size_t i, int d) {
    for (++i; i < t_.size(); i += i & (~i + 1)) t_[i] += d;
  }
  // Sum over indices below i.
  long below(std::size_t i) const {
    long s = 0;
    for (; i > 0; i -= i & (~i + 1)) s += t_[i];
    return s;
  }

 private:
  std::vector<long> t_;
};

// A uniform grid of cells over the drawing's box, each listing the ids put into it.
class Grid {
 public:
  void init(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, std::size_t items) {
    lo_ = lo;
    const double w = std::max(hi.x() - lo.x(), 1e-300), h = std::max(hi.y() - lo.y(), 1e-300);
    const double cells = std::max(1.0, static_cast<double>(items));
    cell_ = std::sqrt(w * h / cells);
    if (!(cell_ > 0)) cell_ = std::max(w, h);
    nx_ = std::min<std::size_t>(4096, static_cast<std::size_t>(w / cell_) + 1);
    ny_ = std::min<std::size_t>(4096, static_cast<std::size_t>(h / cell_) + 1);
    cellX_ = w / static_cast<double>(nx_) * (1 + 1e-12);
    cellY_ = h / static_cast<double>(ny_) * (1 + 1e-12);
    cells_.assign(nx_ * ny_, {});
  }
  template <class F>
  void forCells(const CGAL::Bbox_2& b, F&& f) const {
    const std::size_t x0 = clampX(b.xmin()), x1 = clampX(b.xmax()), y0 = clampY(b.ymin()), y1 = clampY(b.ymax());
    for (std::size_t y = y0; y <= y1; ++y)
      for (std::size_t x = x0; x <= x1; ++x) f(y * nx_ + x);
  }
  void insert(const CGAL::Bbox_2& b, std::size_t id) {
    forCells(b, [&](std::size_t c) { cells_[c].push_back(id); });
  }
  void erase(const CGAL::Bbox_2& b, std::size_t id) {
    forCells(b, [&](std::size_t c) {
      auto& v = cells_[c];
      const auto it = std::find(v.begin(), v.end(), id);
      if (it != v.end()) {
        *it = v.back();
        v.pop_back();
      }
    });
  }
  const std::vector<std::size_t>& cell(std::size_t c) const { return cells_[c]; }

 private:
  std::size_t clampX(double x) const {
    const double f = std::floor((x - lo_.x()) / cellX_);
    return f <= 0 ? 0 : std::min(nx_ - 1, static_cast<std::size_t>(f));
  }
  std::size_t clampY(double y) const {
    const double f = std::floor((y - lo_.y()) / cellY_);
    return f <= 0 ? 0 : std::min(ny_ - 1, static_cast<std::size_t>(f));
  }
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero();
  double cell_ = 1, cellX_ = 1, cellY_ = 1;
  std::size_t nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace

struct VertexDeletion::Impl {
  // A contact of two strands, with the segment pairs whose meeting finds it.
  struct Contact {
    Visit v[2];
    std::size_t rank[2] = {0, 0};  // its visits' indices into the code
    std::vector<std::pair<std::size_t, std::size_t>> by;
    bool alive = true;
  };

  GaussCode code;
  std::vector<Point> p;
  std::vector<Eigen::Vector2d> pe;
  std::vector<std::size_t> prv, nxt;
  std::size_t head = 0, tail = 0, count = 0;
  std::vector<Contact> contacts;
  std::vector<std::pair<std::size_t, int>> byRank;  // the contact and end of each pass
  std::vector<std::vector<std::size_t>> onSeg;  // contacts with a visit at vertex s or inside segment s
  std::vector<std::vector<std::size_t>> bySeg;  // contacts some pair with segment s found (a superset)
  Counts visits;
  Grid segGrid, vertGrid;
  std::vector<char> onHull;
  double diameter = 0;

  // The last trial, for commit().
  struct Pending {
    bool valid = false;
    std::size_t v = 0;
    std::optional<Diagram> whole;
    std::vector<std::size_t> removed;  // contacts R
    std::vector<std::size_t> reproduced;
    std::vector<std::pair<std::size_t, std::size_t>> reproducedBy;
    std::vector<Contact> added;
    std::vector<char> hull;
    double diameter = 0;
  } pending;

  explicit Impl(const Diagram& d) { build(d); }

  CGAL::Bbox_2 segBox(std::size_t s) const { return p[s].bbox() + p[nxt[s]].bbox(); }

  void build(const Diagram& d) {
    code = d.code;
    const std::size_t n = d.vertices.size();
    pe = d.vertices;
    p = toPoints(d.vertices);
    prv.assign(n, kNoVertex);
    nxt.assign(n, kNoVertex);
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) prv[i] = i - 1;
      if (i + 1 < n) nxt[i] = i + 1;
    }
    head = 0;
    tail = n - 1;
    count = n;
    contacts.clear();
    onSeg.assign(n, {});
    bySeg.assign(n, {});
    visits = Counts(n);
    // Every contact, with every pair that finds it (as findCrossings meets them).
    std::vector<Box> boxes;
    for (std::size_t i = 0; i + 1 < n; ++i) boxes.emplace_back(p[i].bbox() + p[i + 1].bbox(), i);
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
      std::size_t i = a.info(), j = b.info();
      if (i > j) std::swap(i, j);
      if (j >= i + 2) pairs.emplace_back(i, j);
    });
    std::sort(pairs.begin(), pairs.end());
    std::map<std::pair<Visit, Visit>, std::size_t> index;
    for (const auto& [i, j] : pairs) {
      Visit a, b;
      if (meetSegments(p[i], p[i + 1], p[j], p[j + 1], i, i + 1, j, j + 1, a, b) != Meet::Contact) continue;
      if (b < a) std::swap(a, b);
      auto it = index.find({a, b});
      if (it == index.end()) {
        it = index.emplace(std::make_pair(a, b), contacts.size()).first;
        Contact c;
        c.v[0] = a;
        c.v[1] = b;
        contacts.push_back(c);
      }
      contacts[it->second].by.emplace_back(i, j);
    }
    std::vector<std::pair<Visit, std::pair<std::size_t, int>>> all;
    for (std::size_t c = 0; c < contacts.size(); ++c)
      for (int e = 0; e < 2; ++e) all.push_back({contacts[c].v[e], {c, e}});
    std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (std::size_t r = 0; r < all.size(); ++r) contacts[all[r].second.first].rank[all[r].second.second] = r;
    byRank.assign(all.size(), {0, 0});
    for (std::size_t c = 0; c < contacts.size(); ++c) link(c);
    // Geometry indices.
    Eigen::Vector2d lo = pe[0], hi = pe[0];
    for (const auto& x : pe) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    segGrid.init(lo, hi, n);
    vertGrid.init(lo, hi, n);
    for (std::size_t i = 0; i + 1 < n; ++i) segGrid.insert(segBox(i), i);
    for (std::size_t i = 0; i < n; ++i) vertGrid.insert(p[i].bbox(), i);
    hull(kNoVertex, onHull, diameter);
  }

  void link(std::size_t c) {
    for (int e = 0; e < 2; ++e) {
      if (contacts[c].rank[e] >= byRank.size()) byRank.resize(contacts[c].rank[e] + 1, {0, 0});
      byRank[contacts[c].rank[e]] = {c, e};
      onSeg[contacts[c].v[e].seg].push_back(c);
      visits.add(contacts[c].v[e].seg, 1);
    }
    for (const auto& [i, j] : contacts[c].by) {
      bySeg[i].push_back(c);
      bySeg[j].push_back(c);
    }
  }

  // The convex hull's vertices (flags by vertex) and the diameter, as measureQuality
  // computes it, of the polyline without vertex `skip`.
  void hull(std::size_t skip, std::vector<char>& flags, double& diam) const {
    std::vector<Point> pts, h;
    for (std::size_t i = head; i != kNoVertex; i = nxt[i])
      if (i != skip) pts.push_back(p[i]);
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(h));
    diam = 0;
    for (std::size_t a = 0; a < h.size(); ++a)
      for (std::size_t b = a + 1; b < h.size(); ++b)
        diam = std::max(diam, std::sqrt(CGAL::to_double(CGAL::squared_distance(h[a], h[b]))));
    std::sort(h.begin(), h.end());
    flags.assign(p.size(), 0);
    for (std::size_t i = head; i != kNoVertex; i = nxt[i])
      if (i != skip && std::binary_search(h.begin(), h.end(), p[i])) flags[i] = 1;
  }

  // The contact holding visit x (alive), or none.
  std::optional<std::pair<std::size_t, int>> find(const Visit& x) const {
    for (std::size_t c : onSeg[x.seg])
      for (int e = 0; e < 2; ++e)
        if (contacts[c].alive && contacts[c].v[e] == x) return std::make_pair(c, e);
    return std::nullopt;
  }

  std::vector<Eigen::Vector2d> polylineWithout(std::size_t skip) const {
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = head; i != kNoVertex; i = nxt[i])
      if (i != skip) out.push_back(pe[i]);
    return out;
  }

  Trial whole(std::size_t v) {
    Trial t;
    auto d = certifyDiagram(code, polylineWithout(v), "aligned");
    pending = Pending{};
    if (!d) return t;
    t.certified = true;
    t.whole = d.value();
    pending.valid = true;
    pending.v = v;
    pending.whole = std::move(d).value();
    return t;
  }

  Trial tryDelete(std::size_t v, double bound);
  void commit();
};

VertexDeletion::Trial VertexDeletion::Impl::tryDelete(std::size_t v, double bound) {
  pending = Pending{};
  Trial reject;
  const std::size_t u = prv[v], w = nxt[v];
  if (count < 5) return whole(v);
  // The polyline without v, as neighbours.
  auto before = [&](std::size_t m) -> const Point& { return p[m == w ? u : prv[m]]; };
  auto after = [&](std::size_t m) -> const Point& { return p[m == u ? w : nxt[m]]; };
  auto at = [&](std::size_t m) -> const Point& { return p[m]; };
  if (p[u] == p[w]) return reject;  // zero length
  auto folds = [&](std::size_t a, std::size_t b, std::size_t c) {
    return CGAL::orientation(p[a], p[b], p[c]) == CGAL::COLLINEAR && CGAL::angle(p[a], p[b], p[c]) == CGAL::ACUTE;
  };
  if (prv[u] != kNoVertex && folds(prv[u], u, w)) return reject;
  if (nxt[w] != kNoVertex && folds(u, w, nxt[w])) return reject;

  // R: the contacts only pairs with the two replaced segments (u and v) find.
  std::vector<std::size_t> removed;
  for (std::size_t s : {u, v}) {
    for (std::size_t c : bySeg[s]) {
      const Contact& k = contacts[c];
      if (!k.alive) continue;
      bool only = true;
      for (const auto& [i, j] : k.by) only = only && (i == u || i == v || j == u || j == v);
      if (!only) continue;
      if (std::find(removed.begin(), removed.end(), c) == removed.end()) removed.push_back(c);
    }
  }
  auto isRemoved = [&](std::size_t c) { return std::find(removed.begin(), removed.end(), c) != removed.end(); };

  // The new segment u–w against every segment near it but its neighbours.
  std::vector<std::size_t> near;
  {
    const CGAL::Bbox_2 box = p[u].bbox() + p[w].bbox();
    std::vector<std::size_t> seen;
    segGrid.forCells(box, [&](std::size_t cell) {
      for (std::size_t s : segGrid.cell(cell)) {
        if (s == u || s == v || s == w || s == prv[u]) continue;
        if (std::find(near.begin(), near.end(), s) == near.end()) near.push_back(s);
      }
    });
    std::sort(near.begin(), near.end());
  }
  std::vector<Contact> added;
  std::vector<std::size_t> reproduced;
  std::vector<std::pair<std::size_t, std::size_t>> reproducedBy;
  for (std::size_t s : near) {
    const std::size_t s1 = nxt[s];
    Visit a, b;
    Meet m;
    std::pair<std::size_t, std::size_t> by;
    if (s < u) {
      m = meetSegments(p[s], p[s1], p[u], p[w], s, s1, u, w, a, b);
      by = {s, u};
    } else {
      m = meetSegments(p[u], p[w], p[s], p[s1], u, w, s, s1, a, b);
      by = {u, s};
    }
    if (m == Meet::None) continue;
    if (m == Meet::Overlap) return reject;
    if (b < a) std::swap(a, b);
    // The same contact found already (kept, or new from another pair)?
    bool known = false;
    if (auto f = find(a); f && !isRemoved(f->first) && contacts[f->first].v[1 - f->second] == b) {
      reproduced.push_back(f->first);
      reproducedBy.push_back(by);
      known = true;
    }
    for (Contact& c : added) {
      if (!known && c.v[0] == a && c.v[1] == b) {
        c.by.push_back(by);
        known = true;
      }
    }
    if (known) continue;
    Contact c;
    c.v[0] = a;
    c.v[1] = b;
    c.by.push_back(by);
    added.push_back(c);
  }
  // As many passes as before, or the code cannot match.
  if (added.size() != removed.size()) return reject;
  // Triple points: a visit of a new contact is in no other contact.
  for (std::size_t x = 0; x < added.size(); ++x) {
    for (int e = 0; e < 2; ++e) {
      const Visit& a = added[x].v[e];
      if (auto f = find(a); f && !isRemoved(f->first)) return reject;
      for (std::size_t y = 0; y < added.size(); ++y)
        for (int g = 0; g < 2; ++g)
          if ((y != x || g != e) && added[y].v[g] == a) return reject;
    }
  }
  // The ends of the string on the string, and transversality, of the new contacts and of
  // the kept ones at the new segment's ends (their strands turn differently now).
  std::vector<const Contact*> check;
  for (const Contact& c : added) check.push_back(&c);
  for (std::size_t m : {u, w})
    for (std::size_t c : onSeg[m])
      if (contacts[c].alive && !isRemoved(c) &&
          ((contacts[c].v[0].seg == m && contacts[c].v[0].atVertex()) ||
           (contacts[c].v[1].seg == m && contacts[c].v[1].atVertex())))
        check.push_back(&contacts[c]);
  for (const Contact& c : added)
    for (const Visit& x : c.v)
      if (x.atVertex() && (x.seg == head || x.seg == tail)) return reject;
  for (const Contact* c : check)
    if (!transversal(c->v[0], c->v[1], at, before, after)) return reject;

  // The order along the string. Between two kept passes (a gap) the removed and the new
  // passes must be as many, then the new ones take the removed ones' places in order;
  // else the kept passes shift and the whole polyline is certified.
  std::vector<std::pair<long, std::size_t>> gone;  // (gap, rank)
  for (std::size_t c : removed)
    for (int e = 0; e < 2; ++e) gone.push_back({0, contacts[c].rank[e]});
  std::sort(gone.begin(), gone.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
  for (std::size_t r = 0; r < gone.size(); ++r) gone[r].first = static_cast<long>(gone[r].second) - static_cast<long>(r);
  std::vector<Visit> goneVisits;
  for (std::size_t c : removed)
    for (int e = 0; e < 2; ++e) goneVisits.push_back(contacts[c].v[e]);
  struct New {
    long gap;
    std::size_t contact;
    int end;
  };
  std::vector<New> fresh;
  for (std::size_t x = 0; x < added.size(); ++x) {
    for (int e = 0; e < 2; ++e) {
      const Visit& a = added[x].v[e];
      long keptBefore = visits.below(a.seg);
      for (std::size_t c : onSeg[a.seg])
        for (int g = 0; g < 2; ++g)
          if (contacts[c].alive && contacts[c].v[g].seg == a.seg && contacts[c].v[g] < a) ++keptBefore;
      for (const Visit& r : goneVisits)
        if (r < a) --keptBefore;
      fresh.push_back({keptBefore, x, e});
    }
  }
  std::sort(fresh.begin(), fresh.end(), [&](const New& x, const New& y) {
    if (x.gap != y.gap) return x.gap < y.gap;
    return added[x.contact].v[x.end] < added[y.contact].v[y.end];
  });
  bool shifted = false;
  for (std::size_t r = 0; r < fresh.size(); ++r) shifted = shifted || fresh[r].gap != gone[r].first;
  if (!shifted) {
    for (std::size_t r = 0; r < fresh.size(); ++r) added[fresh[r].contact].rank[fresh[r].end] = gone[r].second;
    for (const Contact& c : added)
      if (code[c.rank[0]].label != code[c.rank[1]].label) return reject;
  } else {
    // Kept passes change places: each pass's new index is the kept passes before it plus
    // the new ones before it. The code must still match at every index that moves; the
    // first one that does not decides. If all do, the whole polyline is certified.
    for (std::size_t r = 0; r < fresh.size(); ++r)
      added[fresh[r].contact].rank[fresh[r].end] = static_cast<std::size_t>(fresh[r].gap) + r;
    for (const Contact& c : added)
      if (code[c.rank[0]].label != code[c.rank[1]].label) return reject;
    auto newAfter = [&](long g) {  // new passes before a kept pass with g kept passes before it
      return static_cast<long>(std::upper_bound(fresh.begin(), fresh.end(), g, [](long x, const New& y) { return x < y.gap; }) -
                               fresh.begin());
    };
    auto goneAfter = [&](long g) {
      return static_cast<long>(std::upper_bound(gone.begin(), gone.end(), g, [](long x, const auto& y) { return x < y.first; }) -
                               gone.begin());
    };
    const long gLo = std::min(fresh.front().gap, gone.front().first);
    const long gHi = std::max(fresh.back().gap, gone.back().first);
    std::size_t r = static_cast<std::size_t>(gLo + goneAfter(gLo));
    for (long g = gLo; g <= gHi && r < byRank.size(); ++r) {
      const auto [c, e] = byRank[r];
      if (isRemoved(c)) continue;
      const long shift = newAfter(g) - goneAfter(g);
      if (shift != 0) {
        const std::size_t nr = static_cast<std::size_t>(static_cast<long>(r) + shift);
        const std::size_t o = contacts[c].rank[1 - e];
        // The partner's new index.
        std::size_t oi = 0;
        {
          long og = static_cast<long>(o);
          long before = 0;
          for (const auto& q : gone) before += q.second < o ? 1 : 0;
          og -= before;
          oi = static_cast<std::size_t>(og + newAfter(og));
        }
        if (nr >= code.size() || oi >= code.size() || code[nr].label != code[oi].label) return reject;
      }
      ++g;
    }
    return whole(v);
  }

  // Certified. The diameter: the same unless v is on the hull.
  Trial t;
  t.certified = true;
  t.diameter = diameter;
  std::vector<char> hullFlags;
  if (onHull[v]) {
    double d = 0;
    hull(v, hullFlags, d);
    if (d > diameter) return whole(v);
    t.diameter = d;
  }
  // Crossing angles, as measureQuality computes them.
  auto rays = [&](const Visit& x, Eigen::Vector2d out[2]) {
    if (x.atVertex()) {
      const std::size_t m = x.seg;
      const std::size_t a = m == w ? u : prv[m], b = m == u ? w : nxt[m];
      out[0] = pe[a] - pe[m];
      out[1] = pe[b] - pe[m];
    } else {
      const std::size_t b = x.seg == u ? w : nxt[x.seg];
      const Eigen::Vector2d dd = pe[b] - pe[x.seg];
      out[0] = dd;
      out[1] = -dd;
    }
  };
  for (const Contact* c : check) {
    Eigen::Vector2d ra[2], rb[2];
    rays(c->v[0], ra);
    rays(c->v[1], rb);
    for (const auto& a : ra)
      for (const auto& b : rb) t.minCrossingAngleDeg = std::min(t.minCrossingAngleDeg, angleDeg(a, b));
  }
  // The passes that move.
  for (const Contact& c : added) {
    for (int e = 0; e < 2; ++e) {
      const Visit& x = c.v[e];
      MovedPass mp;
      mp.index = c.rank[e];
      mp.vertex = x.seg;
      mp.t = toSiteParam(x.t);
      if (mp.t == 0.0) mp.point = pe[x.seg];
      else mp.point = (1 - mp.t) * pe[x.seg] + mp.t * pe[x.seg == u ? w : nxt[x.seg]];
      t.moved.push_back(mp);
    }
  }
  // Clearance. Segments vertex m may touch in the new polyline: its own two, and the
  // other strand's at a crossing at m.
  auto exempt = [&](std::size_t m, std::size_t seg) {  // seg: a segment of the new polyline (u is the new one)
    if (seg == m || (m == w ? u : prv[m]) == seg) return true;
    auto covers = [&](const Visit& self, const Visit& o) {
      if (!(self.seg == m && self.atVertex())) return false;
      if (o.atVertex()) return seg == o.seg || seg == (o.seg == w ? u : prv[o.seg]);
      return seg == o.seg;
    };
    for (std::size_t c : onSeg[m])
      if (contacts[c].alive && !isRemoved(c))
        for (int e = 0; e < 2; ++e)
          if (covers(contacts[c].v[e], contacts[c].v[1 - e])) return true;
    for (const Contact& c : added)
      for (int e = 0; e < 2; ++e)
        if (covers(c.v[e], c.v[1 - e])) return true;
    return false;
  };
  auto distance = [&](std::size_t m, std::size_t seg) {
    return pointSegmentDistance(pe[m], pe[seg], pe[seg == u ? w : nxt[seg]]);
  };
  const double reach = bound * t.diameter * 1.01 + 1e-300;
  {
    const CGAL::Bbox_2 box(std::min(pe[u].x(), pe[w].x()) - reach, std::min(pe[u].y(), pe[w].y()) - reach,
                           std::max(pe[u].x(), pe[w].x()) + reach, std::max(pe[u].y(), pe[w].y()) + reach);
    std::vector<std::size_t> cand;
    vertGrid.forCells(box, [&](std::size_t cell) {
      for (std::size_t m : vertGrid.cell(cell))
        if (m != v && std::find(cand.begin(), cand.end(), m) == cand.end()) cand.push_back(m);
    });
    for (std::size_t m : cand) {
      const double dist = distance(m, u);
      if (dist <= reach && !exempt(m, u)) t.minDistance = std::min(t.minDistance, dist);
    }
  }
  // Pairs a removed crossing at a vertex exempted and nothing exempts now.
  for (std::size_t c : removed) {
    for (int e = 0; e < 2; ++e) {
      const Visit& self = contacts[c].v[e];
      const Visit& o = contacts[c].v[1 - e];
      if (!self.atVertex() || self.seg == v) continue;
      std::vector<std::size_t> segs;
      if (o.atVertex()) {
        if (prv[o.seg] != kNoVertex) segs.push_back(prv[o.seg]);
        segs.push_back(o.seg);
      } else {
        segs.push_back(o.seg);
      }
      for (std::size_t s : segs) {
        if (s == u || s == v || nxt[s] == kNoVertex) continue;
        if (!exempt(self.seg, s)) t.minDistance = std::min(t.minDistance, distance(self.seg, s));
      }
    }
  }

  pending.valid = true;
  pending.v = v;
  pending.removed = std::move(removed);
  pending.reproduced = std::move(reproduced);
  pending.reproducedBy = std::move(reproducedBy);
  pending.added = std::move(added);
  pending.hull = std::move(hullFlags);
  pending.diameter = t.diameter;
  return t;
}

void VertexDeletion::Impl::commit() {
  assert(pending.valid);
  Pending pd = std::move(pending);
  pending = Pending{};
  const std::size_t v = pd.v, u = prv[v], w = nxt[v];
  if (pd.whole) {
    // Rebuild from the whole certificate, keeping the vertex names.
    std::vector<std::size_t> names;
    for (std::size_t i = head; i != kNoVertex; i = nxt[i])
      if (i != v) names.push_back(i);
    const std::size_t n = p.size();
    Impl fresh(*pd.whole);
    // Map the fresh indices back to names.
    code = fresh.code;
    contacts = std::move(fresh.contacts);
    for (Contact& c : contacts) {
      for (Visit& x : c.v) x.seg = names[x.seg];
      for (auto& [i, j] : c.by) {
        i = names[i];
        j = names[j];
      }
    }
    prv.assign(n, kNoVertex);
    nxt.assign(n, kNoVertex);
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (k > 0) prv[names[k]] = names[k - 1];
      if (k + 1 < names.size()) nxt[names[k]] = names[k + 1];
    }
    head = names.front();
    tail = names.back();
    count = names.size();
    onSeg.assign(n, {});
    bySeg.assign(n, {});
    visits = Counts(n);
    byRank.assign(code.size(), {0, 0});
    for (std::size_t c = 0; c < contacts.size(); ++c) link(c);
    // The grids, with the vertices' names.
    Eigen::Vector2d lo = pe[head], hi = pe[head];
    for (std::size_t i = head; i != kNoVertex; i = nxt[i]) {
      lo = lo.cwiseMin(pe[i]);
      hi = hi.cwiseMax(pe[i]);
    }
    segGrid.init(lo, hi, count);
    vertGrid.init(lo, hi, count);
    for (std::size_t i = head; i != kNoVertex; i = nxt[i]) {
      vertGrid.insert(p[i].bbox(), i);
      if (nxt[i] != kNoVertex) segGrid.insert(segBox(i), i);
    }
    hull(kNoVertex, onHull, diameter);
    return;
  }
  for (std::size_t c : pd.removed) {
    Contact& k = contacts[c];
    k.alive = false;
    for (int e = 0; e < 2; ++e) {
      auto& l = onSeg[k.v[e].seg];
      l.erase(std::remove(l.begin(), l.end(), c), l.end());
      visits.add(k.v[e].seg, -1);
    }
  }
  // Pairs with the replaced segments no longer find anything.
  for (std::size_t s : {u, v}) {
    for (std::size_t c : bySeg[s]) {
      auto& by = contacts[c].by;
      by.erase(std::remove_if(by.begin(), by.end(),
                              [&](const auto& q) { return q.first == u || q.first == v || q.second == u || q.second == v; }),
               by.end());
    }
  }
  bySeg[u].clear();
  bySeg[v].clear();
  segGrid.erase(segBox(u), u);
  segGrid.erase(segBox(v), v);
  vertGrid.erase(p[v].bbox(), v);
  nxt[u] = w;
  prv[w] = u;
  prv[v] = nxt[v] = kNoVertex;
  --count;
  segGrid.insert(segBox(u), u);
  for (std::size_t r = 0; r < pd.reproduced.size(); ++r) {
    const std::size_t c = pd.reproduced[r];
    contacts[c].by.push_back(pd.reproducedBy[r]);
    bySeg[pd.reproducedBy[r].first].push_back(c);
    bySeg[pd.reproducedBy[r].second].push_back(c);
  }
  for (Contact& k : pd.added) {
    contacts.push_back(std::move(k));
    link(contacts.size() - 1);
  }
  if (!pd.hull.empty()) {
    onHull = std::move(pd.hull);
    diameter = pd.diameter;
  }
}

VertexDeletion::VertexDeletion(const Diagram& d) : impl_(std::make_unique<Impl>(d)) {}
VertexDeletion::~VertexDeletion() = default;
VertexDeletion::Trial VertexDeletion::tryDelete(std::size_t v, double clearanceBound) {
  return impl_->tryDelete(v, clearanceBound);
}
void VertexDeletion::commit() { impl_->commit(); }
std::size_t VertexDeletion::before(std::size_t v) const { return impl_->prv[v]; }
std::size_t VertexDeletion::first() const { return impl_->head; }
std::size_t VertexDeletion::last() const { return impl_->tail; }
std::vector<Eigen::Vector2d> VertexDeletion::vertices() const { return impl_->polylineWithout(kNoVertex); }
std::size_t VertexDeletion::indexOf(std::size_t v) const {
  std::size_t k = 0;
  for (std::size_t i = impl_->head; i != v; i = impl_->nxt[i]) ++k;
  return k;
}

}  // namespace knot::core
