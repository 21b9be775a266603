// The paper's layout (§3.2–§3.3). The construction is checked step by step in exact
// arithmetic (CGAL, exact constructions) so that a failure names the step where the
// paper's construction breaks; the finished polyline then goes through the certificate.

#include "core/diagram/layout_paper.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "core/diagram/certificate.hpp"
#include "core/diagram/planar_embedding.hpp"

namespace knot::core {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using EPoint = Kernel::Point_2;
using ESegment = Kernel::Segment_2;
using EVector = Kernel::Vector_2;

constexpr double kPi = 3.14159265358979323846;
const char* const kFails = "paper layout: construction fails for this code: ";

std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

std::string passName(const GaussCode& g, std::size_t q) { return formatPass(g[q], Notation::Paper); }

std::string pathName(const GaussCode& g, std::size_t p) {
  return "(" + passName(g, p) + ", " + passName(g, p + 1) + ")";
}

std::size_t otherPass(const GaussCode& g, std::size_t q) {
  const auto pos = g.positionsOf(g[q].label);
  return pos[0] == q ? pos[1] : pos[0];
}

// ---------------------------------------------------------------------------------------
// The polyline under construction.

// One vertex per pass (a pass whose vertex Lemma 9 moved lies inside a segment), plus
// inserted midpoint vertices. Vertices of crossings not yet placed are unknown.
struct Draft {
  std::vector<Eigen::Vector2d> pts;
  std::vector<EPoint> exact;
  std::vector<char> known;
  std::vector<int> vertexPass;                 // the pass sitting at this vertex, or -1
  std::vector<std::string> name;               // for messages: "4-", "4-′" (moved), "m(4-,5+)"
  std::vector<int> passVertex;                 // vertex of each pass, or -1 when it lies inside a segment
  std::vector<std::size_t> passIndex;          // the vertex that belongs to each pass (moved or not)
  std::vector<int> passSegment;                // segment holding the pass inside it, or -1
  std::vector<std::vector<int>> interiorPass;  // per segment: the passes inside it, in string order
  std::vector<std::size_t> splitVertex;        // per split of the spec: the inserted vertex

  std::size_t size() const { return pts.size(); }
  bool drawn(std::size_t s) const { return known[s] && known[s + 1]; }
  void set(std::size_t v, const Eigen::Vector2d& p) {
    pts[v] = p;
    exact[v] = EPoint(p.x(), p.y());
    known[v] = 1;
  }
  void unset(std::size_t v) { known[v] = 0; }
};

// The straight draft: one vertex per pass, at the position of its crossing.
Draft straightDraft(const GaussCode& g) {
  Draft d;
  const std::size_t n = g.size();
  d.pts.assign(n, Eigen::Vector2d::Zero());
  d.exact.assign(n, EPoint(0, 0));
  d.known.assign(n, 0);
  d.vertexPass.resize(n);
  d.name.resize(n);
  d.passVertex.resize(n);
  d.passIndex.resize(n);
  d.passSegment.assign(n, -1);
  d.interiorPass.assign(n ? n - 1 : 0, {});
  for (std::size_t q = 0; q < n; ++q) {
    d.vertexPass[q] = static_cast<int>(q);
    d.passVertex[q] = static_cast<int>(q);
    d.passIndex[q] = q;
    d.name[q] = passName(g, q);
  }
  return d;
}

// Lemma 9 and the free ends: a pass's vertex moved beyond its crossing, on the line from
// the vertex of a neighbouring pass.
struct Move {
  std::size_t pass = 0;
  std::size_t through = 0;  // pass - 1 or pass + 1
  double length = 0;        // distance of the new vertex from the crossing
};

// Lemma 9, loose bound: a vertex at scale·(midpoint) inserted after pass `pass`.
struct Split {
  std::size_t pass = 0;
  double scale = 1;
};

// The reroutings chosen so far.
struct Spec {
  std::vector<Move> moves;
  std::vector<Split> splits;
  std::vector<PaperReroute> steps;  // one record per rerouting, for the trace
  int midpoints = 0;
};

// Builds the polyline of a spec from the crossing positions; nullopt when the spec
// contradicts itself (a vertex moved twice, a segment holding two moved passes, …).
std::optional<Draft> buildDraft(const GaussCode& g, const std::vector<Eigen::Vector2d>& loc,
                                const Spec& spec) {
  const std::size_t n = g.size();
  std::vector<int> moveOf(n, -1), splitAt(n, -1);
  for (std::size_t m = 0; m < spec.moves.size(); ++m) {
    const Move& mv = spec.moves[m];
    if (moveOf[mv.pass] >= 0) return std::nullopt;
    if (!(mv.through + 1 == mv.pass || mv.pass + 1 == mv.through) || mv.through >= n) return std::nullopt;
    moveOf[mv.pass] = static_cast<int>(m);
  }
  for (std::size_t s = 0; s < spec.splits.size(); ++s) {
    if (splitAt[spec.splits[s].pass] >= 0 || spec.splits[s].pass + 1 >= n) return std::nullopt;
    splitAt[spec.splits[s].pass] = static_cast<int>(s);
  }
  // Positions of the pass vertices (a moved vertex depends on its neighbour's).
  std::vector<Eigen::Vector2d> pos(n);
  std::vector<int> state(n, 0);
  std::function<bool(std::size_t)> place = [&](std::size_t q) -> bool {
    if (state[q] == 2) return true;
    if (state[q] == 1) return false;  // two passes moved along each other's lines
    state[q] = 1;
    const Eigen::Vector2d base = loc[static_cast<std::size_t>(g[q].label)];
    if (moveOf[q] < 0) {
      pos[q] = base;
    } else {
      const Move& mv = spec.moves[static_cast<std::size_t>(moveOf[q])];
      // Both ends of one segment moved along it: both use the line through the crossings.
      const bool mutual =
          moveOf[mv.through] >= 0 && spec.moves[static_cast<std::size_t>(moveOf[mv.through])].through == q;
      Eigen::Vector2d ref = loc[static_cast<std::size_t>(g[mv.through].label)];
      const int split = splitAt[std::min(q, mv.through)];
      if (split >= 0) {
        // The neighbouring vertex is a midpoint vertex (computed from the crossing).
        if (mutual) return false;
        if (!place(mv.through)) return false;
        ref = spec.splits[static_cast<std::size_t>(split)].scale * 0.5 * (base + pos[mv.through]);
      } else if (!mutual) {
        if (!place(mv.through)) return false;
        ref = pos[mv.through];
      }
      const Eigen::Vector2d dir = base - ref;
      if (!(dir.norm() > 0)) return false;
      pos[q] = base + mv.length * dir.normalized();
    }
    state[q] = 2;
    return true;
  };
  for (std::size_t q = 0; q < n; ++q) {
    if (!place(q)) return std::nullopt;
  }

  Draft d;
  d.passVertex.assign(n, -1);
  d.passIndex.assign(n, 0);
  d.passSegment.assign(n, -1);
  d.splitVertex.assign(spec.splits.size(), 0);
  auto add = [&](const Eigen::Vector2d& p, int pass, std::string nm) {
    d.pts.push_back(p);
    d.exact.emplace_back(p.x(), p.y());
    d.known.push_back(1);
    d.vertexPass.push_back(pass);
    d.name.push_back(std::move(nm));
  };
  for (std::size_t q = 0; q < n; ++q) {
    d.passIndex[q] = d.pts.size();
    if (moveOf[q] < 0) {
      d.passVertex[q] = static_cast<int>(d.pts.size());
      add(pos[q], static_cast<int>(q), passName(g, q));
    } else {
      add(pos[q], -1, passName(g, q) + "'");
    }
    if (splitAt[q] >= 0) {
      const Split& sp = spec.splits[static_cast<std::size_t>(splitAt[q])];
      d.splitVertex[static_cast<std::size_t>(splitAt[q])] = d.pts.size();
      // An end moved along this path keeps the midpoint of its crossing.
      auto endAt = [&](std::size_t e, std::size_t other) {
        const bool along = moveOf[e] >= 0 && spec.moves[static_cast<std::size_t>(moveOf[e])].through == other;
        return along ? loc[static_cast<std::size_t>(g[e].label)] : pos[e];
      };
      add(sp.scale * 0.5 * (endAt(q, q + 1) + endAt(q + 1, q)), -1, "m" + pathName(g, q));
    }
  }
  d.interiorPass.assign(d.pts.size() - 1, {});
  for (const Move& mv : spec.moves) {
    const std::size_t v = d.passIndex[mv.pass];
    const std::size_t seg = mv.through > mv.pass ? v : v - 1;
    auto& in = d.interiorPass[seg];
    // Two passes inside one segment only when both its ends moved along it.
    if (!in.empty() && !(moveOf[mv.through] >= 0 &&
                         spec.moves[static_cast<std::size_t>(moveOf[mv.through])].through == mv.pass)) {
      return std::nullopt;
    }
    in.insert(std::upper_bound(in.begin(), in.end(), static_cast<int>(mv.pass)), static_cast<int>(mv.pass));
    d.passSegment[mv.pass] = static_cast<int>(seg);
  }
  return d;
}

// ---------------------------------------------------------------------------------------
// Exact checks of a draft: drawn segments meet only where the code has a crossing, at
// one point per crossing, and the two strands really cross there (Lemmas 7–9 claim it;
// this verifies it for the positions actually chosen).

// 0 for angles in [0, π), 1 for [π, 2π).
int half(const EVector& v) {
  if (v.y() > 0) return 0;
  if (v.y() < 0) return 1;
  return v.x() > 0 ? 0 : 1;
}

bool angleLess(const EVector& a, const EVector& b) {
  const int ha = half(a), hb = half(b);
  if (ha != hb) return ha < hb;
  return CGAL::orientation(a, b) == CGAL::LEFT_TURN;
}

bool sameDirection(const EVector& a, const EVector& b) {
  return CGAL::orientation(a, b) == CGAL::COLLINEAR && a * b > 0;
}

class DraftChecker {
 public:
  // tolerate: connections that still coincide (the same two crossings joined twice, left
  // for Lemma 9) are not reported, nor the touching of strands at their crossings.
  DraftChecker(const GaussCode& g, const Draft& d, bool tolerate) : g_(g), d_(d), tolerate_(tolerate) {
    for (std::size_t v = 0; v < d_.size(); ++v) {
      if (d_.known[v]) at_[{d_.pts[v].x(), d_.pts[v].y()}].push_back(v);
    }
    std::map<std::array<double, 4>, std::vector<std::size_t>> byEnds;
    for (std::size_t s = 0; s + 1 < d_.size(); ++s) {
      if (d_.drawn(s)) byEnds[endsKey(s)].push_back(s);
    }
    for (const auto& e : byEnds) {
      if (e.second.size() < 2) continue;
      for (std::size_t s : e.second) {
        coinciding_.insert(s);
        for (std::size_t v : {s, s + 1}) {
          if (d_.vertexPass[v] >= 0) touching_.insert(g_[static_cast<std::size_t>(d_.vertexPass[v])].label);
        }
      }
    }
  }

  // Every drawn segment, crossing and vertex.
  std::optional<std::string> checkAll() const {
    std::vector<std::size_t> segs;
    for (std::size_t s = 0; s + 1 < d_.size(); ++s) {
      if (d_.drawn(s)) segs.push_back(s);
    }
    std::sort(segs.begin(), segs.end(), [&](std::size_t a, std::size_t b) { return xmin(a) < xmin(b); });
    for (std::size_t i = 0; i < segs.size(); ++i) {
      for (std::size_t j = i + 1; j < segs.size() && xmin(segs[j]) <= xmax(segs[i]); ++j) {
        if (auto why = checkPair(segs[i], segs[j])) return why;
      }
    }
    for (int c = 1; c <= g_.crossingCount(); ++c) {
      if (auto why = checkCrossing(c)) return why;
    }
    for (std::size_t s : segs) {
      if (auto why = checkOrder(s)) return why;
    }
    std::vector<std::size_t> all(d_.size());
    std::iota(all.begin(), all.end(), 0);
    return checkPoints(all);
  }

  // Only what involves the segments at the given vertices.
  std::optional<std::string> checkAround(const std::vector<std::size_t>& vertices) const {
    std::set<std::size_t> focus;
    for (std::size_t v : vertices) {
      if (v >= 1 && d_.drawn(v - 1)) focus.insert(v - 1);
      if (v + 1 < d_.size() && d_.drawn(v)) focus.insert(v);
    }
    if (auto why = checkPoints(vertices)) return why;
    for (std::size_t f : focus) {
      for (std::size_t t = 0; t + 1 < d_.size(); ++t) {
        if (t == f || !d_.drawn(t)) continue;
        if (auto why = checkPair(std::min(f, t), std::max(f, t))) return why;
      }
    }
    std::set<int> labels;
    for (std::size_t f : focus) {
      for (int q : passesOn(f)) labels.insert(g_[static_cast<std::size_t>(q)].label);
    }
    for (int c : labels) {
      if (auto why = checkCrossing(c)) return why;
    }
    for (std::size_t f : focus) {
      if (auto why = checkOrder(f)) return why;
    }
    return std::nullopt;
  }

 private:
  std::array<double, 4> endsKey(std::size_t s) const {
    std::array<double, 2> a{d_.pts[s].x(), d_.pts[s].y()}, b{d_.pts[s + 1].x(), d_.pts[s + 1].y()};
    if (b < a) std::swap(a, b);
    return {a[0], a[1], b[0], b[1]};
  }
  double xmin(std::size_t s) const { return std::min(d_.pts[s].x(), d_.pts[s + 1].x()); }
  double xmax(std::size_t s) const { return std::max(d_.pts[s].x(), d_.pts[s + 1].x()); }
  double ymin(std::size_t s) const { return std::min(d_.pts[s].y(), d_.pts[s + 1].y()); }
  double ymax(std::size_t s) const { return std::max(d_.pts[s].y(), d_.pts[s + 1].y()); }

  std::string seg(std::size_t s) const { return "the connection " + d_.name[s] + " to " + d_.name[s + 1]; }

  std::vector<int> passesOn(std::size_t s) const {
    std::vector<int> out;
    if (d_.vertexPass[s] >= 0) out.push_back(d_.vertexPass[s]);
    if (d_.vertexPass[s + 1] >= 0) out.push_back(d_.vertexPass[s + 1]);
    out.insert(out.end(), d_.interiorPass[s].begin(), d_.interiorPass[s].end());
    return out;
  }

  // Segments that may hold pass q (drawn ones only).
  std::vector<std::size_t> carriers(std::size_t q) const {
    std::vector<std::size_t> out;
    if (d_.passVertex[q] >= 0) {
      const auto v = static_cast<std::size_t>(d_.passVertex[q]);
      if (v >= 1 && d_.drawn(v - 1)) out.push_back(v - 1);
      if (v + 1 < d_.size() && d_.drawn(v)) out.push_back(v);
    } else if (d_.passSegment[q] >= 0 && d_.drawn(static_cast<std::size_t>(d_.passSegment[q]))) {
      out.push_back(static_cast<std::size_t>(d_.passSegment[q]));
    }
    return out;
  }

  // True when every segment that may hold the passes of crossing c is drawn.
  bool complete(int c) const {
    for (std::size_t q : g_.positionsOf(c)) {
      if (d_.passVertex[q] >= 0) {
        const auto v = static_cast<std::size_t>(d_.passVertex[q]);
        if (!d_.known[v] || (v >= 1 && !d_.known[v - 1]) || (v + 1 < d_.size() && !d_.known[v + 1]))
          return false;
      } else if (!d_.drawn(static_cast<std::size_t>(d_.passSegment[q]))) {
        return false;
      }
    }
    return true;
  }

  // The point where the strands of crossing c meet: nullopt with a reason if they meet
  // nowhere or more than once.
  std::optional<EPoint> crossingPoint(int c, std::string* why) const {
    const auto pos = g_.positionsOf(c);
    if (d_.passVertex[pos[0]] >= 0 && d_.passVertex[pos[1]] >= 0) {
      return d_.exact[static_cast<std::size_t>(d_.passVertex[pos[0]])];
    }
    std::vector<EPoint> pts;
    for (std::size_t a : carriers(pos[0])) {
      for (std::size_t b : carriers(pos[1])) {
        const ESegment sa(d_.exact[a], d_.exact[a + 1]), sb(d_.exact[b], d_.exact[b + 1]);
        if (!CGAL::do_intersect(sa, sb)) continue;
        const auto x = CGAL::intersection(sa, sb);
        if (const EPoint* p = boost::get<EPoint>(&*x)) {
          if (std::find(pts.begin(), pts.end(), *p) == pts.end()) pts.push_back(*p);
        } else {
          *why = seg(a) + " overlaps " + seg(b) + " at crossing " + std::to_string(c);
          return std::nullopt;
        }
      }
    }
    if (pts.size() == 1) return pts.front();
    *why = "the two strands of crossing " + std::to_string(c) +
           (pts.empty() ? " do not meet" : " meet " + std::to_string(pts.size()) + " times");
    return std::nullopt;
  }

  std::optional<std::string> checkPair(std::size_t s, std::size_t t) const {
    if (t < s) std::swap(s, t);
    if (t == s + 1) {
      const EPoint &a = d_.exact[s], &b = d_.exact[s + 1], &c = d_.exact[s + 2];
      if (a == b || b == c) return seg(a == b ? s : t) + " has length zero";
      if (CGAL::collinear(a, b, c) && (a - b) * (c - b) > 0) return seg(s) + " folds back onto " + seg(t);
      return std::nullopt;
    }
    if (xmax(s) < xmin(t) || xmax(t) < xmin(s) || ymax(s) < ymin(t) || ymax(t) < ymin(s)) return std::nullopt;
    const ESegment a(d_.exact[s], d_.exact[s + 1]), b(d_.exact[t], d_.exact[t + 1]);
    if (!CGAL::do_intersect(a, b)) return std::nullopt;
    const auto x = CGAL::intersection(a, b);
    const EPoint* p = boost::get<EPoint>(&*x);
    if (!p) {
      if (tolerate_ && coinciding_.count(s) && coinciding_.count(t) && endsKey(s) == endsKey(t))
        return std::nullopt;
      return seg(s) + " overlaps " + seg(t);
    }
    for (int q : passesOn(s)) {
      for (int r : passesOn(t)) {
        if (q == r || g_[static_cast<std::size_t>(q)].label != g_[static_cast<std::size_t>(r)].label)
          continue;
        std::string why;
        const auto cp = crossingPoint(g_[static_cast<std::size_t>(q)].label, &why);
        if (!cp) return why;
        if (*cp == *p) return std::nullopt;
      }
    }
    return seg(s) + " crosses " + seg(t) + " near (" + num(CGAL::to_double(p->x())) + ", " +
           num(CGAL::to_double(p->y())) + "), where the code has no crossing";
  }

  // The rays of the strand of pass q leaving point x (a string end adds the ray it
  // would continue along, as the paper trims the first and last links).
  bool rays(std::size_t q, const EPoint& x, std::vector<EVector>* out) const {
    for (std::size_t s : carriers(q)) {
      for (std::size_t w : {s, s + 1}) {
        if (d_.exact[w] != x) continue;
        std::vector<EVector> r;
        if (w >= 1) r.push_back(d_.exact[w - 1] - x);
        if (w + 1 < d_.size()) r.push_back(d_.exact[w + 1] - x);
        if (r.size() == 1) r.push_back(-r[0]);
        out->insert(out->end(), r.begin(), r.end());
        return true;
      }
    }
    for (std::size_t s : carriers(q)) {
      if (ESegment(d_.exact[s], d_.exact[s + 1]).has_on(x)) {
        const EVector v = d_.exact[s + 1] - d_.exact[s];
        out->push_back(v);
        out->push_back(-v);
        return true;
      }
    }
    return false;
  }

  std::optional<std::string> checkCrossing(int c) const {
    if (!complete(c)) return std::nullopt;
    if (tolerate_ && touching_.count(c)) return std::nullopt;
    std::string why;
    const auto x = crossingPoint(c, &why);
    if (!x) return why;
    const auto pos = g_.positionsOf(c);
    std::vector<EVector> r1, r2;
    if (!rays(pos[0], *x, &r1) || !rays(pos[1], *x, &r2)) {
      return "crossing " + std::to_string(c) + " is not on its strands (internal)";
    }
    std::vector<std::pair<EVector, int>> all;
    for (const auto& r : r1) all.emplace_back(r, 1);
    for (const auto& r : r2) all.emplace_back(r, 2);
    std::sort(all.begin(), all.end(),
              [](const auto& a, const auto& b) { return angleLess(a.first, b.first); });
    bool ok = true;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const auto& a = all[i];
      const auto& b = all[(i + 1) % all.size()];
      if (sameDirection(a.first, b.first) || a.second == b.second) ok = false;
    }
    if (ok) return std::nullopt;
    return "the strands " + pathName(g_, pos[0] == 0 ? 0 : pos[0] - 1) + "/" +
           pathName(g_, pos[1] == 0 ? 0 : pos[1] - 1) + " touch at crossing " + std::to_string(c) +
           " instead of crossing there";
  }

  // Two crossings inside one segment must come in string order.
  std::optional<std::string> checkOrder(std::size_t s) const {
    const auto& in = d_.interiorPass[s];
    if (in.size() < 2) return std::nullopt;
    std::string why;
    const auto x = crossingPoint(g_[static_cast<std::size_t>(in[0])].label, &why);
    const auto y = crossingPoint(g_[static_cast<std::size_t>(in[1])].label, &why);
    if (!x || !y) return why;
    if (CGAL::compare_distance_to_point(d_.exact[s], *x, *y) != CGAL::SMALLER) {
      return "the crossings inside " + seg(s) + " come in the wrong order";
    }
    return std::nullopt;
  }

  std::optional<std::string> checkPoints(const std::vector<std::size_t>& vertices) const {
    for (std::size_t v : vertices) {
      if (!d_.known[v]) continue;
      const auto it = at_.find({d_.pts[v].x(), d_.pts[v].y()});
      if (it == at_.end() || it->second.size() < 2) continue;
      const auto& same = it->second;
      const bool pairOfOneCrossing = same.size() == 2 && d_.vertexPass[same[0]] >= 0 &&
                                     d_.vertexPass[same[1]] >= 0 &&
                                     g_[static_cast<std::size_t>(d_.vertexPass[same[0]])].label ==
                                         g_[static_cast<std::size_t>(d_.vertexPass[same[1]])].label;
      if (!pairOfOneCrossing) {
        std::string who;
        for (std::size_t w : same) who += (who.empty() ? "" : ", ") + d_.name[w];
        return "the vertices " + who + " are placed at the same point (" + num(d_.pts[v].x()) + ", " +
               num(d_.pts[v].y()) + ")";
      }
    }
    return std::nullopt;
  }

  const GaussCode& g_;
  const Draft& d_;
  bool tolerate_;
  std::map<std::pair<double, double>, std::vector<std::size_t>> at_;
  std::set<std::size_t> coinciding_;
  std::set<int> touching_;
};

// ---------------------------------------------------------------------------------------
// Algorithm 1 (paper §3.2): exterior crossings and knot paths, from the code alone.

struct ExteriorResult {
  std::vector<std::size_t> paths;  // first passes of the exterior knot paths (the cycle)
  std::vector<int> crossings;      // ascending
};

std::optional<std::string> findExterior(const GaussCode& g, ExteriorResult* out,
                                        std::vector<std::string>* log) {
  const std::size_t n = g.size();
  const int k = g.crossingCount();
  std::vector<std::size_t> list;  // exterior knot path list, in insertion order
  std::set<std::size_t> inList;
  std::deque<std::size_t> queue;  // passes x^g
  std::vector<int> dsu(static_cast<std::size_t>(k) + 1);
  std::iota(dsu.begin(), dsu.end(), 0);
  std::function<int(int)> find = [&](int x) {
    return dsu[static_cast<std::size_t>(x)] == x
               ? x
               : dsu[static_cast<std::size_t>(x)] = find(dsu[static_cast<std::size_t>(x)]);
  };
  std::optional<std::vector<std::size_t>> cycle;

  auto joined = [&](std::size_t p) { return std::make_pair(g[p].label, g[p + 1].label); };
  // Step 8: the first exterior knot path that closes a cycle ends the search.
  auto addPath = [&](std::size_t p) {
    if (cycle || inList.count(p)) return;
    const auto [x, y] = joined(p);
    if (find(x) == find(y)) {
      // The cycle: the tree path from x to y plus p.
      std::map<int, std::vector<std::pair<int, std::size_t>>> adj;
      for (std::size_t e : list) {
        const auto [a, b] = joined(e);
        adj[a].emplace_back(b, e);
        adj[b].emplace_back(a, e);
      }
      std::map<int, std::pair<int, std::size_t>> parent;
      std::deque<int> bfs{x};
      parent[x] = {x, n};
      while (!bfs.empty()) {
        const int u = bfs.front();
        bfs.pop_front();
        for (const auto& [w, e] : adj[u]) {
          if (parent.count(w)) continue;
          parent[w] = {u, e};
          bfs.push_back(w);
        }
      }
      std::vector<std::size_t> c{p};
      for (int u = y; u != x; u = parent[u].first) c.push_back(parent[u].second);
      cycle = c;
    } else {
      dsu[static_cast<std::size_t>(find(x))] = find(y);
    }
    list.push_back(p);
    inList.insert(p);
  };
  auto inQueue = [&](int label) {
    return std::any_of(queue.begin(), queue.end(), [&](std::size_t q) { return g[q].label == label; });
  };
  auto listText = [&](const std::vector<std::size_t>& ps) {
    std::string s;
    for (std::size_t p : ps) s += (s.empty() ? "" : ", ") + pathName(g, p);
    return s;
  };
  auto queueText = [&]() {
    std::string s;
    for (std::size_t q : queue) s += (s.empty() ? "" : " ") + passName(g, q);
    return s.empty() ? std::string("empty") : s;
  };
  auto say = [&](const std::string& s) {
    if (log) log->push_back(s);
  };
  // Step 4: a label at both superscripts in the list leaves the queue.
  auto pruneQueue = [&]() {
    std::map<int, std::set<bool>> seen;
    for (std::size_t p : list) {
      seen[g[p].label].insert(g[p].over);
      seen[g[p + 1].label].insert(g[p + 1].over);
    }
    std::vector<int> gone;
    for (const auto& [label, sups] : seen) {
      if (sups.size() == 2 && inQueue(label)) gone.push_back(label);
    }
    if (gone.empty()) return;
    queue.erase(std::remove_if(queue.begin(), queue.end(),
                               [&](std::size_t q) {
                                 return std::find(gone.begin(), gone.end(), g[q].label) != gone.end();
                               }),
                queue.end());
    std::string s;
    for (int l : gone) s += (s.empty() ? "" : ", ") + std::to_string(l);
    say("step 4: " + s + " appear" + (gone.size() == 1 ? "s" : "") +
        " with both superscripts; queue: " + queueText());
  };

  // Steps 1–3: the knot paths at −1^a and −l^b.
  const std::size_t o1 = otherPass(g, 0), ol = otherPass(g, n - 1);
  std::vector<std::size_t> first, last;
  if (o1 >= 1) first.push_back(o1 - 1);
  if (o1 + 1 < n) first.push_back(o1);
  if (ol >= 1) last.push_back(ol - 1);
  if (ol + 1 < n) last.push_back(ol);
  for (std::size_t p : first) addPath(p);
  say("step 1: the knot paths at " + passName(g, o1) + ": " + listText(first));
  for (std::size_t p : last) addPath(p);
  say("step 2: the knot paths at " + passName(g, ol) + ": " + listText(last));
  // Crossings 1 and l are complete from the start: their exterior knot paths are the
  // ones just added (Lemma 6; Lemma 5 does not apply to them). So they are never queued,
  // and no other knot path to them is taken as exterior.
  auto endLabel = [&](int label) { return label == g[0].label || label == g[n - 1].label; };
  // s, t, p, q: the far ends of those knot paths (unsigned wrap-around drops missing ones).
  for (std::size_t q : {ol - 1, ol + 1, o1 - 1, o1 + 1}) {
    if (q >= n || endLabel(g[q].label)) continue;
    if (std::find(queue.begin(), queue.end(), q) == queue.end()) queue.push_back(q);
  }
  say("step 3: queue: " + queueText());
  pruneQueue();

  std::size_t pops = 0;
  while (!cycle && !queue.empty()) {
    if (++pops > 4 * n + 8) return "Algorithm 1 does not terminate (the queue keeps growing)";
    // Step 5.
    const std::size_t x = queue.front();
    queue.pop_front();
    const std::size_t po = otherPass(g, x);
    const bool hasU = po >= 1, hasV = po + 1 < n;
    const bool uIn = hasU && inQueue(g[po - 1].label);
    const bool vIn = hasV && inQueue(g[po + 1].label);
    std::string s = "step 5: pop " + passName(g, x) + "; " + passName(g, po) + " has previous " +
                    (hasU ? passName(g, po - 1) : std::string("none")) + " and next " +
                    (hasV ? passName(g, po + 1) : std::string("none"));
    std::vector<std::size_t> added;
    if (uIn || vIn) {
      // Step 6.
      if (uIn) added.push_back(po - 1);
      if (vIn) added.push_back(po);
      for (std::size_t p : added) addPath(p);
      s += "; step 6: in the queue, add " + listText(added);
    } else {
      // Step 7.
      // A crossing that already has its two exterior knot paths (Lemma 5) gets no third.
      auto complete = [&](int label) {
        if (endLabel(label)) return true;
        std::set<bool> sups;
        for (std::size_t p : list) {
          if (g[p].label == label) sups.insert(g[p].over);
          if (g[p + 1].label == label) sups.insert(g[p + 1].over);
        }
        return sups.size() == 2;
      };
      if (hasU && !complete(g[po - 1].label)) {
        queue.push_back(po - 1);
        added.push_back(po - 1);
      }
      if (hasV && !complete(g[po + 1].label)) {
        queue.push_back(po + 1);
        added.push_back(po);
      }
      for (std::size_t p : added) addPath(p);
      s += "; step 7: neither in the queue, add " + listText(added) + "; queue: " + queueText();
    }
    say(s);
    pruneQueue();
  }
  if (!cycle) {
    return "Algorithm 1 finds no cycle: the queue empties with exterior knot paths " + listText(list) +
           " (no Jordan curve, Lemma 1)";
  }
  std::vector<std::size_t> kept;
  for (std::size_t p : list) {
    if (std::find(cycle->begin(), cycle->end(), p) != cycle->end()) kept.push_back(p);
  }
  say("step 8: the cycle " + listText(kept) + " closes the exterior" +
      (kept.size() < list.size() ? "; the other knot paths are dropped" : ""));
  out->paths = kept;
  std::set<int> labels;
  for (std::size_t p : kept) {
    labels.insert(g[p].label);
    labels.insert(g[p + 1].label);
  }
  out->crossings.assign(labels.begin(), labels.end());
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------
// Algorithm 3's sector: the smallest arc of directions holding the given angles.

struct Sector {
  double from = 0;
  double span = 0;
};

Sector smallestSector(std::vector<double> angles) {
  for (double& a : angles) {
    a = std::fmod(a, 2 * kPi);
    if (a < 0) a += 2 * kPi;
  }
  std::sort(angles.begin(), angles.end());
  if (angles.size() == 1) return {angles[0], 0};
  double bestGap = -1;
  std::size_t bestAfter = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double next = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2 * kPi;
    const double gap = next - angles[i];
    if (gap > bestGap) {
      bestGap = gap;
      bestAfter = (i + 1) % angles.size();
    }
  }
  return {angles[bestAfter], 2 * kPi - bestGap};
}

}  // namespace

namespace {

// The construction, step by step; run() returns the reason when a step fails.
class PaperBuilder {
 public:
  PaperBuilder(const GaussCode& g, const PaperLayoutOptions& options, PaperLayoutTrace* trace)
      : g_(g), options_(options), trace_(trace) {}

  std::optional<std::string> run(std::vector<Eigen::Vector2d>* vertices) {
    const std::size_t n = g_.size();
    if (g_.crossingCount() < 2) return "the code has fewer than two crossings; there is nothing to place";
    for (std::size_t p = 0; p + 1 < n; ++p) {
      if (g_[p].label == g_[p + 1].label) {
        return "the knot path " + pathName(g_, p) + " joins crossing " + std::to_string(g_[p].label) +
               " to itself (a Reidemeister I kink), which no straight segment can draw";
      }
    }
    loc_.assign(static_cast<std::size_t>(g_.crossingCount()) + 1, Eigen::Vector2d::Zero());
    placed_.assign(loc_.size(), 0);
    draft_ = straightDraft(g_);

    if (auto why = algorithm1()) {
      algorithm1Failed_ = true;
      return why;
    }
    if (auto why = algorithm2()) return why;
    if (auto why = algorithm3()) return why;
    if (trace_) trace_->straightVertices = draft_.pts;
    Spec spec;
    if (auto why = lemma9(&spec)) return why;
    if (auto why = freeEnds(&spec)) return why;
    const auto d = buildDraft(g_, loc_, spec);
    if (!d) return "the chosen reroutings contradict each other (internal)";
    *vertices = d->pts;
    if (trace_) {
      for (PaperReroute r : spec.steps) {
        for (PaperExtensionPoint& e : r.extensions) e.point = d->pts[d->passIndex[e.pass]];
        if (r.kind == PaperRerouteKind::Midpoint) {
          for (std::size_t i = 0; i < spec.splits.size(); ++i) {
            if (spec.splits[i].pass == r.splitPath) r.midpoint = d->pts[d->splitVertex[i]];
          }
        }
        trace_->reroutes.push_back(r);
      }
      trace_->vertices = d->pts;
    }
    return std::nullopt;
  }

 private:
  // Algorithm 1 (paper §3.2): exterior crossings and exterior knot paths.
  std::optional<std::string> algorithm1() {
    ExteriorResult ext;
    if (auto why = findExterior(g_, &ext, trace_ ? &trace_->algorithm1Steps : nullptr)) return why;
    exteriorPaths_ = ext.paths;
    exteriorCrossings_ = ext.crossings;
    if (trace_) {
      for (std::size_t p : ext.paths) trace_->exteriorPaths.push_back({p, g_[p], g_[p + 1]});
      trace_->exteriorCrossings = ext.crossings;
    }
    return std::nullopt;
  }

  void place(int label, const Eigen::Vector2d& p) {
    loc_[static_cast<std::size_t>(label)] = p;
    placed_[static_cast<std::size_t>(label)] = 1;
    for (std::size_t q : g_.positionsOf(label)) draft_.set(q, p);
  }

  void unplace(int label) {
    placed_[static_cast<std::size_t>(label)] = 0;
    for (std::size_t q : g_.positionsOf(label)) draft_.unset(q);
  }

  // Algorithm 2 (paper §3.2): the exterior crossings on the unit circle, crossing 1 at
  // (−1, 0), then clockwise in steps of t = 2π/j along the exterior cycle. (Step 3 of the
  // paper reads "(cos(πt), sin(πt))"; with step 4's α − t this is the angle π − t.)
  std::optional<std::string> algorithm2() {
    std::vector<std::size_t> rest = exteriorPaths_;
    const std::size_t j = exteriorCrossings_.size();
    if (std::find(exteriorCrossings_.begin(), exteriorCrossings_.end(), 1) == exteriorCrossings_.end()) {
      return "Algorithm 2: crossing 1 is not on the exterior cycle found by Algorithm 1";
    }
    const double t = 2 * kPi / static_cast<double>(j);
    auto take = [&](int label) -> std::optional<int> {
      for (auto it = rest.begin(); it != rest.end(); ++it) {
        const int a = g_[*it].label, b = g_[*it + 1].label;
        if (a == label || b == label) {
          rest.erase(it);
          return a == label ? b : a;
        }
      }
      return std::nullopt;
    };
    auto put = [&](int label, double angle) {
      place(label, Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      if (trace_) {
        PaperPlacement pl;
        pl.label = label;
        pl.ring = 0;
        pl.radius = 1.0;
        pl.sectorFrom = angle;
        pl.point = loc_[static_cast<std::size_t>(label)];
        trace_->exterior.push_back(pl);
      }
    };
    double alpha = kPi;
    put(1, alpha);
    int p = 1;
    while (rest.size() > 1) {
      const auto q = take(p);
      if (!q)
        return "Algorithm 2: no exterior knot path continues the cycle at crossing " + std::to_string(p);
      if (placed_[static_cast<std::size_t>(*q)]) {
        return "Algorithm 2: the exterior cycle returns to crossing " + std::to_string(*q) + " early";
      }
      alpha -= t;
      put(*q, alpha);
      p = *q;
    }
    if (rest.size() != 1) return "Algorithm 2: the exterior cycle has fewer than two knot paths";
    {
      const int a = g_[rest[0]].label, b = g_[rest[0] + 1].label;
      if (!((a == p && b == 1) || (a == 1 && b == p))) {
        return "Algorithm 2: the exterior cycle does not close at crossing 1";
      }
    }
    // Lemma 7: the straight connections between exterior crossings meet only at crossings.
    if (auto why = DraftChecker(g_, draft_, true).checkAll()) return "Algorithm 2 (Lemma 7): " + *why;
    return std::nullopt;
  }

  // Algorithm 3 (paper §3.2): rings V_1, V_2, … of interior crossings, each crossing at
  // the midpoint of the chord a′b′ of the smallest sector aob holding the crossings of the
  // previous ring it joins, on the circle of radius 1/2^i. Lemma 8: each v may be pushed
  // out along ov by some ε ≥ 0 so that its connections meet nothing but crossings; the
  // ε are searched depth-first in placement order (an ε changes only the radius, so the
  // sectors are fixed before any is chosen).
  std::optional<std::string> algorithm3() {
    const int k = g_.crossingCount();
    std::vector<std::set<int>> adj(static_cast<std::size_t>(k) + 1);
    for (std::size_t p = 0; p + 1 < g_.size(); ++p) {
      adj[static_cast<std::size_t>(g_[p].label)].insert(g_[p + 1].label);
      adj[static_cast<std::size_t>(g_[p + 1].label)].insert(g_[p].label);
    }
    struct Slot {
      PaperPlacement pl;
      Eigen::Vector2d dir;
      double base = 0;
    };
    std::vector<Slot> slots;
    std::vector<Eigen::Vector2d> dirOf(loc_.size(), Eigen::Vector2d::Zero());
    std::vector<char> layered(loc_.size(), 0);
    for (int e : exteriorCrossings_) {
      dirOf[static_cast<std::size_t>(e)] = loc_[static_cast<std::size_t>(e)];
      layered[static_cast<std::size_t>(e)] = 1;
    }
    std::set<int> frontier(exteriorCrossings_.begin(), exteriorCrossings_.end());
    std::size_t count = exteriorCrossings_.size();
    for (int ring = 1; count < static_cast<std::size_t>(k); ++ring) {
      std::set<int> next;
      for (int f : frontier) {
        for (int w : adj[static_cast<std::size_t>(f)]) {
          if (!layered[static_cast<std::size_t>(w)]) next.insert(w);
        }
      }
      if (next.empty()) return "Algorithm 3: some crossings are joined to no placed crossing (internal)";
      const double r = std::ldexp(1.0, -ring);
      for (int v : next) {
        Slot sl;
        sl.pl.label = v;
        sl.pl.ring = ring;
        sl.pl.radius = r;
        std::vector<double> angles;
        for (int a : adj[static_cast<std::size_t>(v)]) {
          if (!frontier.count(a)) continue;
          sl.pl.anchors.push_back(a);
          const Eigen::Vector2d& da = dirOf[static_cast<std::size_t>(a)];
          angles.push_back(std::atan2(da.y(), da.x()));
        }
        const Sector sec = smallestSector(angles);
        sl.pl.sectorFrom = sec.from;
        sl.pl.sectorSpan = sec.span;
        const double beta = sec.from + sec.span / 2;
        sl.dir = Eigen::Vector2d(std::cos(beta), std::sin(beta));
        const double c = r * std::cos(sec.span / 2);
        sl.pl.chordMidpoint = c * sl.dir;
        // A sector wider than π has its chord midpoint behind o; the paper places v
        // "within aob", so we take the same distance along the bisector.
        sl.base = std::abs(c);
        dirOf[static_cast<std::size_t>(v)] = sl.dir;
        slots.push_back(sl);
      }
      for (int v : next) layered[static_cast<std::size_t>(v)] = 1;
      count += next.size();
      frontier = next;
    }

    static const double kEpsilons[] = {0.0, 1.0 / 16, 1.0 / 8, 1.0 / 4, 3.0 / 8, 1.0 / 2};
    const int nEps = static_cast<int>(sizeof(kEpsilons) / sizeof(kEpsilons[0]));
    std::vector<int> choice(slots.size(), -1);
    std::size_t i = 0, deepest = 0, tries = 0;
    std::string deepestWhy;
    while (i < slots.size()) {
      Slot& sl = slots[i];
      if (++choice[i] >= nEps) {
        unplace(sl.pl.label);
        choice[i] = -1;
        if (i == 0) break;
        --i;
        unplace(slots[i].pl.label);
        continue;
      }
      if (++tries > kPlacementBudget) {
        deepestWhy += " (the search over ε gives up after " + std::to_string(kPlacementBudget) + " tries)";
        break;
      }
      const double eps = kEpsilons[choice[i]];
      const Eigen::Vector2d pos = (sl.base + eps * sl.pl.radius) * sl.dir;
      if (!(pos.norm() > 0)) continue;
      place(sl.pl.label, pos);
      const auto ps = g_.positionsOf(sl.pl.label);
      if (auto why = DraftChecker(g_, draft_, true).checkAround({ps[0], ps[1]})) {
        if (i >= deepest) {
          deepest = i;
          deepestWhy = *why;
        }
        unplace(sl.pl.label);
        continue;
      }
      sl.pl.epsilon = eps;
      sl.pl.point = pos;
      ++i;
    }
    if (i < slots.size()) {
      const Slot& sl = slots[deepest];
      return "Algorithm 3 (ring V_" + std::to_string(sl.pl.ring) + ", crossing " +
             std::to_string(sl.pl.label) +
             ", Lemma 8): no ε perturbation along ov avoids an unwanted intersection: " + deepestWhy;
    }
    if (trace_) {
      for (const Slot& sl : slots) {
        if (static_cast<std::size_t>(sl.pl.ring) > trace_->rings.size()) trace_->rings.emplace_back();
        trace_->rings.back().push_back(sl.pl);
      }
    }
    if (auto why = DraftChecker(g_, draft_, true).checkAll()) return "Algorithm 3: " + *why;
    return std::nullopt;
  }

  // Distance from crossing `label` to the nearest other crossing.
  double spacing(int label) const {
    double best = 2.0;
    for (std::size_t c = 1; c < loc_.size(); ++c) {
      if (static_cast<int>(c) == label) continue;
      best = std::min(best, (loc_[c] - loc_[static_cast<std::size_t>(label)]).norm());
    }
    return best;
  }

  bool exteriorPath(std::size_t p) const {
    return std::find(exteriorPaths_.begin(), exteriorPaths_.end(), p) != exteriorPaths_.end();
  }

  // Two drawn segments with the same two end points, lowest first; nullopt if none.
  static std::optional<std::pair<std::size_t, std::size_t>> firstOverlap(const Draft& d) {
    std::map<std::array<double, 4>, std::size_t> seen;
    std::optional<std::pair<std::size_t, std::size_t>> best;
    for (std::size_t s = 0; s + 1 < d.size(); ++s) {
      std::array<double, 2> a{d.pts[s].x(), d.pts[s].y()}, b{d.pts[s + 1].x(), d.pts[s + 1].y()};
      if (b < a) std::swap(a, b);
      const std::array<double, 4> key{a[0], a[1], b[0], b[1]};
      const auto it = seen.find(key);
      if (it == seen.end()) {
        seen[key] = s;
      } else if (!best || it->second < best->first) {
        best = std::make_pair(it->second, s);
      }
    }
    return best;
  }

  // Lemma 9's reroutings of the second of two coinciding connections, in the order tried.
  std::vector<Spec> candidates(const Draft& d, std::size_t s, std::size_t t, const Spec& spec) const {
    std::vector<Spec> out;
    const std::size_t n = g_.size();
    if (d.vertexPass[s] < 0 || d.vertexPass[s + 1] < 0 || d.vertexPass[t] < 0 || d.vertexPass[t + 1] < 0)
      return out;
    const auto ps = static_cast<std::size_t>(d.vertexPass[s]);  // knot path (ps, ps + 1)
    const auto pt = static_cast<std::size_t>(d.vertexPass[t]);
    auto beyond = [&](std::size_t q, std::size_t partner) -> std::optional<std::size_t> {
      const std::size_t b = partner + 1 == q ? q + 1 : q - 1;  // wraps past 0 to a huge value
      if (b >= n) return std::nullopt;
      return b;
    };
    auto isEnd = [&](std::size_t q) { return q == 0 || q + 1 == n; };
    auto passOf = [&](std::size_t path, int label) { return g_[path].label == label ? path : path + 1; };
    auto partnerOf = [&](std::size_t path, std::size_t q) { return q == path ? path + 1 : path; };
    auto moved = [&](std::size_t q) {
      return std::any_of(spec.moves.begin(), spec.moves.end(), [&](const Move& m) { return m.pass == q; });
    };
    const int a = g_[ps].label, b = g_[ps + 1].label;
    static const double kLambdas[] = {1.0 / 4, 1.0 / 8, 1.0 / 16};

    if (options_.rerouting == PaperRerouting::Tight) {
      for (int j : {b, a}) {
        const int i = j == a ? b : a;
        const std::size_t js = passOf(ps, j), jt = passOf(pt, j);
        const std::size_t is = partnerOf(ps, js), it = partnerOf(pt, jt);
        const auto bs = beyond(js, is), bt = beyond(jt, it);
        const double sc = spacing(j);
        const bool sameFar = bs && bt && g_[*bs].label == g_[*bt].label;
        struct Plan {
          PaperRerouteKind kind;
          std::vector<std::pair<std::size_t, std::size_t>> moves;  // (pass, through)
        };
        std::vector<Plan> plans;
        // First case (k ≠ p): the second visit goes to j′ on the extension of pj.
        if (bt && !sameFar) plans.push_back({PaperRerouteKind::Extension, {{jt, *bt}}});
        if (bs && !sameFar) plans.push_back({PaperRerouteKind::Extension, {{js, *bs}}});
        // Second case: j′ on the extension of ij, j″ on the extension of kj.
        if (bt) plans.push_back({PaperRerouteKind::ExtensionPair, {{js, is}, {jt, *bt}}});
        if (bs) plans.push_back({PaperRerouteKind::ExtensionPair, {{js, *bs}, {jt, it}}});
        for (const Plan& plan : plans) {
          for (double lambda : kLambdas) {
            Spec c = spec;
            PaperReroute step;
            step.kind = plan.kind;
            step.a = i;
            step.b = j;
            step.paths = {ps, pt};
            bool ok = true;
            std::vector<std::size_t> endStubs;
            for (const auto& [q, through] : plan.moves) {
              if (moved(q)) ok = false;
              c.moves.push_back({q, through, lambda * sc});
              step.extensions.push_back({q, through, Eigen::Vector2d::Zero()});
              // A visit of j left at a string end must stay on the moved strand exactly;
              // instead the end gets its free stub now.
              const std::size_t other = q == js ? jt : js;
              const bool otherMoved = std::any_of(plan.moves.begin(), plan.moves.end(),
                                                  [&](const auto& m) { return m.first == other; });
              if (!otherMoved && isEnd(other) && !moved(other)) endStubs.push_back(other);
            }
            if (!ok) continue;
            c.steps.push_back(step);
            for (std::size_t e : endStubs) {
              const std::size_t nb = e == 0 ? 1 : n - 2;
              c.moves.push_back({e, nb, lambda * sc});
              PaperReroute stub;
              stub.kind = PaperRerouteKind::FreeEnd;
              stub.a = stub.b = g_[e].label;
              stub.extensions.push_back({e, nb, Eigen::Vector2d::Zero()});
              c.steps.push_back(stub);
            }
            out.push_back(std::move(c));
          }
        }
      }
    }
    // The loose bound: a vertex near the midpoint of the second connection (then the
    // first), outwards for an exterior knot path, inwards otherwise.
    static const double kSplitEps[] = {1.0 / 8, 1.0 / 4, 1.0 / 16};
    for (std::size_t path : {pt, ps}) {
      for (double eps : kSplitEps) {
        Spec c = spec;
        const bool outward = exteriorPath(path);
        c.splits.push_back({path, outward ? 1 + eps : 1 - eps});
        c.midpoints += 1;
        PaperReroute step;
        step.kind = PaperRerouteKind::Midpoint;
        step.a = a;
        step.b = b;
        step.paths = {ps, pt};
        step.splitPath = path;
        step.epsilon = outward ? eps : -eps;
        c.steps.push_back(step);
        out.push_back(std::move(c));
      }
    }
    return out;
  }

  // Depth-first over the overlaps, each rerouted by the first candidate that keeps the
  // drawing clean; backtracks when a later overlap cannot be rerouted.
  std::optional<Spec> search(const Spec& spec, std::size_t depth, std::size_t* nodes, std::string* why) {
    const auto d = buildDraft(g_, loc_, spec);
    if (!d) return std::nullopt;
    const auto ov = firstOverlap(*d);
    if (!ov) {
      if (auto w = DraftChecker(g_, *d, false).checkAll()) {
        if (why->empty()) *why = *w;
        return std::nullopt;
      }
      return spec;
    }
    if (depth > g_.size()) return std::nullopt;
    const std::string which = "the knot paths " +
                              pathName(g_, static_cast<std::size_t>(d->vertexPass[ov->first])) + " and " +
                              pathName(g_, static_cast<std::size_t>(d->vertexPass[ov->second])) + " coincide";
    bool any = false;
    std::string extWhy, midWhy;
    for (const Spec& c : candidates(*d, ov->first, ov->second, spec)) {
      if (++*nodes > kSearchBudget) {
        if (why->empty())
          *why = "the search over reroutings gives up after " + std::to_string(kSearchBudget) + " tries";
        return std::nullopt;
      }
      std::string& kindWhy = c.midpoints > spec.midpoints ? midWhy : extWhy;
      const auto d2 = buildDraft(g_, loc_, c);
      if (!d2) {
        if (kindWhy.empty()) kindWhy = "it would move a crossing twice";
        continue;
      }
      if (auto w = DraftChecker(g_, *d2, true).checkAll()) {
        if (kindWhy.empty()) kindWhy = *w;
        continue;
      }
      any = true;
      if (auto r = search(c, depth + 1, nodes, why)) return r;
    }
    if (!any && why->empty()) {
      *why = which + "; ";
      if (options_.rerouting == PaperRerouting::Tight) {
        *why += "the j'/j'' extension points fail (" +
                (extWhy.empty() ? std::string("none applies") : extWhy) + "); ";
      }
      *why += "the midpoint vertex fails (" + midWhy + ")";
    }
    return std::nullopt;
  }

  // Lemma 9 (paper §3.3): reroute connections that coincide.
  std::optional<std::string> lemma9(Spec* spec) {
    std::size_t nodes = 0;
    std::string why;
    auto found = search(Spec{}, 0, &nodes, &why);
    if (!found) return "Lemma 9: " + why;
    *spec = *found;
    return std::nullopt;
  }

  // The paper trims the first and last links so that the end crossings are the ends of
  // the polyline; the certificate wants the ends free, so each end crossing keeps a short
  // stub on the extension of its segment (no segment is added).
  std::optional<std::string> freeEnds(Spec* spec) {
    const std::size_t n = g_.size();
    static const double kLambdas[] = {1.0 / 2, 1.0 / 4, 1.0 / 8, 1.0 / 16};
    for (std::size_t e : {std::size_t{0}, n - 1}) {
      if (std::any_of(spec->moves.begin(), spec->moves.end(), [&](const Move& m) { return m.pass == e; }))
        continue;
      const std::size_t nb = e == 0 ? 1 : n - 2;
      std::string firstWhy;
      bool done = false;
      for (double lambda : kLambdas) {
        Spec c = *spec;
        c.moves.push_back({e, nb, lambda * spacing(g_[e].label)});
        const auto d = buildDraft(g_, loc_, c);
        if (!d) {
          if (firstWhy.empty()) firstWhy = "the end segment already holds a moved crossing";
          continue;
        }
        if (auto w = DraftChecker(g_, *d, false).checkAll()) {
          if (firstWhy.empty()) firstWhy = *w;
          continue;
        }
        PaperReroute stub;
        stub.kind = PaperRerouteKind::FreeEnd;
        stub.a = stub.b = g_[e].label;
        stub.extensions.push_back({e, nb, Eigen::Vector2d::Zero()});
        c.steps.push_back(stub);
        *spec = c;
        done = true;
        break;
      }
      if (!done) return "free end at crossing " + std::to_string(g_[e].label) + ": " + firstWhy;
    }
    return std::nullopt;
  }

  static constexpr std::size_t kSearchBudget = 20000;
  static constexpr std::size_t kPlacementBudget = 3000;

 public:
  // Algorithm 1's exterior knot paths (empty if it failed).
  const std::vector<std::size_t>& exteriorPaths() const { return exteriorPaths_; }
  // Whether the construction stopped in Algorithm 1.
  bool algorithm1Failed() const { return algorithm1Failed_; }

 private:
  bool algorithm1Failed_ = false;
  const GaussCode& g_;
  PaperLayoutOptions options_;
  PaperLayoutTrace* trace_;
  std::vector<Eigen::Vector2d> loc_;  // crossing positions, by label
  std::vector<char> placed_;
  Draft draft_;  // the straight drawing while crossings are placed
  std::vector<std::size_t> exteriorPaths_;
  std::vector<int> exteriorCrossings_;
};

// The exterior knot paths of the diagram itself (paper §2.2): knot paths with the exterior
// cell on exactly one side, read from the planar embedding (the trimmed end links lie
// in the exterior cell).
std::vector<std::size_t> trueExteriorPaths(const GaussCode& g, const DiagramEmbedding& e) {
  std::vector<std::size_t> out;
  for (std::size_t i = 1; i < g.size(); ++i) {
    const bool left = e.faceOf[2 * i] == e.outerFace, right = e.faceOf[2 * i + 1] == e.outerFace;
    if (left != right) out.push_back(i - 1);
  }
  return out;
}

// The failure message, naming Algorithm 1 when its exterior differs from the diagram's:
// the later steps then fail because of it.
std::string diagnose(const GaussCode& g, const DiagramEmbedding& e, std::vector<std::size_t> found,
                     const std::string& why, bool algorithm1Failed) {
  const std::vector<std::size_t> truth = trueExteriorPaths(g, e);
  auto text = [&](const std::vector<std::size_t>& ps) {
    std::string s;
    for (std::size_t p : ps) s += (s.empty() ? "" : ", ") + pathName(g, p);
    return s;
  };
  if (found.empty()) {
    if (!algorithm1Failed) return why;
    return why + "; the diagram's exterior knot paths are " + text(truth);
  }
  std::sort(found.begin(), found.end());
  if (found == truth) return why;
  std::vector<std::size_t> extra, missing;
  std::set_difference(found.begin(), found.end(), truth.begin(), truth.end(), std::back_inserter(extra));
  std::set_difference(truth.begin(), truth.end(), found.begin(), found.end(), std::back_inserter(missing));
  std::string s = "Algorithm 1 finds the wrong exterior: it takes " +
                  (extra.empty() ? "nothing extra" : text(extra)) + " and misses " +
                  (missing.empty() ? "nothing" : text(missing)) + " (the diagram's exterior knot paths are " +
                  text(truth) + "); the construction then stops at " + why;
  return s;
}

Json point(const Eigen::Vector2d& p) {
  Json a = Json::array();
  a.push(p.x());
  a.push(p.y());
  return a;
}

Json points(const std::vector<Eigen::Vector2d>& ps) {
  Json a = Json::array();
  for (const auto& p : ps) a.push(point(p));
  return a;
}

Json placement(const PaperPlacement& p) {
  Json o = Json::object();
  o.set("label", p.label);
  o.set("ring", p.ring);
  o.set("radius", p.radius);
  o.set("point", point(p.point));
  if (p.ring > 0) {
    Json anchors = Json::array();
    for (int a : p.anchors) anchors.push(a);
    o.set("anchors", anchors);
    o.set("sector_from", p.sectorFrom);
    o.set("sector_span", p.sectorSpan);
    o.set("chord_midpoint", point(p.chordMidpoint));
    o.set("epsilon", p.epsilon);
  } else {
    o.set("angle", p.sectorFrom);
  }
  return o;
}

}  // namespace

std::string paperRerouteKindName(PaperRerouteKind kind) {
  switch (kind) {
    case PaperRerouteKind::Extension:
      return "extension";
    case PaperRerouteKind::ExtensionPair:
      return "extension-pair";
    case PaperRerouteKind::Midpoint:
      return "midpoint";
    case PaperRerouteKind::FreeEnd:
      return "free-end";
  }
  return "?";
}

Result<Diagram> layoutPaper(const GaussCode& code, PaperLayoutTrace* trace) {
  return layoutPaper(code, PaperLayoutOptions{}, trace);
}

Result<Diagram> layoutPaper(const GaussCode& code, const PaperLayoutOptions& options,
                            PaperLayoutTrace* trace) {
  const GaussCode g = code.normalized();
  if (trace) *trace = PaperLayoutTrace{};
  std::vector<Eigen::Vector2d> vertices;
  PaperBuilder builder(g, options, trace);
  if (auto why = builder.run(&vertices)) {
    // A code with no diagram is bad input, whatever step noticed it.
    const auto emb = embedDiagram(g);
    if (!emb.ok()) {
      if (trace) trace->failure = emb.error().message;
      return emb.error();
    }
    const std::string msg = diagnose(g, *emb, builder.exteriorPaths(), *why, builder.algorithm1Failed());
    if (trace) trace->failure = msg;
    return Error::refused(kFails + msg);
  }
  auto d = certifyDiagram(g, vertices, "paper");
  if (!d.ok()) {
    const std::string msg =
        "paper layout: the construction passed its exact checks but the certificate rejects it: " +
        d.error().message;
    if (trace) trace->failure = msg;
    return Error::internal(msg);
  }
  return d;
}

Json paperTraceJson(const PaperLayoutTrace& t) {
  Json o = Json::object();
  Json steps = Json::array();
  for (const auto& s : t.algorithm1Steps) steps.push(s);
  o.set("algorithm1_steps", steps);
  Json paths = Json::array();
  for (const auto& p : t.exteriorPaths) {
    Json e = Json::object();
    e.set("pass", p.pass);
    e.set("from", formatPass(p.from, Notation::Paper));
    e.set("to", formatPass(p.to, Notation::Paper));
    paths.push(e);
  }
  o.set("exterior_paths", paths);
  Json ext = Json::array();
  for (int c : t.exteriorCrossings) ext.push(c);
  o.set("exterior_crossings", ext);
  Json placed = Json::array();
  for (const auto& p : t.exterior) placed.push(placement(p));
  o.set("exterior", placed);
  Json rings = Json::array();
  for (const auto& ring : t.rings) {
    Json r = Json::array();
    for (const auto& p : ring) r.push(placement(p));
    rings.push(r);
  }
  o.set("rings", rings);
  o.set("straight_vertices", points(t.straightVertices));
  Json reroutes = Json::array();
  for (const auto& r : t.reroutes) {
    Json e = Json::object();
    e.set("kind", paperRerouteKindName(r.kind));
    e.set("a", r.a);
    e.set("b", r.b);
    Json ps = Json::array();
    for (std::size_t p : r.paths) ps.push(p);
    e.set("paths", ps);
    if (r.kind == PaperRerouteKind::Midpoint) {
      e.set("split_path", r.splitPath);
      e.set("epsilon", r.epsilon);
      e.set("midpoint", point(r.midpoint));
    } else {
      Json xs = Json::array();
      for (const auto& x : r.extensions) {
        Json xe = Json::object();
        xe.set("pass", x.pass);
        xe.set("through", x.through);
        xe.set("point", point(x.point));
        xs.push(xe);
      }
      e.set("extensions", xs);
    }
    reroutes.push(e);
  }
  o.set("reroutes", reroutes);
  o.set("vertices", points(t.vertices));
  o.set("segments", t.vertices.empty() ? 0 : t.vertices.size() - 1);
  o.set("failure", t.failure);
  return o;
}

}  // namespace knot::core
