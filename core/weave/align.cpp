#include "core/weave/align.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <unordered_map>

#include "core/weave/align_algorithm5.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/layout_balanced.hpp"

namespace knot::core {

namespace {

// The most crossings ALIGN puts on one line (docs/cli.md's limits): a longer straight
// stretch is declined before any work (Error::refused), since the joints' turns and the
// straightening grow quadratically with it (T(2,1001)'s 1 000 take about 15 s).
constexpr std::size_t kAlignMaxCrossings = 1000;

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using KPoint = K::Point_2;
// A base (vertex or face) with a time stamp: CGAL then orders handles by creation rather
// than by address. The constraint hierarchy keeps sets of handle pairs, and address order
// made ALIGN's result depend on the state of the heap (what the process did before).
template <class Base>
class TimeStamped : public Base {
 public:
  using Has_timestamp = CGAL::Tag_true;
  template <class Tds2>
  struct Rebind_TDS {
    using Other = TimeStamped<typename Base::template Rebind_TDS<Tds2>::Other>;
  };
  using Base::Base;
  std::size_t time_stamp() const { return stamp_; }
  void set_time_stamp(const std::size_t& s) { stamp_ = s; }

 private:
  std::size_t stamp_ = std::size_t(-1);
};

using Vb = TimeStamped<CGAL::Triangulation_vertex_base_with_info_2<int, K>>;
using Fb = TimeStamped<CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag>;
using Ct = CGAL::Constrained_triangulation_plus_2<Cdt>;
using VH = Ct::Vertex_handle;
using FH = Ct::Face_handle;
using Cid = Ct::Constraint_id;

// The stretch of string through a weaving sequence: passes lo..hi of the code.
struct Stretch {
  std::size_t lo = 0, hi = 0;
  std::vector<int> aligned, unaligned;
};

// The longest start of the sequence (in removal order) whose stretch of string does not
// cross itself (stretchIsSimple): a straight line cannot. The stretch grows one removal
// pass at a time, each tested in O(log k) on the code's PassIndex.
Stretch sequenceStretch(const WeaveResult& w, int seq) {
  Stretch s;
  const auto& labels = w.sequences[static_cast<std::size_t>(seq)];
  const PassIndex index(w.code.passes());
  std::size_t j = labels.empty() ? 0 : 1;
  std::size_t lo = w.code.size(), hi = 0;
  if (!labels.empty()) lo = hi = index.removalPass(labels[0], w.end);
  while (j < labels.size()) {
    const std::size_t p = index.removalPass(labels[j], w.end);
    const std::size_t nlo = std::min(lo, p), nhi = std::max(hi, p);
    if (!index.simple(nlo, nhi)) break;
    lo = nlo;
    hi = nhi;
    ++j;
  }
  s.aligned.assign(labels.begin(), labels.begin() + static_cast<long>(j));
  s.unaligned.assign(labels.begin() + static_cast<long>(j), labels.end());
  s.lo = lo;
  s.hi = hi;
  return s;
}

// Position along the polyline: segment index plus parameter.
double along(const PassSite& p) { return static_cast<double>(p.segment) + p.t; }

KPoint exactPoint(const Eigen::Vector2d& p) { return KPoint(p.x(), p.y()); }

KPoint exactAt(const std::vector<Eigen::Vector2d>& v, double u) {
  const std::size_t s = static_cast<std::size_t>(std::floor(u));
  const K::FT t(u - static_cast<double>(s));
  const KPoint a = exactPoint(v[s]), b = exactPoint(v[s + 1]);
  return KPoint(a.x() + (b.x() - a.x()) * t, a.y() + (b.y() - a.y()) * t);
}

// Where the straight stretch begins and ends along the string: halfway between the first
// (last) pass of the stretch and the vertex or pass before (after) it. A pass within
// rounding of a vertex (layouts put crossings at vertices) counts as at that vertex.
std::array<double, 2> stretchEnds(const Diagram& d, const Stretch& s) {
  const double eps = 1e-9;
  auto effective = [&](std::size_t i) {
    const double u = along(d.passes[i]);
    const double r = std::round(u);
    return std::abs(u - r) < eps ? r : u;
  };
  const double first = effective(s.lo), last = effective(s.hi);
  double prev = std::ceil(first) - 1;  // the vertex before the first pass
  if (s.lo > 0) prev = std::max(prev, effective(s.lo - 1));
  double next = std::floor(last) + 1;  // the vertex after the last pass
  if (s.hi + 1 < d.passes.size()) next = std::min(next, effective(s.hi + 1));
  return {(prev + first) / 2, (last + next) / 2};
}

// Checks that every pass of the stretch lies on a segment of vertices begin..end.
bool passesOnStretch(const Diagram& d, const Stretch& s, std::size_t begin, std::size_t end) {
  for (std::size_t i = s.lo; i <= s.hi; ++i) {
    const PassSite& p = d.passes[i];
    if (p.atVertex() ? (p.segment < begin || p.segment > end) : (p.segment < begin || p.segment >= end))
      return false;
  }
  return true;
}

// A candidate result: the polyline and where its straight stretch is.
struct Candidate {
  std::vector<Eigen::Vector2d> vertices;
  std::size_t begin = 0, end = 0;
};

// Least quality a rearranged diagram must keep: exact predicates accept any positive
// clearance, but the lift and the drawing need room.
struct Quality {
  double clearance = 0;  // DiagramQuality::minClearance
  double angleDeg = 0;   // DiagramQuality::minCrossingAngleDeg
};

// Certifies a candidate and checks that the stretch's passes stay on its straight part
// and that it keeps at least quality `least`.
Result<Diagram> certifyCandidate(const GaussCode& code, const Candidate& c, const Stretch& s, Quality least = {}) {
  auto d = certifyDiagram(code, c.vertices, "aligned");
  if (!d) return d;
  if (d->quality.minClearance < least.clearance || d->quality.minCrossingAngleDeg < least.angleDeg)
    return Error::internal("align: the rearranged diagram is too tight");
  if (!passesOnStretch(d.value(), s, c.begin, c.end))
    return Error::internal("align: a weft crossing left the straight stretch");
  return d;
}

// The point of each crossing (index label − 1), at its over pass.
std::vector<Eigen::Vector2d> crossingPoints(const Diagram& d) {
  std::vector<Eigen::Vector2d> p(static_cast<std::size_t>(d.code.crossingCount()));
  for (std::size_t i = 0; i < d.passes.size(); ++i) p[static_cast<std::size_t>(d.code[i].label - 1)] = d.passPoint(i);
  return p;
}

// Deletes bend vertices while the certificate accepts the result and the stretch keeps its
// crossings (towards Lemma 18's 2k − 1 segments). Its two ends stay, so it stays straight.
// The quality may fall to half of what it was, but not below 10⁻³ of clearance and 5°;
// readable, not below 0.02 and 20°, and no crossing may move by more than 0.02 of the
// diameter (a deleted bend at a crossing slides it along the other strand: crossings on
// the drag line then bunch up). Sweeps from the string's end to its start until nothing
// goes; each deletion is decided by the certificate's tests on what it changes
// (VertexDeletion), which decide as certifyCandidate on the whole polyline would.
Result<Diagram> simplify(const GaussCode& code, Candidate& c, const Stretch& s, Diagram d, bool readable) {
  const Quality least =
      readable ? Quality{std::min(0.02, 0.5 * d.quality.minClearance), std::min(20.0, 0.5 * d.quality.minCrossingAngleDeg)}
               : Quality{std::min(1e-3, 0.5 * d.quality.minClearance), std::min(5.0, 0.5 * d.quality.minCrossingAngleDeg)};
  const std::vector<Eigen::Vector2d> where = crossingPoints(d);
  Eigen::AlignedBox2d box;
  for (const auto& v : d.vertices) box.extend(v);
  const double slack = 0.02 * box.diagonal().norm();
  auto keepsCrossings = [&](const Diagram& t) {
    const std::vector<Eigen::Vector2d> now = crossingPoints(t);
    for (std::size_t i = 0; i < now.size(); ++i)
      if ((now[i] - where[i]).norm() > slack) return false;
    return true;
  };
  if (c.vertices.size() < 3) return d;
  VertexDeletion del(d);
  const PassIndex passIndex(code.passes());
  // The stretch's ends, by their names in `d` (never deleted).
  const std::size_t begin = c.begin, end = c.end;
  auto onStretch = [&](std::size_t vertex, bool atVertex) {
    return atVertex ? vertex >= begin && vertex <= end : vertex >= begin && vertex < end;
  };
  bool any = false, changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = del.before(del.last()); i != del.first();) {
      const std::size_t prev = del.before(i);
      if (i != begin && i != end) {
        const auto t = del.tryDelete(i, least.clearance);
        bool ok = t.certified;
        if (ok && t.whole) {
          // Decided on the whole polyline: certifyCandidate's checks, on its indices.
          Candidate cand{del.vertices(), del.indexOf(begin), del.indexOf(end)};
          if (i < begin) --cand.begin;
          if (i < end) --cand.end;
          const Diagram& r = *t.whole;
          ok = !(r.quality.minClearance < least.clearance || r.quality.minCrossingAngleDeg < least.angleDeg) &&
               passesOnStretch(r, s, cand.begin, cand.end) && (!readable || keepsCrossings(r));
        } else if (ok) {
          ok = !(t.minDistance / t.diameter < least.clearance) && !(t.minCrossingAngleDeg < least.angleDeg);
          for (const auto& m : t.moved) {
            if (m.index >= s.lo && m.index <= s.hi && !onStretch(m.vertex, m.t == 0.0)) ok = false;
          }
          if (ok && readable) {
            // A crossing's point is at its later pass (crossingPoints).
            for (const auto& m : t.moved) {
              const int label = code[m.index].label;
              const auto pos = passIndex.positions(label);
              if (m.index == pos[1] && (m.point - where[static_cast<std::size_t>(label - 1)]).norm() > slack) ok = false;
            }
          }
        }
        if (ok) {
          del.commit();
          changed = any = true;
        }
      }
      i = prev;
    }
  }
  if (!any) return d;
  c.vertices = del.vertices();
  c.begin = del.indexOf(begin);
  c.end = del.indexOf(end);
  auto r = certifyCandidate(code, c, s, least);
  if (!r) return Error::internal("align: the simplified diagram failed its certificate: " + r.error().message);
  return r;
}

// The embedding-preserving straightening: a constrained triangulation of the diagram, a
// frame around it and a chord (extension, stretch of string, extension) from frame to
// frame; the chord is mapped onto a straight segment, the frame onto a circle, and every
// other vertex by Tutte's barycentric map, which embeds each half (a triangulated convex
// polygon). The diagram is the image of its segments under this homeomorphism.
class Straightener {
 public:
  Straightener(const Diagram& d, const Stretch& s, double penalty) : d_(d), s_(s), penalty_(penalty) {}

  Result<Candidate> run() {
    if (auto err = buildPolyline()) return *err;
    buildFrame();
    for (std::size_t i = 0; i + 1 < ev_.size(); ++i) strCids_.push_back(ct_.insert_constraint(ev_[i], ev_[i + 1]));
    frameCid_ = ct_.insert_constraint(frame_.begin(), frame_.end(), true);
    vB_ = findVertex(ev_[iB_]);
    vBp_ = findVertex(ev_[iBp_]);
    if (vB_ == VH() || vBp_ == VH()) return Error::internal("align: the stretch's ends are not in the triangulation");
    auto e2 = route(vBp_);
    if (!e2) return e2.error();
    ext2_ = ct_.insert_constraint(e2->begin(), e2->end());
    hasExt2_ = true;
    auto e1 = route(vB_);
    if (!e1) return e1.error();
    ext1_ = ct_.insert_constraint(e1->begin(), e1->end());
    hasExt1_ = true;
    if (auto err = splitChordEdges()) return *err;
    return place();
  }

 private:
  enum Tag { kString = 1, kStretch = 2, kFrame = 4, kExt = 8 };
  using Key = std::pair<const void*, const void*>;
  static Key key(VH a, VH b) {
    const void* x = &*a;
    const void* y = &*b;
    return x < y ? Key{x, y} : Key{y, x};
  }

  std::optional<Error> buildPolyline() {
    const auto ends = stretchEnds(d_, s_);
    const std::size_t n = d_.vertices.size();
    std::vector<std::pair<double, KPoint>> pts;
    for (std::size_t i = 0; i < n; ++i) pts.emplace_back(static_cast<double>(i), exactPoint(d_.vertices[i]));
    pts.emplace_back(ends[0], exactAt(d_.vertices, ends[0]));
    pts.emplace_back(ends[1], exactAt(d_.vertices, ends[1]));
    std::stable_sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (pts[i].first == ends[0]) iB_ = i;
      if (pts[i].first == ends[1]) iBp_ = i;
      ev_.push_back(pts[i].second);
    }
    for (std::size_t i = 0; i + 1 < ev_.size(); ++i)
      if (ev_[i] == ev_[i + 1]) return Error::internal("align: the stretch's end falls on a vertex");
    return std::nullopt;
  }

  void buildFrame() {
    Eigen::Vector2d lo = d_.vertices[0], hi = lo;
    for (const auto& p : d_.vertices) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    center_ = (lo + hi) / 2;
    radius_ = std::max(1e-3, (hi - lo).norm() * 0.75 + 1e-3);
    const int n = 24;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      frame_.emplace_back(center_.x() + radius_ * std::cos(a), center_.y() + radius_ * std::sin(a));
    }
  }

  VH findVertex(const KPoint& p) {
    for (auto v = ct_.finite_vertices_begin(); v != ct_.finite_vertices_end(); ++v)
      if (v->point() == p) return v;
    return VH();
  }

  // Tags of every constrained edge, from the constraints through it.
  std::map<Key, int> tags() const {
    std::map<Key, int> t;
    auto mark = [&](Cid cid, int tag) {
      VH prev;
      for (auto it = ct_.vertices_in_constraint_begin(cid); it != ct_.vertices_in_constraint_end(cid); ++it) {
        if (prev != VH()) t[key(prev, *it)] |= tag;
        prev = *it;
      }
    };
    for (std::size_t i = 0; i < strCids_.size(); ++i)
      mark(strCids_[i], i >= iB_ && i < iBp_ ? kStretch : kString);
    mark(frameCid_, kFrame);
    if (hasExt1_) mark(ext1_, kExt);
    if (hasExt2_) mark(ext2_, kExt);
    return t;
  }

  // A path from `from` to the frame through the triangles, crossing as few strands as it
  // can and never the stretch or another extension: from `from`, through the centroids of
  // the triangles and the midpoints of the edges crossed, to the midpoint of a frame edge.
  Result<std::vector<KPoint>> route(VH from) {
    const auto tag = tags();
    // Vertices already on the chord (the stretch, the other extension): a route that runs
    // along them would leave pockets between them that the straight chord flattens.
    std::set<const void*> onChord;
    for (const auto& [k, t] : tag) {
      if (t & (kStretch | kExt)) {
        onChord.insert(k.first);
        onChord.insert(k.second);
      }
    }
    auto touchesChord = [&](FH f) {
      for (int i = 0; i < 3; ++i)
        if (onChord.count(&*f->vertex(i))) return true;
      return false;
    };
    std::unordered_map<const void*, int> index;
    std::vector<FH> faces;
    for (auto f = ct_.finite_faces_begin(); f != ct_.finite_faces_end(); ++f) {
      index[&*f] = static_cast<int>(faces.size());
      faces.push_back(f);
    }
    std::vector<double> dist(faces.size(), 1e300);
    std::vector<int> parent(faces.size(), -1), parentEdge(faces.size(), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    auto fc = ct_.incident_faces(from), done = fc;
    do {
      const FH f = fc;
      if (!ct_.is_infinite(f)) {
        const int i = index[&*f];
        dist[static_cast<std::size_t>(i)] = 0;
        q.push({0, i});
      }
    } while (++fc != done);
    int goal = -1, goalEdge = -1;
    while (!q.empty()) {
      auto [dv, fi] = q.top();
      q.pop();
      if (dv > dist[static_cast<std::size_t>(fi)]) continue;
      const FH f = faces[static_cast<std::size_t>(fi)];
      bool reached = false;
      for (int e = 0; e < 3 && !reached; ++e) {
        auto it = tag.find(key(f->vertex(Ct::ccw(e)), f->vertex(Ct::cw(e))));
        const int t = it == tag.end() ? 0 : it->second;
        if (t & kFrame) {
          goal = fi;
          goalEdge = e;
          reached = true;
        }
      }
      if (reached) break;
      for (int e = 0; e < 3; ++e) {
        const FH g = f->neighbor(e);
        if (ct_.is_infinite(g)) continue;
        auto it = tag.find(key(f->vertex(Ct::ccw(e)), f->vertex(Ct::cw(e))));
        const int t = it == tag.end() ? 0 : it->second;
        if (t & (kStretch | kExt)) continue;
        const double w = ((t & kString) ? 1.0 : 1e-3) + (touchesChord(g) ? penalty_ : 0.0);
        const int gi = index[&*g];
        if (dv + w < dist[static_cast<std::size_t>(gi)]) {
          dist[static_cast<std::size_t>(gi)] = dv + w;
          parent[static_cast<std::size_t>(gi)] = fi;
          parentEdge[static_cast<std::size_t>(gi)] = e;
          q.push({dv + w, gi});
        }
      }
    }
    if (goal < 0) return Error::internal("align: no route from the stretch to the frame");
    std::vector<int> chain;
    for (int f = goal; f >= 0; f = parent[static_cast<std::size_t>(f)]) chain.push_back(f);
    std::reverse(chain.begin(), chain.end());
    auto centroid = [](FH f) {
      return CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    };
    auto midpoint = [](FH f, int e) {
      return CGAL::midpoint(f->vertex(Ct::ccw(e))->point(), f->vertex(Ct::cw(e))->point());
    };
    std::vector<KPoint> pts = {from->point(), centroid(faces[static_cast<std::size_t>(chain[0])])};
    for (std::size_t i = 1; i < chain.size(); ++i) {
      const int pf = chain[i - 1], e = parentEdge[static_cast<std::size_t>(chain[i])];
      pts.push_back(midpoint(faces[static_cast<std::size_t>(pf)], e));
      pts.push_back(centroid(faces[static_cast<std::size_t>(chain[i])]));
    }
    pts.push_back(midpoint(faces[static_cast<std::size_t>(goal)], goalEdge));
    return pts;
  }

  // The chord's vertices in order, from the frame through the stretch to the frame.
  std::vector<VH> chord() const {
    std::vector<VH> c;
    auto add = [&c](VH v) {
      if (c.empty() || c.back() != v) c.push_back(v);
    };
    std::vector<VH> e1(ct_.vertices_in_constraint_begin(ext1_), ct_.vertices_in_constraint_end(ext1_));
    for (auto it = e1.rbegin(); it != e1.rend(); ++it) add(*it);
    for (std::size_t i = iB_; i < iBp_; ++i)
      for (auto it = ct_.vertices_in_constraint_begin(strCids_[i]); it != ct_.vertices_in_constraint_end(strCids_[i]); ++it)
        add(*it);
    for (auto it = ct_.vertices_in_constraint_begin(ext2_); it != ct_.vertices_in_constraint_end(ext2_); ++it) add(*it);
    return c;
  }

  // An edge between two chord vertices that are not neighbours on the chord would fall
  // onto the straight chord; split it (a Steiner point at its midpoint) until none is left.
  std::optional<Error> splitChordEdges() {
    for (int round = 0; round < 10000; ++round) {
      const std::vector<VH> c = chord();
      std::unordered_map<const void*, long> pos;
      for (std::size_t i = 0; i < c.size(); ++i) pos[&*c[i]] = static_cast<long>(i);
      std::optional<KPoint> split;
      auto bad = [&](VH a, VH b) {
        auto pa = pos.find(&*a), pb = pos.find(&*b);
        return pa != pos.end() && pb != pos.end() && std::labs(pa->second - pb->second) != 1;
      };
      for (auto e = ct_.finite_edges_begin(); e != ct_.finite_edges_end() && !split; ++e) {
        const VH a = e->first->vertex(Ct::ccw(e->second)), b = e->first->vertex(Ct::cw(e->second));
        if (bad(a, b)) split = CGAL::midpoint(a->point(), b->point());
      }
      // The string's own pieces too, as the constraints list them.
      for (std::size_t i = 0; i < strCids_.size() && !split; ++i) {
        VH prev;
        for (auto it = ct_.vertices_in_constraint_begin(strCids_[i]); it != ct_.vertices_in_constraint_end(strCids_[i]) && !split; ++it) {
          if (prev != VH() && bad(prev, *it)) {
            split = CGAL::midpoint(prev->point(), (*it)->point());
          }
          prev = *it;
        }
      }
      if (!split) return std::nullopt;
      ct_.insert(*split);
    }
    return Error::internal("align: could not separate the chord from the triangulation");
  }

  Result<Candidate> place() {
    const std::vector<VH> c = chord();
    std::vector<VH> fr(ct_.vertices_in_constraint_begin(frameCid_), ct_.vertices_in_constraint_end(frameCid_));
    if (fr.size() > 1 && fr.front() == fr.back()) fr.pop_back();
    // Index every vertex; fixed ones get their new place.
    int n = 0;
    for (auto v = ct_.finite_vertices_begin(); v != ct_.finite_vertices_end(); ++v) v->info() = n++;
    std::vector<Eigen::Vector2d> pos(static_cast<std::size_t>(n));
    std::vector<bool> fixed(static_cast<std::size_t>(n), false);
    // Chord: on y = 0 from -R to R; the stretch gets more room than the extensions.
    std::set<const void*> stretchSet;
    for (std::size_t i = iB_; i < iBp_; ++i)
      for (auto it = ct_.vertices_in_constraint_begin(strCids_[i]); it != ct_.vertices_in_constraint_end(strCids_[i]); ++it)
        stretchSet.insert(&**it);
    std::vector<double> cum(c.size(), 0);
    for (std::size_t i = 1; i < c.size(); ++i) {
      const bool inStretch = stretchSet.count(&*c[i - 1]) && stretchSet.count(&*c[i]);
      cum[i] = cum[i - 1] + (inStretch ? 4.0 : 1.0);
    }
    const double R = 1.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const int id = c[i]->info();
      pos[static_cast<std::size_t>(id)] = {-R + 2 * R * cum[i] / cum.back(), 0.0};
      fixed[static_cast<std::size_t>(id)] = true;
    }
    // Frame: on a circle, the chord's ends at angles pi and 0, the rest spread evenly.
    const auto o1 = std::find(fr.begin(), fr.end(), c.front()), o2 = std::find(fr.begin(), fr.end(), c.back());
    if (o1 == fr.end() || o2 == fr.end()) return Error::internal("align: the chord does not end on the frame");
    std::rotate(fr.begin(), o1, fr.end());
    const std::size_t k2 = static_cast<std::size_t>(std::find(fr.begin(), fr.end(), c.back()) - fr.begin());
    for (std::size_t i = 0; i < fr.size(); ++i) {
      double a;
      if (i <= k2) a = M_PI + M_PI * static_cast<double>(i) / static_cast<double>(k2);
      else a = M_PI * static_cast<double>(i - k2) / static_cast<double>(fr.size() - k2);
      const int id = fr[i]->info();
      if (i != 0 && i != k2) pos[static_cast<std::size_t>(id)] = {R * std::cos(a), R * std::sin(a)};
      fixed[static_cast<std::size_t>(id)] = true;
    }
    // Tutte: every free vertex at the average of its neighbours.
    std::vector<int> freeIndex(static_cast<std::size_t>(n), -1);
    int nf = 0;
    for (int i = 0; i < n; ++i)
      if (!fixed[static_cast<std::size_t>(i)]) freeIndex[static_cast<std::size_t>(i)] = nf++;
    if (nf > 0) {
      std::vector<Eigen::Triplet<double>> trip;
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nf, 2);
      for (auto v = ct_.finite_vertices_begin(); v != ct_.finite_vertices_end(); ++v) {
        const int fi = freeIndex[static_cast<std::size_t>(v->info())];
        if (fi < 0) continue;
        auto w = ct_.incident_vertices(v), done = w;
        double deg = 0;
        do {
          const VH wh = w;
          if (ct_.is_infinite(wh)) continue;
          deg += 1;
          const int wi = w->info();
          const int wf = freeIndex[static_cast<std::size_t>(wi)];
          if (wf >= 0) trip.emplace_back(fi, wf, -1.0);
          else rhs.row(fi) += pos[static_cast<std::size_t>(wi)].transpose();
        } while (++w != done);
        trip.emplace_back(fi, fi, deg);
      }
      Eigen::SparseMatrix<double> A(nf, nf);
      A.setFromTriplets(trip.begin(), trip.end());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
      if (solver.info() != Eigen::Success) return Error::internal("align: Tutte system is singular");
      const Eigen::MatrixXd x = solver.solve(rhs);
      for (int i = 0; i < n; ++i) {
        const int fi = freeIndex[static_cast<std::size_t>(i)];
        if (fi >= 0) pos[static_cast<std::size_t>(i)] = x.row(fi).transpose();
      }
    }
    for (int i = 0; i < n; ++i) {
      if (freeIndex[static_cast<std::size_t>(i)] >= 0 && std::abs(pos[static_cast<std::size_t>(i)].y()) < 1e-13 * R)
        return Error::internal("align: the straightening flattened a vertex onto the chord");
    }
    for (auto f = ct_.finite_faces_begin(); f != ct_.finite_faces_end(); ++f) {
      const Eigen::Vector2d a = pos[static_cast<std::size_t>(f->vertex(0)->info())],
                            b = pos[static_cast<std::size_t>(f->vertex(1)->info())],
                            cc = pos[static_cast<std::size_t>(f->vertex(2)->info())];
      const double area = (b - a).x() * (cc - a).y() - (b - a).y() * (cc - a).x();
      if (!(area > 0)) return Error::internal("align: the straightening folded a triangle");
    }
    // The string: the images of the constraint vertices along each of its segments.
    Candidate out;
    for (std::size_t i = 0; i < strCids_.size(); ++i) {
      if (i == iB_) out.begin = out.vertices.empty() ? 0 : out.vertices.size() - 1;
      bool first = true;
      for (auto it = ct_.vertices_in_constraint_begin(strCids_[i]); it != ct_.vertices_in_constraint_end(strCids_[i]); ++it) {
        if (!first || out.vertices.empty()) out.vertices.push_back(pos[static_cast<std::size_t>((*it)->info())]);
        first = false;
      }
      if (i + 1 == iBp_) out.end = out.vertices.size() - 1;
    }
    // Scale back to the size of the input diagram.
    for (auto& p : out.vertices) p = center_ + radius_ * p;
    return out;
  }

  const Diagram& d_;
  const Stretch& s_;
  double penalty_ = 5;  // extra cost of a route through a triangle touching the chord
  std::vector<KPoint> ev_;  // the string with the stretch's two ends inserted
  std::size_t iB_ = 0, iBp_ = 0;
  std::vector<KPoint> frame_;
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double radius_ = 1;
  Ct ct_;
  std::vector<Cid> strCids_;
  Cid frameCid_, ext1_, ext2_;
  bool hasExt1_ = false, hasExt2_ = false;
  VH vB_, vBp_;
};

// Step 5 of Algorithm 5: heights. The stretch lies at z = 0, so its weft crossings are on
// one 3D line; at every other pass the over strand is at +h and the under strand at -h.
Result<Lift> liftAligned(const Diagram& d, std::size_t begin, std::size_t end, double h) {
  std::vector<double> passZ(d.passes.size(), 0);
  auto onStretch = [&](std::size_t i) {
    const PassSite& p = d.passes[i];
    return p.atVertex() ? (p.segment >= begin && p.segment <= end) : (p.segment >= begin && p.segment < end);
  };
  for (std::size_t i = 0; i < d.passes.size(); ++i) passZ[i] = onStretch(i) ? 0.0 : (d.code[i].over ? h : -h);
  std::map<std::size_t, std::vector<std::size_t>> inner;  // segment -> passes inside it
  std::map<std::size_t, std::size_t> atVertex;
  for (std::size_t i = 0; i < d.passes.size(); ++i) {
    if (d.passes[i].atVertex()) atVertex[d.passes[i].segment] = i;
    else inner[d.passes[i].segment].push_back(i);
  }
  std::vector<Eigen::Vector3d> v;
  for (std::size_t s = 0; s < d.vertices.size(); ++s) {
    auto a = atVertex.find(s);
    const double z = a == atVertex.end() ? 0.0 : passZ[a->second];
    v.emplace_back(d.vertices[s].x(), d.vertices[s].y(), z);
    auto it = inner.find(s);
    if (it == inner.end()) continue;
    auto list = it->second;
    std::sort(list.begin(), list.end(), [&](std::size_t x, std::size_t y) { return d.passes[x].t < d.passes[y].t; });
    for (std::size_t i : list) {
      const Eigen::Vector2d p = d.passPoint(i);
      v.emplace_back(p.x(), p.y(), passZ[i]);
    }
  }
  return certifyLift(d, v, "aligned");
}

}  // namespace

// Algorithm 5 (paper §5.4): ALIGN.
Result<AlignedDiagram> alignDiagram(const Diagram& diagram, const WeaveResult& weave, const AlignOptions& options) {
  if (!diagram.certified) return Error::input("align: the diagram is not certified");
  if (diagram.code != weave.code) return Error::input("align: the diagram shows another code than the weaving");
  if (options.sequence < 0 || options.sequence >= weave.regrasps())
    return Error::input("align: no weaving sequence " + std::to_string(options.sequence) + " (m = " +
                        std::to_string(weave.regrasps()) + ")");
  const Stretch s = sequenceStretch(weave, options.sequence);
  if (s.aligned.size() > kAlignMaxCrossings)
    return Error::refused("align: the weaving sequence puts " + std::to_string(s.aligned.size()) +
                          " crossings on the line; ALIGN aligns at most " + std::to_string(kAlignMaxCrossings));

  AlignedDiagram out;
  out.sequence = options.sequence;
  out.aligned = s.aligned;
  out.unaligned = s.unaligned;
  out.segmentBound = 2 * weave.code.crossingCount() - 1;

  Candidate cand;
  std::optional<Diagram> result;
  if (options.tryAlgorithm5) {
    // Algorithm 5 steps 1–4 (core/weave/align_algorithm5.hpp): joints at the exterior crossings
    // with the first extreme segment staying, or the last; else one chord (step 1 alone).
    // Accepted with a clearance of 10⁻³ of the diameter and crossing angles of 5°.
    for (const Algorithm5Options& o :
         {Algorithm5Options{true, false, false}, Algorithm5Options{true, false, true}, Algorithm5Options{true, true, false},
          Algorithm5Options{true, true, true}, Algorithm5Options{false, false, false}}) {
      auto a5 = algorithm5Layout(diagram, s.lo, s.hi, o);
      if (!a5) {
        if (out.algorithm5Error.empty()) out.algorithm5Error = a5.error().message;
        continue;
      }
      Candidate c{a5->diagram.vertices, a5->begin, a5->end};
      auto r = certifyCandidate(weave.code, c, s, Quality{1e-3, 5.0});
      if (!r) {
        if (out.algorithm5Error.empty()) out.algorithm5Error = "algorithm 5: " + r.error().message;
        continue;
      }
      cand = std::move(c);
      result = std::move(r.value());
      out.method = "algorithm5";
      out.extremeSegments = a5->extremeSegments;
      out.joints = a5->joints;
      out.connections = a5->connections;
      out.algorithm5Error.clear();
      break;
    }
  }
  if (!result) {
    // Routes that keep further from the chord if the first one leaves a pocket that the
    // barycentric map flattens.
    Result<Candidate> c = Error::internal("align: no straightening attempted");
    for (double penalty : {5.0, 50.0, 0.5, 500.0}) {
      c = Straightener(diagram, s, penalty).run();
      if (c) break;
    }
    if (!c) return c.error();
    cand = std::move(c.value());
    auto r = certifyCandidate(weave.code, cand, s);
    if (!r) return Error::internal("align: straightened diagram failed its certificate: " + r.error().message);
    result = std::move(r.value());
    out.method = "straightened";
  }
  if (options.readable) {
    // Spread the rearranged diagram out for reading: the balanced layout's relaxation with
    // the straight stretch pinned (relaxDiagram needs every crossing at a vertex; if it
    // refuses, or the result fails the checks below, the unrelaxed diagram is kept). Where
    // the stretch's vertices share one y exactly (a horizontal line), they may slide along
    // it, so it stays exactly straight; otherwise they stay put.
    bool level = true;
    for (std::size_t i = cand.begin; i <= cand.end; ++i) level = level && cand.vertices[i].y() == cand.vertices[cand.begin].y();
    std::vector<char> pinned(cand.vertices.size(), 0);
    for (std::size_t i = cand.begin; i <= cand.end; ++i) pinned[i] = level ? 2 : 1;
    if (auto relaxed = relaxDiagram(*result, pinned, options.relaxIterations)) {
      Candidate t = cand;
      t.vertices = relaxed->vertices;
      if (auto r = certifyCandidate(weave.code, t, s, Quality{1e-3, 5.0})) {
        cand = std::move(t);
        result = std::move(r.value());
      }
    }
  }
  if (options.simplify) {
    auto simplified = simplify(weave.code, cand, s, std::move(*result), options.readable);
    if (!simplified) return simplified.error();
    result = std::move(simplified).value();
  }

  // The stretch is straight: every vertex of it on the line through its two ends (for a
  // single crossing at a vertex, the line runs along the string's next segment).
  const Eigen::Vector2d a = cand.vertices[cand.begin],
                        b = cand.vertices[cand.end > cand.begin ? cand.end : cand.end + 1];
  for (std::size_t i = cand.begin; i <= cand.end; ++i) {
    const auto o = CGAL::orientation(KPoint(a.x(), a.y()), KPoint(b.x(), b.y()),
                                     KPoint(cand.vertices[i].x(), cand.vertices[i].y()));
    if (o != CGAL::COLLINEAR) return Error::internal("align: the stretch is not straight at vertex " + std::to_string(i));
  }
  double size = 0;
  for (const auto& p : cand.vertices) size = std::max(size, (p - cand.vertices[0]).norm());
  auto lift = liftAligned(*result, cand.begin, cand.end, options.height * std::max(size, 1e-9));
  if (!lift) return lift.error();

  result->method = "aligned";
  out.diagram = std::move(*result);
  out.lift = std::move(lift.value());
  out.stretchBegin = cand.begin;
  out.stretchEnd = cand.end;
  out.line = {Eigen::Vector3d(a.x(), a.y(), 0), Eigen::Vector3d(b.x(), b.y(), 0)};
  out.segments = out.diagram.segmentCount();
  return out;
}

}  // namespace knot::core
