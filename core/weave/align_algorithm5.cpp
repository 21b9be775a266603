#include "core/weave/align_algorithm5.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "core/diagram/certificate.hpp"

namespace knot::core {

namespace {

using Vec = Eigen::Vector2d;
using K = CGAL::Exact_predicates_exact_constructions_kernel;

constexpr double kPi = M_PI;

// Angle in (−π, π].
double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

// The diagram as a walk through nodes: every crossing of the stretch, and every crossing
// at a vertex, is one node that the walk visits twice (a vertex of both strands); every
// other walk entry is a node of its own.
struct Entry {
  int node = 0;
  bool stretch = false;  // a visit on the stretch (its crossings and, before step 1, its bends)
};

struct Work {
  std::vector<Vec> pos;
  std::vector<Entry> walk;
  // The stretch's points in string order: the nodes of its crossings (passes lo..hi) and,
  // where its bends may be joints too, of its bends.
  std::vector<int> points;

  int addNode(const Vec& p) {
    pos.push_back(p);
    return static_cast<int>(pos.size()) - 1;
  }
  const Vec& at(std::size_t w) const { return pos[static_cast<std::size_t>(walk[w].node)]; }
  // Walk index of crossing node c's visit on the stretch.
  std::size_t stretchVisit(int c) const {
    for (std::size_t w = 0; w < walk.size(); ++w)
      if (walk[w].node == c && walk[w].stretch) return w;
    return walk.size();
  }
  std::vector<Vec> polyline() const {
    std::vector<Vec> v;
    v.reserve(walk.size());
    for (std::size_t w = 0; w < walk.size(); ++w) v.push_back(at(w));
    return v;
  }
};

// Index of node c among the stretch's points, or −1.
int pointIndex(const Work& w, int c) {
  const auto it = std::find(w.points.begin(), w.points.end(), c);
  return it == w.points.end() ? -1 : static_cast<int>(it - w.points.begin());
}

// The vertex a pass sits at, counting one within rounding of it (layouts put crossings at
// vertices, some with a parameter of 1e-16), or none.
std::optional<std::size_t> vertexOf(const PassSite& p) {
  if (p.t <= 1e-9) return p.segment;
  if (p.t >= 1 - 1e-9) return p.segment + 1;
  return std::nullopt;
}

// The crossing point of `label`, rounded: the vertex where a pass sits at one, else the
// exact intersection of the two segments.
Result<Vec> crossingPoint(const Diagram& d, int label) {
  const auto at = d.code.positionsOf(label);
  const PassSite &a = d.passes[at[0]], &b = d.passes[at[1]];
  if (auto v = vertexOf(a)) return d.vertices[*v];
  if (auto v = vertexOf(b)) return d.vertices[*v];
  auto seg = [&](std::size_t i) {
    return K::Segment_2(K::Point_2(d.vertices[i].x(), d.vertices[i].y()),
                        K::Point_2(d.vertices[i + 1].x(), d.vertices[i + 1].y()));
  };
  const auto x = CGAL::intersection(seg(a.segment), seg(b.segment));
  const K::Point_2* p = x ? boost::get<K::Point_2>(&*x) : nullptr;
  if (!p) return Error::internal("algorithm 5: crossing " + std::to_string(label) + " is not a point");
  return Vec(CGAL::to_double(CGAL::exact(p->x())), CGAL::to_double(CGAL::exact(p->y())));
}

// The walk of `d` with the stretch's crossings as nodes (both of their visits); with
// `bends`, the stretch's bends are among its points too.
Result<Work> buildWork(const Diagram& d, std::size_t lo, std::size_t hi, bool bends) {
  Work w;
  std::map<int, int> nodeOf;  // label -> node
  for (std::size_t i = lo; i <= hi; ++i) {
    auto p = crossingPoint(d, d.code[i].label);
    if (!p) return p.error();
    nodeOf[d.code[i].label] = w.addNode(p.value());
    w.points.push_back(nodeOf[d.code[i].label]);
  }
  // A crossing at (or within rounding of) a vertex of one strand lies on the other
  // strand's segment only up to rounding, and rounded rotations would move it further
  // off. It becomes a node too, at the vertex.
  for (std::size_t i = 0; i < d.passes.size(); ++i) {
    const int label = d.code[i].label;
    if (!vertexOf(d.passes[i]) || nodeOf.count(label)) continue;
    auto p = crossingPoint(d, label);
    if (!p) return p.error();
    nodeOf[label] = w.addNode(p.value());
  }
  // Entries along the string: (position along it, node or −1 for a vertex, on the stretch).
  struct Item {
    double u;
    int node;
    bool stretch;
    std::size_t vertex;
  };
  std::vector<Item> items;
  const double uLo = static_cast<double>(d.passes[lo].segment) + d.passes[lo].t;
  const double uHi = static_cast<double>(d.passes[hi].segment) + d.passes[hi].t;
  for (std::size_t v = 0; v < d.vertices.size(); ++v) {
    const double u = static_cast<double>(v);
    items.push_back({u, -1, u > uLo && u < uHi, v});
  }
  for (std::size_t i = 0; i < d.passes.size(); ++i) {
    auto it = nodeOf.find(d.code[i].label);
    if (it == nodeOf.end()) continue;
    items.push_back({static_cast<double>(d.passes[i].segment) + d.passes[i].t, it->second, i >= lo && i <= hi, 0});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.u < b.u || (a.u == b.u && a.node >= 0 && b.node < 0);
  });
  // A crossing within rounding of a vertex (layouts put crossings at vertices) takes the
  // vertex's place.
  auto same = [](const Vec& p, const Vec& q) { return (p - q).norm() <= 1e-12 * (1 + p.norm()); };
  const int crossingNodes = static_cast<int>(w.pos.size());
  for (const Item& it : items) {
    const bool lastIsVertex = !w.walk.empty() && w.walk.back().node >= crossingNodes;
    if (it.node >= 0) {
      if (lastIsVertex && same(w.at(w.walk.size() - 1), w.pos[static_cast<std::size_t>(it.node)])) {
        w.walk.back() = {it.node, it.stretch};
        continue;
      }
      w.walk.push_back({it.node, it.stretch});
      continue;
    }
    const Vec p = d.vertices[it.vertex];
    if (!w.walk.empty() && !lastIsVertex && same(w.at(w.walk.size() - 1), p)) continue;
    w.walk.push_back({w.addNode(p), it.stretch});
  }
  for (int c : w.points)
    if (w.stretchVisit(c) == w.walk.size())
      return Error::internal("algorithm 5: a crossing of the stretch was lost in the walk");
  if (bends) {
    const std::size_t first = w.stretchVisit(w.points.front()), last = w.stretchVisit(w.points.back());
    w.points.clear();
    for (std::size_t i = first; i <= last; ++i)
      if (w.walk[i].stretch) w.points.push_back(w.walk[i].node);
  }
  return w;
}

// An arc of directions seen from a point: [start, start + len], len in [0, π].
struct Arc {
  double start = 0, len = 0;
};

// Directions from node `c` in which the drawing is seen, every segment of the walk giving
// the arc it subtends (a segment at c only its direction); `flip` = −1 mirrors the frame
// in y.
std::vector<Arc> coverage(const Work& w, int c, double flip) {
  const Vec o = w.pos[static_cast<std::size_t>(c)];
  auto angle = [&](const Vec& p) { return std::atan2(flip * (p.y() - o.y()), p.x() - o.x()); };
  std::vector<Arc> arcs;
  for (std::size_t i = 0; i + 1 < w.walk.size(); ++i) {
    const int a = w.walk[i].node, b = w.walk[i + 1].node;
    if (a == c && b == c) continue;
    if (a == c || b == c) {
      arcs.push_back({angle(w.pos[static_cast<std::size_t>(a == c ? b : a)]), 0});
      continue;
    }
    const double ta = angle(w.pos[static_cast<std::size_t>(a)]), tb = angle(w.pos[static_cast<std::size_t>(b)]);
    const double dt = wrap(tb - ta);
    arcs.push_back(dt >= 0 ? Arc{ta, dt} : Arc{tb, -dt});
  }
  return arcs;
}

// The open intervals of directions in (lo, hi) ⊂ (−π, π] that no arc covers.
std::vector<std::pair<double, double>> freeIntervals(const std::vector<Arc>& arcs, double lo, double hi) {
  std::vector<std::pair<double, double>> covered;
  for (const Arc& a : arcs) {
    const double s = wrap(a.start), e = s + a.len;
    if (e <= kPi) {
      covered.push_back({s, e});
    } else {
      covered.push_back({s, kPi});
      covered.push_back({-kPi, e - 2 * kPi});
    }
  }
  std::sort(covered.begin(), covered.end());
  std::vector<std::pair<double, double>> free;
  double cur = lo;
  for (const auto& [s, e] : covered) {
    if (e <= cur) continue;
    if (s > cur) free.push_back({cur, std::min(s, hi)});
    cur = std::max(cur, e);
    if (cur >= hi) break;
  }
  if (cur < hi) free.push_back({cur, hi});
  free.erase(std::remove_if(free.begin(), free.end(), [](const auto& f) { return f.second <= f.first; }), free.end());
  return free;
}

// Whether a ray from crossing node c reaches the outside of the drawing without meeting it:
// the crossing is on the outer face and sees it straight.
bool seesOutside(const Work& w, int c) { return !freeIntervals(coverage(w, c, 1.0), -kPi, kPi).empty(); }

// Steps 2–4 at one joint (paper §5.4, Algorithm 5). The stretch so far lies on the line
// y = y0 and reaches joint crossing J from −x; the next extreme segment leaves J towards
// the crossing `nextIndex`. In a local frame (J at the origin, mirrored so that the next
// segment leaves downwards, at angle −φ) the plane is cut by two rays from J: r_in in the
// inner angle (−π, −φ) between the two extreme segments, its bisector unless the rest of
// the stretch reaches round past it, and r_out on the outer side (−φ, π) in a direction
// that meets nothing (the crossing is exterior). Step 3: the sector from r_in to r_out,
// the part beyond the joint, turns by φ about J, so the next extreme segment continues
// the line (the paper's rotations about j and i are one rotation, j = i being the
// joint's crossing). If the cone [r_out, r_out + φ] is empty the turned part lands in it
// and meets nothing new; otherwise the certificate (`accept`) decides. Step 4: a gap of
// angle φ opens at r_in; each of the k connections (segments cut by r_in, one end fixed,
// one turned) is rerouted through one of k points equally spaced on the gap's mid-line
// (the normal to the line at J when r_in is the bisector), in the order of the cuts'
// distances to J, so the reroutes are nested and cross nothing. Returns k; an error if no
// choice of the rays is accepted.
Result<int> straightenJoint(Work& work, std::size_t jointIndex, std::size_t nextIndex, double y0, bool forward,
                            const std::function<bool(const Work&)>& accept) {
  const Work& w = work;
  const int J = w.points[jointIndex];
  const Vec o = w.pos[static_cast<std::size_t>(J)];
  const Vec b = w.pos[static_cast<std::size_t>(w.points[nextIndex])] - o;
  if (b.y() == 0 && b.x() > 0) return 0;  // straight already
  const double flip = b.y() < 0 ? 1.0 : -1.0;
  auto toLocal = [&](const Vec& p) { return Vec(p.x() - o.x(), flip * (p.y() - o.y())); };
  auto fromLocal = [&](const Vec& q) { return Vec(o.x() + q.x(), o.y() + flip * q.y()); };
  auto angleOf = [&](const Vec& p) {
    const Vec q = toLocal(p);
    return std::atan2(q.y(), q.x());
  };
  const double phi = -angleOf(w.pos[static_cast<std::size_t>(w.points[nextIndex])]);
  if (!(phi > 0 && phi < kPi)) return Error::internal("algorithm 5 step 2: the joint folds back on the line");
  auto isAfter = [&](std::size_t l) { return forward ? l > jointIndex : l < jointIndex; };
  // Candidates for r_in: the bisector of the inner angle, and halfway between the line
  // and the rest of the stretch where that reaches round past the bisector; each turned a
  // little if it meets a node.
  std::vector<double> nodeAngles;
  for (const Entry& e : w.walk) {
    const Vec& p = w.pos[static_cast<std::size_t>(e.node)];
    if (e.node != J && p != o) nodeAngles.push_back(angleOf(p));
  }
  double restLow = -phi;  // the lowest angle of the rest of the stretch
  for (std::size_t l = 0; l < w.points.size(); ++l)
    if (isAfter(l)) restLow = std::min(restLow, angleOf(w.pos[static_cast<std::size_t>(w.points[l])]));
  const double bisector = -(kPi + phi) / 2;
  std::vector<double> rins;
  for (double base : {bisector, restLow < bisector + 1e-9 ? (-kPi + restLow) / 2 : 1.0}) {
    if (base > 0) continue;
    const double play = 0.2 * std::min({phi, kPi + base, restLow - base});
    for (int tries = 0; tries <= 16; ++tries) {
      const double r = base + play * (tries % 2 ? 1 : -1) * ((tries + 1) / 2) / 8.0;
      bool clear = true;
      for (double a : nodeAngles) clear = clear && std::abs(wrap(a - r)) > 1e-7;
      if (clear) {
        rins.push_back(r);
        break;
      }
    }
  }
  // Candidates for r_out: free directions on the outer side, the widest interval first; in
  // one wide enough for the cone, the cone is centred in it.
  auto freeOuter = freeIntervals(coverage(w, J, flip), -phi, kPi);
  std::stable_sort(freeOuter.begin(), freeOuter.end(),
            [](const auto& x, const auto& y) { return x.second - x.first > y.second - y.first; });
  for (double rin : rins) {
    for (const auto& [g1, g2] : freeOuter) {
      const double room = g2 - g1 - phi;
      const double rout = room > 1e-6 ? g1 + room / 2 : (g1 + g2) / 2;
      auto beyond = [&](const Vec& p) {
        const double a = angleOf(p);
        return a > rin && a < rout;
      };
      // The stretch before the joint stays, the stretch after it turns with the sector.
      bool ok = true;
      for (std::size_t l = 0; l < w.points.size() && ok; ++l)
        if (l != jointIndex) ok = beyond(w.pos[static_cast<std::size_t>(w.points[l])]) == isAfter(l);
      if (!ok) continue;
      std::vector<char> moves(w.pos.size(), 0);
      for (std::size_t v = 0; v < w.pos.size(); ++v)
        moves[v] = static_cast<int>(v) != J && w.pos[v] != o && beyond(w.pos[v]);
      // The connections: segments with one end in the sector, cut where they meet r_in
      // (one that leaves through r_out instead rules this choice out).
      struct Cut {
        std::size_t entry;  // walk index of the segment's first end
        Vec q;              // where it meets r_in (local frame)
      };
      std::vector<Cut> cuts;
      const Vec ein(std::cos(rin), std::sin(rin));
      for (std::size_t i = 0; i + 1 < w.walk.size() && ok; ++i) {
        const int a = w.walk[i].node, c = w.walk[i + 1].node;
        if (a == J || c == J || moves[static_cast<std::size_t>(a)] == moves[static_cast<std::size_t>(c)]) continue;
        // pa + s (pc − pa) = t ein with s in (0, 1), t > 0.
        const Vec pa = toLocal(w.pos[static_cast<std::size_t>(a)]), pc = toLocal(w.pos[static_cast<std::size_t>(c)]);
        const Vec dpc = pc - pa;
        const double den = dpc.x() * ein.y() - dpc.y() * ein.x();
        const double s = den == 0 ? -1 : (pa.y() * ein.x() - pa.x() * ein.y()) / den;
        const Vec q = pa + s * dpc;
        ok = s > 0 && s < 1 && q.dot(ein) > 0;
        if (ok) cuts.push_back({i, q});
      }
      if (!ok) continue;
      // Step 3: the sector turns by φ about J (counter-clockwise in the local frame).
      Work t = w;
      const Eigen::Rotation2Dd rot(phi);
      for (std::size_t v = 0; v < t.pos.size(); ++v)
        if (moves[v]) t.pos[v] = fromLocal(rot * toLocal(t.pos[v]));
      // Step 4: k points equally spaced on the gap's mid-line, from the nearest cut's
      // distance to the farthest's, in the order of the cuts' distances to J; each
      // connection runs cut → its point → the turned cut.
      const std::size_t k = cuts.size();
      std::vector<std::size_t> order(k);
      for (std::size_t i = 0; i < k; ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return cuts[x].q.norm() < cuts[y].q.norm(); });
      // The mid-line is the normal to the line at J (x = x_J exactly) if the gap holds it,
      // as it does when r_in is near the bisector; else the gap's bisector.
      const bool normal = rin < -kPi / 2 - 1e-3 && rin + phi > -kPi / 2 + 1e-3;
      const Vec emid = normal ? Vec(0, -1) : Vec(std::cos(rin + phi / 2), std::sin(rin + phi / 2));
      std::vector<Vec> mid(k);
      for (std::size_t r = 0; r < k; ++r) {
        const double near = cuts[order.front()].q.norm(), far = cuts[order.back()].q.norm();
        const double depth = k == 1 ? near : near + (far - near) * static_cast<double>(r) / static_cast<double>(k - 1);
        mid[order[r]] = depth * emid;
      }
      for (std::size_t ci = k; ci-- > 0;) {  // from the back, so earlier walk indices stay
        const Cut& cut = cuts[ci];
        const bool firstMoves = moves[static_cast<std::size_t>(t.walk[cut.entry].node)] != 0;
        const int nFixed = t.addNode(fromLocal(cut.q)), nMid = t.addNode(fromLocal(mid[ci])),
                  nMoved = t.addNode(fromLocal(rot * cut.q));
        const std::vector<Entry> path = firstMoves
                                            ? std::vector<Entry>{{nMoved, false}, {nMid, false}, {nFixed, false}}
                                            : std::vector<Entry>{{nFixed, false}, {nMid, false}, {nMoved, false}};
        t.walk.insert(t.walk.begin() + static_cast<long>(cut.entry) + 1, path.begin(), path.end());
      }
      // The next extreme segment is on the line now, up to rounding: put it there exactly.
      for (std::size_t l = std::min(jointIndex, nextIndex); l <= std::max(jointIndex, nextIndex); ++l) {
        Vec& p = t.pos[static_cast<std::size_t>(t.points[l])];
        ok = ok && std::abs(p.y() - y0) <= 1e-9 * (1 + std::abs(p.x() - o.x()));
        p.y() = y0;
      }
      if (!ok || !accept(t)) continue;
      work = std::move(t);
      return static_cast<int>(k);
    }
  }
  return Error::internal("algorithm 5 step 3: no way to turn the stretch by " + std::to_string(phi * 180 / kPi) +
                         " degrees about its joint (point " + std::to_string(jointIndex + 1) + " of the stretch)" +
                         " without a new crossing (no free direction outside it, or the rest of the stretch in the way)");
}

}  // namespace

// Algorithm 5 (paper §5.4), steps 1–4, read as docs/weaving.md says.
Result<Algorithm5Layout> algorithm5Layout(const Diagram& d, std::size_t lo, std::size_t hi,
                                          const Algorithm5Options& options) {
  const bool fromEnd = options.fromEnd;
  auto built = buildWork(d, lo, hi, options.bendJoints);
  if (!built) return built.error();
  Work w = std::move(built.value());
  const std::size_t n = w.points.size();
  if (n == 0) return Error::internal("algorithm 5: the stretch has no crossing");
  Algorithm5Layout out;

  // Step 1's extreme segments end at the stretch's first and last crossings and at its
  // points (crossings; bends too if asked) that see the outside: the exterior crossings.
  std::vector<std::size_t> breaks = {0};
  for (std::size_t l = 1; l + 1 < n; ++l)
    if (options.joints && seesOutside(w, w.points[l])) breaks.push_back(l);
  breaks.push_back(n - 1);
  out.extremeSegments = static_cast<int>(breaks.size()) - 1;

  // Turn the diagram so the base extreme segment's chord is horizontal (line y = y0).
  const std::size_t baseFrom = fromEnd ? breaks.back() : breaks.front();
  const std::size_t baseTo = fromEnd ? breaks[breaks.size() - 2] : breaks[1];
  const Vec a = w.pos[static_cast<std::size_t>(w.points[baseFrom])];
  Vec bb = w.pos[static_cast<std::size_t>(w.points[baseTo])];
  if (n == 1) {
    // One crossing: the line runs along the string's segment after it (before it, at the
    // end of the string).
    const std::size_t v = w.stretchVisit(w.points[0]);
    if (w.walk.size() < 2) return Error::internal("algorithm 5: the string has one vertex");
    bb = v + 1 < w.walk.size() ? w.at(v + 1) : Vec(2 * a - w.at(v - 1));
  }
  const double angle = std::atan2(bb.y() - a.y(), bb.x() - a.x());
  const Eigen::Rotation2Dd turn(-angle);
  for (auto& p : w.pos) p = a + turn * (p - a);
  const double y0 = a.y();
  const bool forward = !fromEnd;  // the joints come after the base along the string

  // Step 1: each extreme segment's inner points move to their projections on its chord (a
  // crossing's other strand follows: the crossing is a vertex of both), and the stretch
  // runs straight between its points (the bends that are not points are dropped).
  const Work before = w;
  for (std::size_t s = 0; n > 1 && s + 1 < breaks.size(); ++s) {
    const Vec p = w.pos[static_cast<std::size_t>(w.points[breaks[s]])];
    const Vec q = w.pos[static_cast<std::size_t>(w.points[breaks[s + 1]])];
    const Vec u = q - p;
    const double len2 = u.squaredNorm();
    if (!(len2 > 0)) return Error::internal("algorithm 5 step 1: an extreme segment has no length");
    const bool onBase = std::min(baseFrom, baseTo) == breaks[s];
    double last = 0;
    for (std::size_t l = breaks[s] + 1; l < breaks[s + 1]; ++l) {
      Vec& c = w.pos[static_cast<std::size_t>(w.points[l])];
      const double t = (c - p).dot(u) / len2;
      if (!(t > last && t < 1)) return Error::internal("algorithm 5 step 1: projections onto a chord out of order");
      last = t;
      c = p + t * u;
      if (onBase) c.y() = y0;
    }
  }
  for (std::size_t l = std::min(baseFrom, baseTo); l <= std::max(baseFrom, baseTo); ++l)
    w.pos[static_cast<std::size_t>(w.points[l])].y() = y0;
  {
    const std::size_t first = w.stretchVisit(w.points.front()), last = w.stretchVisit(w.points.back());
    std::vector<Entry> kept;
    for (std::size_t i = 0; i < w.walk.size(); ++i) {
      const bool bend = i > first && i < last && w.walk[i].stretch && pointIndex(w, w.walk[i].node) < 0;
      if (!bend) kept.push_back(w.walk[i]);
    }
    w.walk = std::move(kept);
  }
  // Lemma 18's extra segment: a segment of the other strands joining two crossings of one
  // extreme segment would now lie on its chord. It gets a bend at its middle, off the
  // chord on the side away from where the stretch ran between them (a fraction f of its
  // length, the largest of a few that the certificate accepts).
  struct Overlap {
    std::size_t entry;  // walk index of the segment's first end
    Vec mid, off;       // its middle on the chord, the unit normal towards the bend
    double len;
  };
  std::vector<Overlap> overlaps;
  for (std::size_t i = 0; i + 1 < w.walk.size(); ++i) {
    if (w.walk[i].stretch && w.walk[i + 1].stretch) continue;
    const int la = pointIndex(w, w.walk[i].node), lb = pointIndex(w, w.walk[i + 1].node);
    if (la < 0 || lb < 0) continue;
    const auto lo2 = static_cast<std::size_t>(std::min(la, lb)), hi2 = static_cast<std::size_t>(std::max(la, lb));
    bool sameChord = false;
    for (std::size_t e = 0; e + 1 < breaks.size(); ++e) sameChord = sameChord || (breaks[e] <= lo2 && hi2 <= breaks[e + 1]);
    if (!sameChord) continue;
    // The side of the stretch between them in the diagram before step 1: the signed area of
    // the stretch from one to the other closed by the straight segment.
    const int na = w.points[lo2], nb = w.points[hi2];
    double area = 0;
    const std::size_t from = before.stretchVisit(na), to = before.stretchVisit(nb);
    for (std::size_t k = from; k < to; ++k) {
      const Vec& x = before.at(k);
      const Vec& y = before.at(k + 1);
      area += x.x() * y.y() - x.y() * y.x();
    }
    const Vec& x = before.at(to);
    const Vec& y = before.at(from);
    area += x.x() * y.y() - x.y() * y.x();
    const Vec pa = w.pos[static_cast<std::size_t>(na)], pb = w.pos[static_cast<std::size_t>(nb)];
    const Vec ab = pb - pa;
    // area > 0: the stretch ran on the right of pa → pb; the bend goes to its left.
    const Vec left = Vec(-ab.y(), ab.x()).normalized();
    overlaps.push_back({i, 0.5 * (pa + pb), area >= 0 ? left : Vec(-left), ab.norm()});
  }
  if (!overlaps.empty()) {
    bool placed = false;
    for (double f : {0.25, 0.125, 0.0625, 0.03125}) {
      Work t = w;
      for (std::size_t o = overlaps.size(); o-- > 0;) {
        const Overlap& ov = overlaps[o];
        t.walk.insert(t.walk.begin() + static_cast<long>(ov.entry) + 1, Entry{t.addNode(ov.mid + f * ov.len * ov.off), false});
      }
      if (!certifyDiagram(d.code, t.polyline(), "aligned")) continue;
      w = std::move(t);
      placed = true;
      break;
    }
    if (!placed) return Error::internal("algorithm 5 step 1: no room for the extra segments of Lemma 18");
  }
  auto certify = [&](const std::string& step) -> std::optional<Error> {
    auto r = certifyDiagram(d.code, w.polyline(), "aligned");
    if (!r) return Error::internal("algorithm 5 " + step + ": " + r.error().message);
    return std::nullopt;
  };
  if (auto e = certify("step 1")) return *e;

  // Steps 2–4 at each joint, walking away from the base.
  if (breaks.size() > 2) {
    std::vector<std::size_t> joints(breaks.begin() + 1, breaks.end() - 1);
    if (fromEnd) std::reverse(joints.begin(), joints.end());
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const auto it = std::find(breaks.begin(), breaks.end(), joints[j]);
      const std::size_t next = fromEnd ? *(it - 1) : *(it + 1);
      auto k = straightenJoint(w, joints[j], next, y0, forward, [&](const Work& t) {
        return certifyDiagram(d.code, t.polyline(), "aligned").ok();
      });
      if (!k) return k.error();
      ++out.joints;
      out.connections += k.value();
    }
  }
  for (int c : w.points) w.pos[static_cast<std::size_t>(c)].y() = y0;

  // Lead-ins: the string just before the first crossing and just after the last one gets
  // a vertex on the line (as far out as the certificate allows, up to half the way to the
  // next vertex), so the drag line starts and ends clear of the crossings.
  const double sense = w.pos[static_cast<std::size_t>(w.points.back())].x() <
                               w.pos[static_cast<std::size_t>(w.points.front())].x()
                           ? -1.0
                           : 1.0;  // one crossing: the line runs on along +x (above)
  for (bool atStart : {true, false}) {
    const std::size_t ci = w.stretchVisit(atStart ? w.points.front() : w.points.back());
    if (atStart ? ci == 0 : ci + 1 >= w.walk.size()) continue;
    const Vec c = w.at(ci), nb = w.at(atStart ? ci - 1 : ci + 1);
    const double outwards = (nb.x() - c.x()) * (atStart ? -sense : sense);
    const int nbNode = w.walk[atStart ? ci - 1 : ci + 1].node;
    const auto visits = std::count_if(w.walk.begin(), w.walk.end(), [&](const Entry& e) { return e.node == nbNode; });
    if (outwards > 0 && visits == 1 && std::abs(nb.y() - y0) <= 1e-12 * (1 + (nb - c).norm())) {
      // The string already runs on along the line (up to rounding): the stretch takes that
      // vertex in.
      Work t = w;
      t.pos[static_cast<std::size_t>(nbNode)].y() = y0;
      t.walk[atStart ? ci - 1 : ci + 1].stretch = true;
      if (certifyDiagram(d.code, t.polyline(), "aligned")) {
        w = std::move(t);
        continue;
      }
    }
    for (double frac : {0.5, 0.25, 0.125, 0.0625}) {
      const Vec e(c.x() + (atStart ? -sense : sense) * frac * (nb - c).norm(), y0);
      if (e == c) break;
      Work t = w;
      t.walk.insert(t.walk.begin() + static_cast<long>(atStart ? ci : ci + 1), Entry{t.addNode(e), true});
      if (!certifyDiagram(d.code, t.polyline(), "aligned")) continue;
      w = std::move(t);
      break;
    }
  }
  std::size_t begin = w.stretchVisit(w.points.front()), end = w.stretchVisit(w.points.back());
  if (begin > 0 && w.walk[begin - 1].stretch) --begin;
  if (end + 1 < w.walk.size() && w.walk[end + 1].stretch) ++end;
  auto r = certifyDiagram(d.code, w.polyline(), "aligned");
  if (!r) return Error::internal("algorithm 5: " + r.error().message);
  out.diagram = std::move(r.value());
  out.begin = begin;
  out.end = end;
  return out;
}

}  // namespace knot::core
