// The motion certificate: continuous collision check, length, and the final knot.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <map>
#include <sstream>

#include "core/diagram/certificate.hpp"
#include "core/motion/motion.hpp"
#include "core/diagram/polyline_geometry.hpp"

namespace knot::core {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

// Largest displacement of string material between two states, compared at equal arc
// length (the vertex count may change, as in follow-the-leader feeding).
// pointAtLength for increasing s, in linear time: `j` is where the last call ended.
Eigen::Vector3d pointAtLengthFrom(const std::vector<Eigen::Vector3d>& chain, const std::vector<double>& cum, double s,
                                  std::size_t& j) {
  if (s <= 0) return chain.front();
  if (s >= cum.back()) return chain.back();
  while (j < cum.size() && cum[j] <= s) ++j;  // the first arc length above s, as upper_bound finds it
  const double seg = cum[j] - cum[j - 1];
  const double u = seg > 0 ? (s - cum[j - 1]) / seg : 0.0;
  return (1 - u) * chain[j - 1] + u * chain[j];
}

// Arc lengths at each vertex into `cum` (cumulativeLengths, without allocating anew).
void arcLengths(const std::vector<Eigen::Vector3d>& chain, std::vector<double>& cum) {
  cum.resize(chain.size());
  if (chain.empty()) return;
  cum[0] = 0;
  for (std::size_t i = 1; i < chain.size(); ++i) cum[i] = cum[i - 1] + (chain[i] - chain[i - 1]).norm();
}

// Buffers maxDisplacement reuses.
struct DisplacementScratch {
  std::vector<double> params;
};

// One past `bound`: a squared distance above it has its root above `bound` (the factor
// covers the rounding of the square and of the root).
double squaredBound(double bound) {
  return std::isfinite(bound) ? bound * bound * (1 + 1e-12) : std::numeric_limits<double>::infinity();
}

// The largest distance between string material of chains a and b (arc lengths ca, cb at
// their vertices). The root of the largest squared distance is the largest distance, bit
// for bit (the root is correctly rounded and never decreasing), so one root is taken.
// With a finite `bound` the caller only compares the value with it: a value above `bound`
// where the largest distance is above it, else a value within it (not always the exact
// one); with an infinite `bound` the exact value.
//
// Chains of as many vertices are first compared vertex by vertex: with v the largest
// distance of vertices of one index and `shift` the largest difference of their arc
// lengths, the largest distance lies within v ± shift (the material at arc length s of a
// chain is within |s - s'| of its material at s', and at ca[i] it is a[i]). Only where
// that leaves the comparison with `bound` open (within a margin for the rounding) is the
// material compared at every arc length of both.
// `vertexFirst` false: every arc length at once (the same decisions; for the suite).
double maxDisplacement(const std::vector<Eigen::Vector3d>& a, const std::vector<double>& ca,
                       const std::vector<Eigen::Vector3d>& b, const std::vector<double>& cb, double bound,
                       DisplacementScratch& w, bool vertexFirst = true) {
  const double stop = squaredBound(bound);
  double m2 = 0;
  if (vertexFirst && std::isfinite(bound) && a.size() == b.size() && !a.empty()) {
    double shift = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      m2 = std::max(m2, (a[i] - b[i]).squaredNorm());
      shift = std::max(shift, std::abs(ca[i] - cb[i]));
    }
    // Every coordinate of either chain is within its length of its first vertex.
    const double scale = std::max(a[0].cwiseAbs().maxCoeff() + ca.back(), b[0].cwiseAbs().maxCoeff() + cb.back());
    const double v = std::sqrt(m2), slack = 1e-9 * scale + 1e-9 * shift;
    if ((v + shift + slack) * (1 + 1e-9) <= bound) return v;       // within it
    if ((v - shift - slack) * (1 - 1e-9) > bound) return v;        // above it
    m2 = 0;
  }
  if (ca == cb) {
    // Vertices at the same arc lengths (fixed links): the material at a vertex's arc
    // length is that vertex in both, and between vertices both are linear.
    for (std::size_t i = 0; i < a.size(); ++i)
      if ((m2 = std::max(m2, (a[i] - b[i]).squaredNorm())) > stop) break;
    return std::sqrt(m2);
  }
  w.params.resize(ca.size() + cb.size());
  std::merge(ca.begin(), ca.end(), cb.begin(), cb.end(), w.params.begin());
  std::size_t ja = 0, jb = 0;
  for (double s : w.params)
    if ((m2 = std::max(m2, (pointAtLengthFrom(a, ca, s, ja) - pointAtLengthFrom(b, cb, s, jb)).squaredNorm())) > stop)
      break;
  return std::sqrt(m2);
}

// Largest displacement of a finger between two states (fingers matched by id).
double fingerMaxDisplacement(const MotionState& a, const MotionState& b) {
  double m = 0;
  const auto &fa = a.fingers, &fb = b.fingers;
  // The usual case, in linear time: the same fingers in the same order, ids increasing.
  bool aligned = fa.size() == fb.size();
  for (std::size_t i = 0; aligned && i < fa.size(); ++i)
    aligned = fa[i].id == fb[i].id && (i == 0 || fa[i - 1].id < fa[i].id);
  if (aligned) {
    for (std::size_t i = 0; i < fa.size(); ++i) m = std::max(m, (fa[i].pos - fb[i].pos).squaredNorm());
    return std::sqrt(m);  // the largest distance, as in maxDisplacement
  }
  std::multimap<int, Eigen::Vector3d> byId;
  for (const FingerState& f : fb) byId.emplace(f.id, f.pos);
  for (const FingerState& f : fa) {
    auto [lo, hi] = byId.equal_range(f.id);
    for (auto it = lo; it != hi; ++it) m = std::max(m, (f.pos - it->second).norm());
  }
  return m;
}

using Chain = std::vector<Eigen::Vector3d>;

// Distance between segments i < j of the chain counted by the self-clearance test: only
// the parts of the two segments at least minGap apart along the string ("non-adjacent
// parts"); +inf if there are none.
double nonAdjacentDistance(const Chain& c, const std::vector<double>& cum, std::size_t i, std::size_t j,
                           double minGap) {
  const double gap = cum[j] - cum[i + 1];
  const Eigen::Vector3d &a0 = c[i], &a1 = c[i + 1], &b0 = c[j], &b1 = c[j + 1];
  if (gap >= minGap) return segmentSegmentDistance(a0, a1, b0, b1);
  const double need = minGap - gap;
  const double la = cum[i + 1] - cum[i], lb = cum[j + 1] - cum[j];
  double d = std::numeric_limits<double>::infinity();
  if (la > need) d = std::min(d, segmentSegmentDistance(a0, a0 + (a1 - a0) * ((la - need) / la), b0, b1));
  if (lb > need) d = std::min(d, segmentSegmentDistance(a0, a1, b0 + (b1 - b0) * (need / lb), b1));
  return d;
}

// Adjacent segments i and i + 1 of the chain (sharing v = c[i + 1], nothing between them
// along the string): whether the distance nonAdjacentDistance measures for them is
// provably above `above`. The parts it measures lie on one segment at least minGap from v
// along it, so at least minGap from v in space (the segment is straight), and the other
// segment runs straight from v at an angle phi to that one: they are at least minGap apart
// where phi >= 90 degrees, else minGap * sin(phi). `above` carries the margins for the
// rounding of the arc lengths the parts are cut at and of the distance itself.
bool adjacentPairClear(const Chain& c, std::size_t i, double minGap, double above) {
  const Eigen::Vector3d& v = c[i + 1];
  const Eigen::Vector3d a = c[i] - v, b = c[i + 2] - v;
  const double need = minGap * (1 - 1e-9);
  if (a.dot(b) <= 0) return need > above;
  const double a2 = a.squaredNorm(), b2 = b.squaredNorm();
  if (!(a2 > 0 && b2 > 0)) return false;
  // sin(phi)^2 = |a x b|^2 / (|a|^2 |b|^2).
  return need * need * a.cross(b).squaredNorm() > above * above * (a2 * b2) * (1 + 1e-9);
}

// The pairs a state's distance tests need: pairs of segments whose boxes, inflated by
// `segReach`, meet; for each finger and fixture, the segments whose inflated boxes meet its
// box inflated to its reach. A superset of every pair closer than the reaches (the boxes
// carry a margin for round-off), so the tests decide as if every pair were tested.
struct Candidates {
  std::vector<std::pair<std::size_t, std::size_t>> segmentPairs;  // i < j, sorted
  // Segments near query q (fingers, then fixtures), sorted: near[start[q] .. start[q + 1]).
  std::vector<std::size_t> near, start;
};

// An axis-aligned box with what it bounds: a segment (info >= 0) or a query (info < 0).
struct Box {
  Eigen::Vector3d lo, hi;
  long info;
};

Box inflatedBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double reach, long info) {
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(reach);
  return {a.cwiseMin(b) - r, a.cwiseMax(b) + r, info};
}

// Sweep and prune along x: calls report(a, b) once for every pair of boxes that meet
// (closed boxes), except pairs of two queries.
template <class Report>
void sweepAndPrune(std::vector<Box>& boxes, Report&& report) {
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
    return a.lo.x() < b.lo.x() || (a.lo.x() == b.lo.x() && a.info < b.info);
  });
  std::vector<const Box*> active;
  for (const Box& b : boxes) {
    std::size_t keep = 0;
    for (const Box* a : active) {
      if (a->hi.x() < b.lo.x()) continue;  // ends before b starts: leaves the sweep
      active[keep++] = a;
      if (a->info < 0 && b.info < 0) continue;
      if (a->lo.y() <= b.hi.y() && b.lo.y() <= a->hi.y() && a->lo.z() <= b.hi.z() && b.lo.z() <= a->hi.z())
        report(*a, b);
    }
    active.resize(keep);
    active.push_back(&b);
  }
}

// The boxes the broad phase sorts: one per segment (info = its index), finger (−1 − f)
// and fixture (−1 − F − x), each inflated to what it must test. Segment boxes carry half of
// the clearance that matters, so a query box needs only the rest of its reach.
struct BoxSet {
  std::vector<Box> boxes;
  std::size_t fingers = 0, fixtures = 0;
};

// The boxes of one state; with `into` holding the boxes of an earlier state of the same
// shape (segments, fingers and fixtures alike), their union: the boxes swept over both.
void addBoxes(const MotionState& st, double segReach, double fingerReach, const std::vector<double>& fixtureReach,
              BoxSet& into) {
  const Chain& c = st.chain;
  const std::size_t n = c.size() - 1;
  double scale = 0;
  for (const auto& p : c) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double slack = 1e-10 * scale;
  auto margin = [&](double reach) { return reach * (1 + 1e-6) + slack; };
  const std::size_t F = st.fingers.size();
  const double hs = margin(segReach);
  // Written into `into` as they are made (no box list of their own): the first state's
  // boxes, or their union with those there.
  const bool first = into.boxes.empty();
  if (first) {
    into.boxes.resize(n + F + st.fixtures.size());
    into.fingers = F;
    into.fixtures = st.fixtures.size();
  }
  std::size_t k = 0;
  auto put = [&](const Box& b) {
    Box& to = into.boxes[k++];
    if (first) {
      to = b;
      return;
    }
    to.lo = to.lo.cwiseMin(b.lo);
    to.hi = to.hi.cwiseMax(b.hi);
  };
  for (std::size_t i = 0; i < n; ++i) put(inflatedBox(c[i], c[i + 1], hs, static_cast<long>(i)));
  for (std::size_t f = 0; f < F; ++f)
    put(inflatedBox(st.fingers[f].pos, st.fingers[f].pos, std::max(0.0, margin(fingerReach) - hs) + slack,
                    -1 - static_cast<long>(f)));
  for (std::size_t x = 0; x < st.fixtures.size(); ++x)
    put(inflatedBox(st.fixtures[x].a, st.fixtures[x].b, std::max(0.0, margin(fixtureReach[x]) - hs) + slack,
                    -1 - static_cast<long>(F + x)));
}

// Whether two closed boxes meet.
bool boxesMeet(const Box& a, const Box& b) {
  return a.lo.x() <= b.hi.x() && b.lo.x() <= a.hi.x() && a.lo.y() <= b.hi.y() && b.lo.y() <= a.hi.y() &&
         a.lo.z() <= b.hi.z() && b.lo.z() <= a.hi.z();
}

// A uniform grid's cells: cubes of side h from `origin`, keyed by their three indices.
struct GridFrame {
  static constexpr long kSpan = 1 << 20;  // cells per axis the key holds
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double h = 0;
  Eigen::Vector3d cellOf(const Eigen::Vector3d& p) const {
    return Eigen::Vector3d(std::floor((p.x() - origin.x()) / h), std::floor((p.y() - origin.y()) / h),
                           std::floor((p.z() - origin.z()) / h));
  }
  static std::uint64_t key(long x, long y, long z) {
    return (static_cast<std::uint64_t>(x) << 42) | (static_cast<std::uint64_t>(y) << 21) | static_cast<std::uint64_t>(z);
  }
  // Twice the median extent of the segments' boxes (queries' boxes are points, or rods).
  static double cellSize(const std::vector<Box>& boxes) {
    std::vector<double> extents;
    extents.reserve(boxes.size());
    for (const Box& b : boxes)
      if (b.info >= 0) extents.push_back((b.hi - b.lo).maxCoeff());
    if (extents.empty()) extents.push_back(0);
    std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
    return 2 * extents[extents.size() / 2];
  }
};

// Stable counting sort of `v` by key(x) < range: O(v + range), the order std::stable_sort
// gives by that key.
template <class T, class Key>
void countingSort(std::vector<T>& v, std::size_t range, Key&& key) {
  std::vector<std::size_t> count(range + 1, 0);
  for (const T& x : v) ++count[key(x) + 1];
  for (std::size_t b = 0; b < range; ++b) count[b + 1] += count[b];
  std::vector<T> out(v.size());
  for (const T& x : v) out[count[key(x)]++] = x;
  v.swap(out);
}

// Sorts pairs of indices below `range` as std::sort does (by first, then second): two
// passes of counting sort, in linear time.
void sortIndexPairs(std::vector<std::pair<std::size_t, std::size_t>>& v, std::size_t range) {
  if (v.size() < 64) {
    std::sort(v.begin(), v.end());
    return;
  }
  countingSort(v, range, [](const auto& p) { return p.second; });
  countingSort(v, range, [](const auto& p) { return p.first; });
}

// The same pairs as sweepAndPrune, found through a uniform grid: a box is entered in
// every cell it meets (cells twice the segments' boxes' median extent), a pair of boxes that meet
// is reported in one cell only (the one holding the low corner of their intersection),
// and boxes too large for a few cells are tested against every box. Sweeping along one
// axis degrades where many boxes share that axis's extent (a vertical tail of links, a
// flat diagram); the grid does not.
template <class Report>
void gridPairs(const std::vector<Box>& boxes, Report&& report) {
  GridFrame g;
  g.h = GridFrame::cellSize(boxes);
  g.origin = boxes.front().lo;
  for (const Box& b : boxes) g.origin = g.origin.cwiseMin(b.lo);
  std::vector<std::pair<std::uint64_t, std::size_t>> entries;
  std::vector<std::size_t> large;
  // The cell of each box's low corner: the cell of the low corner of two boxes'
  // intersection is their componentwise max (cellOf never decreases along an axis).
  std::vector<Eigen::Vector3d> loCell(boxes.size());
  Eigen::Vector3d top = Eigen::Vector3d::Zero();  // the highest cell of an entry
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const Eigen::Vector3d lo = loCell[k] = g.cellOf(boxes[k].lo), hi = g.cellOf(boxes[k].hi);
    if (!(g.h > 0) || (hi - lo).maxCoeff() > 3 || hi.maxCoeff() >= GridFrame::kSpan) {
      large.push_back(k);
      continue;
    }
    for (long x = long(lo.x()); x <= long(hi.x()); ++x)
      for (long y = long(lo.y()); y <= long(hi.y()); ++y)
        for (long z = long(lo.z()); z <= long(hi.z()); ++z) entries.emplace_back(GridFrame::key(x, y, z), k);
    top = top.cwiseMax(hi);
  }
  // Grouped by cell (a pair is reported once whatever the order of the cells): by a
  // counting sort of the cells of the grid's bounding box where it is not much larger than
  // the entries, else by their keys.
  const double cells = (top.x() + 1) * (top.y() + 1) * (top.z() + 1);
  if (!entries.empty() && cells <= 8.0 * static_cast<double>(entries.size()) + 4096) {
    const std::size_t ny = std::size_t(top.y()) + 1, nz = std::size_t(top.z()) + 1;
    auto cellIndex = [&](const std::pair<std::uint64_t, std::size_t>& en) {
      const std::uint64_t m = (std::uint64_t(1) << 21) - 1;
      return (std::size_t(en.first >> 42) * ny + std::size_t((en.first >> 21) & m)) * nz + std::size_t(en.first & m);
    };
    countingSort(entries, static_cast<std::size_t>(cells), cellIndex);
  } else {
    std::sort(entries.begin(), entries.end());
  }
  for (std::size_t a = 0; a < entries.size();) {
    std::size_t e = a;
    while (e < entries.size() && entries[e].first == entries[a].first) ++e;
    for (std::size_t i = a; i < e; ++i)
      for (std::size_t j = i + 1; j < e; ++j) {
        const std::size_t pk = entries[i].second, qk = entries[j].second;
        const Box &p = boxes[pk], &q = boxes[qk];
        if ((p.info < 0 && q.info < 0) || !boxesMeet(p, q)) continue;
        const Eigen::Vector3d c = loCell[pk].cwiseMax(loCell[qk]);
        if (GridFrame::key(long(c.x()), long(c.y()), long(c.z())) == entries[a].first) report(p, q);
      }
    a = e;
  }
  std::vector<char> isLarge(boxes.size(), 0);
  for (std::size_t k : large) isLarge[k] = 1;
  for (std::size_t k : large)
    for (std::size_t m = 0; m < boxes.size(); ++m) {
      if (m == k || (isLarge[m] && m < k)) continue;  // a pair of large boxes once
      const Box &p = boxes[k], &q = boxes[m];
      if ((p.info < 0 && q.info < 0) || !boxesMeet(p, q)) continue;
      report(p, q);
    }
}

// The pairs a broad phase reports, gathered: segment pairs, and (query, segment) hits.
struct PairSink {
  std::vector<std::pair<std::size_t, std::size_t>> segmentPairs;
  std::vector<std::pair<std::size_t, std::size_t>> hits;  // (query, segment)
  void operator()(const Box& a, const Box& b) {
    if (a.info >= 0 && b.info >= 0) {
      segmentPairs.emplace_back(std::min(a.info, b.info), std::max(a.info, b.info));
      return;
    }
    const long s = a.info >= 0 ? a.info : b.info;
    hits.emplace_back(-1 - (a.info >= 0 ? b.info : a.info), s);
  }
  // Every pair of `boxes` that meet (not two queries).
  void allPairs(std::vector<Box>& boxes) {
    if (boxes.size() > 64) gridPairs(boxes, *this);
    else sweepAndPrune(boxes, *this);
  }
  // The pairs, sorted, as Candidates for `queries` fingers and fixtures.
  Candidates sorted(std::size_t queries) {
    Candidates out;
    std::size_t range = queries;
    for (const auto& [i, j] : segmentPairs) range = std::max(range, j + 1);
    for (const auto& [q, i] : hits) range = std::max(range, i + 1);
    sortIndexPairs(segmentPairs, range);
    sortIndexPairs(hits, range);
    out.segmentPairs = std::move(segmentPairs);
    out.start.assign(queries + 1, 0);
    out.near.reserve(hits.size());
    for (const auto& h : hits) {
      ++out.start[h.first + 1];
      out.near.push_back(h.second);
    }
    for (std::size_t q = 0; q < queries; ++q) out.start[q + 1] += out.start[q];
    return out;
  }
};

// The pairs the boxes' overlaps give (Candidates), sorted.
Candidates candidatesOf(BoxSet set) {
  PairSink sink;
  sink.allPairs(set.boxes);
  return sink.sorted(set.fingers + set.fixtures);
}

// The broad phase of batches of one shape, kept across batches (certify's shared broad
// phase): the pairs are found once for the boxes grown by a margin (fat boxes), and while
// every box of a batch lies within its fat box, the batch's pairs are those fat pairs
// whose boxes meet: the pairs of boxes that meet are among the fat ones (boxes within
// boxes that meet), so the same candidates as candidatesOf, in the same order, without a
// sort per batch. A box that leaves its fat box has all fat boxes made anew.
class FatCandidates {
 public:
  Candidates candidates(const BoxSet& set, double margin) {
    const std::vector<Box>& boxes = set.boxes;
    const std::size_t queries = set.fingers + set.fixtures;
    bool within = fat_.size() == boxes.size() && fatQueries_ == queries;
    for (std::size_t k = 0; within && k < boxes.size(); ++k)
      within = (fat_[k].lo.array() <= boxes[k].lo.array()).all() && (boxes[k].hi.array() <= fat_[k].hi.array()).all();
    if (!within) {
      // A box that moved far since the last fat boxes were made gets a margin of up to
      // twice that (at most four times `margin`), so that fast parts leave later.
      const bool again = base_.size() == boxes.size();
      BoxSet grown = set;
      for (std::size_t k = 0; k < grown.boxes.size(); ++k) {
        Box& b = grown.boxes[k];
        double pad = margin;
        if (again) {
          const double moved = std::max((b.lo - base_[k].lo).cwiseAbs().maxCoeff(), (b.hi - base_[k].hi).cwiseAbs().maxCoeff());
          pad = std::clamp(2 * moved, margin, 4 * margin);
        }
        b.lo -= Eigen::Vector3d::Constant(pad);
        b.hi += Eigen::Vector3d::Constant(pad);
      }
      base_ = boxes;
      fat_ = grown.boxes;
      fatQueries_ = queries;
      pairs_ = candidatesOf(std::move(grown));
    }
    Candidates out;
    for (const auto& [i, j] : pairs_.segmentPairs)
      if (boxesMeet(boxes[i], boxes[j])) out.segmentPairs.emplace_back(i, j);
    const std::size_t n = boxes.size() - queries;  // segments first, then queries
    out.start.assign(queries + 1, 0);
    for (std::size_t q = 0; q < queries; ++q) {
      for (std::size_t k = pairs_.start[q]; k < pairs_.start[q + 1]; ++k)
        if (boxesMeet(boxes[n + q], boxes[pairs_.near[k]])) out.near.push_back(pairs_.near[k]);
      out.start[q + 1] = out.near.size();
    }
    return out;
  }

 private:
  std::vector<Box> fat_, base_;  // the fat boxes, and the boxes they were made from
  std::size_t fatQueries_ = 0;
  Candidates pairs_;  // of the fat boxes
};

// Whether two states have the same shape: as many segments, the same fingers in order,
// as many fixtures (so that boxes of one index bound the same thing in both).
bool sameShape(const MotionState& a, const MotionState& b) {
  if (a.chain.size() != b.chain.size() || a.fingers.size() != b.fingers.size() ||
      a.fixtures.size() != b.fixtures.size())
    return false;
  for (std::size_t f = 0; f < a.fingers.size(); ++f)
    if (a.fingers[f].id != b.fingers[f].id) return false;
  return true;
}

struct Checker {
  Checker(const Motion& m, const MotionCheckOptions& o) : motion(m), opt(o) {}
  const Motion& motion;
  const MotionCheckOptions& opt;
  double length0 = -1;
  std::vector<double> links0;
  std::vector<std::pair<double, double>> links2;  // squared lengths that pass, for each link
  MotionCheckReport report;
  // Smallest non-adjacent distance so far (absolute); +inf until one is seen.
  double minSoFar = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> all;  // 0, 1, 2, …: every segment
  // The last state checked (it passed), for the parts that have not moved since.
  MotionState prev;
  std::vector<double> prevCum, cumBuf;
  std::vector<char> stillBuf;
  std::vector<double> nearDist;  // a holding finger's distances to its candidate segments
  bool hasPrev = false;

  MotionCheckFailure* failure = nullptr;  // where the failure is recorded, if anywhere

  // A failure at a place of the state: records it (kind, segments, finger, points).
  std::optional<Error> failAt(double t, long frame, const std::string& what, MotionCheckFailure::Kind kind,
                              std::size_t a, std::size_t b, int finger, std::vector<Eigen::Vector3d> points) const {
    auto e = fail(t, frame, what);
    if (failure) {
      failure->kind = kind;
      failure->t = t;
      failure->segmentA = a;
      failure->segmentB = b;
      failure->finger = finger;
      failure->points = std::move(points);
    }
    return e;
  }

  std::optional<Error> fail(double t, long frame, const std::string& what) const {
    std::ostringstream os;
    os << "motion certificate (" << motionKindName(motion.kind) << "): at t = " << fmt(t) << " s";
    if (frame >= 0) os << " (frame " << frame << ")";
    os << ": " << what;
    const std::string caption = motion.captionAt(t);
    if (!caption.empty()) os << " (during \"" << caption << "\")";
    return Error::internal(os.str());
  }

  // The reaches of the broad phase: half the clearance that matters for segments (until
  // a first minimum is known, none: every pair counts), rope and finger radius (with the
  // grip's 2 %) for fingers, rope and fixture radius for fixtures.
  double segmentReach() const { return 0.5 * std::max(2 * motion.ropeRadius, minSoFar); }
  double fingerReach() const { return (motion.ropeRadius + motion.fingerRadius) * 1.02; }
  std::vector<double> fixtureReach(const MotionState& st) const {
    std::vector<double> out;
    for (const Fixture& fx : st.fixtures) out.push_back(motion.ropeRadius + fx.radius);
    return out;
  }
  bool culls() const { return opt.cull && std::isfinite(minSoFar); }

  // Checks one state; `frame` is -1 for sub-steps between frames. Culled and brute force
  // run the same tests in the same order on the pairs that can fail or lower the minimum.
  // `shared`: candidates computed for boxes swept over this state and others (a superset
  // of this state's own); else the state's own are computed. Culled, the tests whose
  // inputs are bit for bit those of the last state checked (segments with the same
  // vertices at the same arc lengths, a finger or fixture where it was with only such
  // segments near) are not repeated: they passed there and give the same numbers here.
  std::optional<Error> check(const MotionState& st, double t, long frame, const Candidates* shared,
                             const std::vector<double>* arcs) {
    ++report.statesChecked;
    const auto& c = st.chain;
    if (c.size() < 2) return fail(t, frame, "the string has fewer than two vertices");
    const double r = motion.ropeRadius, diameter = 2 * r;
    if (!arcs) arcLengths(c, cumBuf);
    const std::vector<double>& cum = arcs ? *arcs : cumBuf;
    // Length: the arc length at the end, the sum polylineLength makes in the same order.
    const double len = cum.back();
    if (length0 < 0) length0 = len;
    if (std::abs(len - length0) > opt.lengthTolerance * length0)
      return fail(t, frame, "string length changed from " + fmt(length0) + " to " + fmt(len));
    if (motion.linkLengthsFixed) {
      const double most = opt.lengthTolerance * length0;
      if (links0.empty()) {
        for (std::size_t i = 1; i < c.size(); ++i) links0.push_back((c[i] - c[i - 1]).norm());
        // A squared length within these passes the test below with half its margin to
        // spare (far more than the rounding of the root), so the root is not taken.
        for (double l : links0) {
          const double lo = std::max(0.0, l - 0.5 * most), hi = l + 0.5 * most;
          links2.emplace_back(lo * lo, hi * hi);
        }
      }
      if (c.size() != links0.size() + 1) return fail(t, frame, "the number of links changed with fixed fingers");
      for (std::size_t i = 0; i < links0.size(); ++i) {
        const double l2 = (c[i + 1] - c[i]).squaredNorm();
        if (l2 >= links2[i].first && l2 <= links2[i].second) continue;
        const double link = (c[i + 1] - c[i]).norm();
        if (std::abs(link - links0[i]) > most)
          return fail(t, frame,
                      "link " + std::to_string(i) + " changed length from " + fmt(links0[i]) + " to " + fmt(link));
      }
    }
    const std::size_t n = c.size() - 1;
    const double rf = motion.fingerRadius;
    // Reaches: a pair farther apart than its reach can neither fail nor lower the minimum.
    // Until a first minimum is known every pair counts (brute force for that state).
    const bool cull = culls();
    Candidates own;
    if (cull && !shared) {
      // The boxes of this state and of the last one checked (where it has the same shape),
      // so that whatever was near a finger or fixture there is among its candidates too.
      BoxSet boxes;
      if (opt.reuse && hasPrev && sameShape(prev, st))
        addBoxes(prev, segmentReach(), fingerReach(), fixtureReach(prev), boxes);
      addBoxes(st, segmentReach(), fingerReach(), fixtureReach(st), boxes);
      own = candidatesOf(std::move(boxes));
    }
    const Candidates& cand = shared ? *shared : own;
    // Segments unchanged since the last state checked: the same vertices at the same arc
    // lengths, bit for bit.
    std::vector<char>& still = stillBuf;
    still.clear();
    if (cull && opt.reuse && hasPrev && prev.chain.size() == c.size()) {
      still.assign(n, 0);
      for (std::size_t i = 0; i < n; ++i)
        still[i] = c[i] == prev.chain[i] && c[i + 1] == prev.chain[i + 1] && cum[i] == prevCum[i] &&
                   cum[i + 1] == prevCum[i + 1];
    }
    auto stillSeg = [&](std::size_t i) { return !still.empty() && still[i]; };

    // Self-clearance: points of the string at least four rope diameters apart along it
    // stay a rope diameter apart ("non-adjacent parts"; a polygonal corner sharper than
    // about 29° would break this at any rope radius).
    const double minGap = 4 * diameter;
    double minClear = std::numeric_limits<double>::infinity();
    auto testPair = [&](std::size_t i, std::size_t j) -> std::optional<Error> {
      ++report.distanceTests;
      const double d = nonAdjacentDistance(c, cum, i, j, minGap);
      if (!std::isfinite(d)) return std::nullopt;
      minClear = std::min(minClear, d);
      if (d < diameter * (1 - 1e-9)) {
        const auto [p, q] = segmentSegmentClosestPoints(c[i], c[i + 1], c[j], c[j + 1]);
        return failAt(t, frame,
                      "segments " + std::to_string(i) + " and " + std::to_string(j) + " of the string come within " +
                          fmt(d) + " (rope diameter " + fmt(diameter) + ")",
                      MotionCheckFailure::Kind::SelfContact, i, j, -1, {p, q});
      }
      return std::nullopt;
    };
    // Culled, a pair of adjacent segments whose distance is provably above both the rope
    // diameter and the least distance so far is not measured: it would neither fail nor
    // lower the minimum (the brute force measures it; MotionCheckCulled.* compare them).
    // The margin covers the rounding of arc lengths and distances (of the coordinates' and
    // the string's size).
    const double scale = c[0].cwiseAbs().maxCoeff() + cum.back();  // every coordinate is within it
    const double tol = 1e-9 * scale;
    const double clearAbove = std::max(diameter, minSoFar) * (1 + 1e-9) + tol;
    if (cull) {
      for (auto [i, j] : cand.segmentPairs)
        if (!(stillSeg(i) && stillSeg(j))) {
          if (j == i + 1 && adjacentPairClear(c, i, minGap, clearAbove)) {
            ++report.distanceTests;
            ++report.testsBounded;
            continue;
          }
          if (auto e = testPair(i, j)) return e;
        }
    } else {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
          if (auto e = testPair(i, j)) return e;
    }
    if (std::isfinite(minClear)) {
      minSoFar = std::min(minSoFar, minClear);
      report.minClearance = minSoFar / diameter;
    }
    // Fingers: a holding finger grips the string; nothing else comes near a finger.
    if (all.size() < n) {
      all.resize(n);
      for (std::size_t i = 0; i < n; ++i) all[i] = i;
    }
    // The segments a query (finger q, or fixture q − #fingers) is tested against.
    struct Span {
      const std::size_t *b, *e;
      const std::size_t* begin() const { return b; }
      const std::size_t* end() const { return e; }
    };
    const Span every{all.data(), all.data() + n};
    auto nearQuery = [&](std::size_t q) {
      return cull ? Span{cand.near.data() + cand.start[q], cand.near.data() + cand.start[q + 1]} : every;
    };
    for (std::size_t fi = 0; fi < st.fingers.size(); ++fi) {
      const FingerState& f = st.fingers[fi];
      const Span near = nearQuery(fi);
      if (!still.empty() && fi < prev.fingers.size() && prev.fingers[fi].id == f.id && prev.fingers[fi].pos == f.pos &&
          prev.fingers[fi].holding == f.holding && std::all_of(near.begin(), near.end(), stillSeg))
        continue;  // it passed in the last state, with the same numbers
      // The nearest segment (first of equals): among the candidates whenever it is within
      // the holding reach, the only case in which it is used.
      // `keep`: the distances are kept in nearDist for the loop below.
      auto nearestOf = [&](const Span& segs, double& gripAt, std::size_t& gripSeg, bool keep) {
        double nearest = std::numeric_limits<double>::infinity();
        if (keep) nearDist.clear();
        for (std::size_t i : segs) {
          ++report.distanceTests;
          const double d = pointSegmentDistance(f.pos, c[i], c[i + 1]);
          if (keep) nearDist.push_back(d);
          if (d < nearest) {
            nearest = d;
            gripSeg = i;
            const Eigen::Vector3d ab = c[i + 1] - c[i];
            const double u =
                ab.squaredNorm() > 0 ? std::clamp((f.pos - c[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
            gripAt = cum[i] + u * ab.norm();
          }
        }
        return nearest;
      };
      const double window = minGap + rf;
      if (f.holding && cull && near.begin() != near.end()) {
        // Every candidate within the window of a grip on any of them (candidates are sorted,
        // so their arc lengths span [cum[first], cum[last + 1]]), with a margin for the
        // rounding of the grip's arc length: the loop below would skip each of them, so
        // only the grip is to be shown, by any candidate within the holding reach.
        const double sLo = cum[*near.begin()], sHi = cum[*(near.end() - 1) + 1];
        if (sHi - sLo <= 0.999 * window - 1e-12 * cum.back()) {
          bool holds = false;
          for (std::size_t i : near) {
            ++report.distanceTests;
            if ((holds = pointSegmentDistance(f.pos, c[i], c[i + 1]) <= (r + rf) * 1.02)) break;
          }
          if (holds) continue;  // the same decision as the tests below, which pass
        }
        if (near.end() - near.begin() == 2 && near.begin()[1] == near.begin()[0] + 1) {
          // Two segments meeting at joint v, the finger d = |f - v| from it: their nearest
          // point g to f, the grip, is no farther than v (d), so within 2d of v along its
          // segment; the parts of them the tests below measure, a window or more from g
          // along the string, are then at least window - 2d from v along their straight
          // segments, at least window - 3d from f. Where that clears the finger and d is
          // within the holding reach, those tests pass whichever point is the grip.
          const double d = (f.pos - c[near.begin()[1]]).norm();
          if ((d + tol) * (1 + 1e-9) <= (r + rf) * 1.02 && window - 3 * d - 2 * tol > (r + rf)) {
            report.distanceTests += 2;
            ++report.testsBounded;
            continue;
          }
        }
      }
      double gripAt = 0;
      std::size_t gripSeg = 0;
      double nearest = f.holding ? nearestOf(near, gripAt, gripSeg, true) : 0.0;
      if (f.holding && nearest > (r + rf) * 1.02) {
        if (cull) nearest = nearestOf(every, gripAt, gripSeg, false);  // the message names the true distance
        return failAt(t, frame,
                      "finger " + std::to_string(f.id) + " holds nothing: the string is " + fmt(nearest) + " away",
                      MotionCheckFailure::Kind::Finger, 0, 0, f.id, {f.pos});
      }
      // Culled: whether the part of segment i beyond the window's end `sigma` (above the
      // grip, or below it) is provably clear of the finger. Where the part lies on the
      // grip's own segment, or on the next one along the string from it, every point p of
      // the part is, along straight segments, at least |sigma - grip| minus the way
      // between the grip and the joint apart from the grip point g (the string bends only
      // at that joint), and |p - f| >= |p - g| - |g - f| (|g - f| is `nearest`). Then the
      // distance test below would pass: not measured (the brute force measures it).
      auto partClear = [&](std::size_t i, double sigma, bool upper) {
        if (!cull) return false;
        double away;
        if (i == gripSeg) away = upper ? sigma - gripAt : gripAt - sigma;
        else if (upper && i == gripSeg + 1) away = (sigma - cum[i]) - (cum[i] - gripAt);
        else if (!upper && i + 1 == gripSeg) away = (cum[i + 1] - sigma) - (gripAt - cum[i + 1]);
        else return false;
        return away - nearest - tol > (r + rf);
      };
      for (std::size_t k = 0; k < static_cast<std::size_t>(near.end() - near.begin()); ++k) {
        const std::size_t i = near.begin()[k];
        ++report.distanceTests;
        // A holding finger is exempt from the string within `window` of its grip, along it.
        Eigen::Vector3d p0 = c[i], p1 = c[i + 1];
        if (f.holding) {
          const double s0 = cum[i], s1 = cum[i + 1], len = s1 - s0;
          const double lo = gripAt - window, hi = gripAt + window;
          if (s0 >= lo && s1 <= hi) continue;
          if (len > 0 && s0 < lo && s1 > hi) {
            if (partClear(i, lo, false) && partClear(i, hi, true)) {
              ++report.testsBounded;
              continue;
            }
            // The window cuts the segment in two: check both ends' parts.
            const Eigen::Vector3d q0 = c[i] + (c[i + 1] - c[i]) * ((lo - s0) / len);
            const Eigen::Vector3d q1 = c[i] + (c[i + 1] - c[i]) * ((hi - s0) / len);
            const double d =
                std::min(pointSegmentDistance(f.pos, p0, q0), pointSegmentDistance(f.pos, q1, p1));
            if (d < (r + rf) * (1 - 1e-9)) {
              const Eigen::Vector3d a = closestPointOnSegment(f.pos, p0, q0), b = closestPointOnSegment(f.pos, q1, p1);
              return failAt(t, frame,
                            "segment " + std::to_string(i) + " passes through finger " + std::to_string(f.id) +
                                " (distance " + fmt(d) + ")",
                            MotionCheckFailure::Kind::Finger, i, i, f.id,
                            {f.pos, (a - f.pos).norm() < (b - f.pos).norm() ? a : b});
            }
            continue;
          }
          if (len > 0 && s1 > lo && s0 < lo) {
            if (partClear(i, lo, false)) {
              ++report.testsBounded;
              continue;
            }
            p1 = c[i] + (c[i + 1] - c[i]) * ((lo - s0) / len);
          }
          if (len > 0 && s0 < hi && s1 > hi) {
            if (partClear(i, hi, true)) {
              ++report.testsBounded;
              continue;
            }
            p0 = c[i] + (c[i + 1] - c[i]) * ((hi - s0) / len);
          }
        }
        // The whole segment, measured already when the nearest was sought.
        const bool whole = f.holding && p0 == c[i] && p1 == c[i + 1];
        const double d = whole ? nearDist[k] : pointSegmentDistance(f.pos, p0, p1);
        if (d < (r + rf) * (1 - 1e-9))
          return failAt(t, frame,
                        "segment " + std::to_string(i) + " passes through finger " + std::to_string(f.id) +
                            " (distance " + fmt(d) + ")",
                        MotionCheckFailure::Kind::Finger, i, i, f.id, {f.pos, closestPointOnSegment(f.pos, p0, p1)});
      }
    }
    // Fixtures: the string may rest against a post or rod but never pass through it.
    for (std::size_t fi = 0; fi < st.fixtures.size(); ++fi) {
      const Fixture& fx = st.fixtures[fi];
      const Span near = nearQuery(st.fingers.size() + fi);
      if (!still.empty() && fi < prev.fixtures.size() && prev.fixtures[fi].a == fx.a && prev.fixtures[fi].b == fx.b &&
          prev.fixtures[fi].radius == fx.radius && prev.fixtures[fi].kind == fx.kind && std::all_of(near.begin(), near.end(), stillSeg))
        continue;
      for (std::size_t i : near) {
        ++report.distanceTests;
        const double d = segmentSegmentDistance(fx.a, fx.b, c[i], c[i + 1]);
        if (d < (r + fx.radius) * (1 - 1e-6)) {
          const auto [p, q] = segmentSegmentClosestPoints(c[i], c[i + 1], fx.a, fx.b);
          return failAt(t, frame,
                        "segment " + std::to_string(i) + " passes through " +
                            (fx.kind == Fixture::Kind::Post ? "post " : "rod ") + std::to_string(fi) +
                            " (distance " + fmt(d) + ")",
                        MotionCheckFailure::Kind::Fixture, i, i, -1, {q, p});
        }
      }
    }
    prev = st;
    prevCum = cum;
    hasPrev = true;
    return std::nullopt;
  }
};

// Exact: true if the projection of the chain to z = 0 has no self-intersection.
bool projectionIsSimple(const std::vector<Eigen::Vector3d>& c, std::string& why) {
  std::vector<K::Segment_2> s;
  for (std::size_t i = 1; i < c.size(); ++i)
    s.emplace_back(K::Point_2(c[i - 1].x(), c[i - 1].y()), K::Point_2(c[i].x(), c[i].y()));
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      if (!CGAL::do_intersect(s[i], s[j])) continue;
      if (j == i + 1) {
        // Adjacent segments may only share their common vertex.
        auto x = CGAL::intersection(s[i], s[j]);
        if (x && boost::get<K::Point_2>(&*x)) continue;
      }
      why = "segments " + std::to_string(i) + " and " + std::to_string(j) + " still cross in projection";
      return false;
    }
  }
  return true;
}

}  // namespace

namespace {

Result<MotionCheckReport> certify(const Motion& m, double fps, const MotionCheckOptions& opt,
                                  MotionCheckFailure* failure) {
  if (m.phases.empty()) return Error::internal("motion certificate: the motion has no phases");
  if (!(fps > 0)) return Error::input("motion certificate: fps must be positive");
  Checker ck(m, opt);
  ck.failure = failure;
  const double T = m.duration();
  const long frames = static_cast<long>(std::floor(T * fps + 1e-9)) + 1;
  const double maxStep = opt.maxStepFraction * m.ropeRadius;

  // A state of the motion with its arc lengths (computed once: the bisection compares it
  // with the state before it, maybe more than once, and the check measures along it).
  struct Sample {
    double t = 0;
    MotionState st;
    std::vector<double> cum;
    long frame = -1;
  };
  auto sample = [&](double t) {
    Sample s{t, m.at(t), {}, -1};
    arcLengths(s.st.chain, s.cum);
    return s;
  };
  Sample prev = sample(0);
  if (auto e = ck.check(prev.st, 0, 0, nullptr, &prev.cum)) return *e;
  DisplacementScratch scratch;
  // The states of a frame interval are found first (bisection by displacement alone, so
  // the same states in the same order), then checked in batches that share one broad
  // phase: the boxes each part sweeps over the batch and the state checked before it.
  // The last state found is the batch's last (or `prev` when the batch is empty).
  std::vector<Sample> batch;
  FatCandidates fat;  // the shared broad phase, across batches
  auto latest = [&]() -> const Sample& { return batch.empty() ? prev : batch.back(); };
  auto flush = [&]() -> std::optional<Error> {
    std::optional<Candidates> shared;
    if (opt.cull && opt.reuse && ck.culls() && ck.hasPrev && !batch.empty()) {
      bool same = true;
      for (const Sample& p : batch) same = same && sameShape(p.st, ck.prev);
      if (same) {
        BoxSet boxes;
        addBoxes(ck.prev, ck.segmentReach(), ck.fingerReach(), ck.fixtureReach(ck.prev), boxes);
        for (const Sample& p : batch) addBoxes(p.st, ck.segmentReach(), ck.fingerReach(), ck.fixtureReach(p.st), boxes);
        if (opt.fatMargin > 0) {
          shared = fat.candidates(boxes, opt.fatMargin * m.ropeRadius);
        } else {
          shared = candidatesOf(std::move(boxes));
        }
      }
    }
    for (const Sample& p : batch)
      if (auto e = ck.check(p.st, p.t, p.frame, shared ? &*shared : nullptr, &p.cum)) return e;
    if (!batch.empty()) prev = std::move(batch.back());
    batch.clear();
    return std::nullopt;
  };
  std::vector<Sample> stack;
  for (long f = 1; f <= frames; ++f) {
    const double t1 = std::min(T, f / fps);
    const double t0 = (f - 1) / fps;
    if (t0 >= T) break;
    // Refine [t0, t1] until consecutive states move at most maxStep.
    stack.clear();
    stack.push_back(sample(t1));
    double tcur = t0;
    int guard = 0;
    while (!stack.empty()) {
      const Sample& sn = stack.back();
      const double tn = sn.t;
      const Sample& from = latest();
      double d = maxDisplacement(from.st.chain, from.cum, sn.st.chain, sn.cum, maxStep, scratch, opt.reuse);
      if (!(d > maxStep)) d = std::max(d, fingerMaxDisplacement(from.st, sn.st));
      if (d > maxStep) {
        if (tn - tcur <= 1e-9 || ++guard > 4000000) {
          // The jump, measured whole for the message.
          d = std::max(maxDisplacement(from.st.chain, from.cum, sn.st.chain, sn.cum,
                                       std::numeric_limits<double>::infinity(), scratch),
                       fingerMaxDisplacement(from.st, sn.st));
          if (auto e = flush()) return *e;  // the states before it come first
          std::ostringstream os;
          os << "motion certificate (" << motionKindName(m.kind) << "): at t = " << fmt(tcur)
             << " s: the string jumps by " << fmt(d) << " in " << fmt(tn - tcur) << " s (not continuous)";
          return Error::internal(os.str());
        }
        stack.push_back(sample(0.5 * (tcur + tn)));
        continue;
      }
      const bool isFrame = stack.size() == 1 && tn == t1 && t1 == f / fps;
      batch.push_back(std::move(stack.back()));
      stack.pop_back();
      batch.back().frame = isFrame ? f : -1;
      tcur = tn;
      if (batch.size() >= std::max<std::size_t>(1, opt.batch))
        if (auto e = flush()) return *e;
    }
    if (auto e = flush()) return *e;
  }
  // The right knot, decided exactly.
  const MotionState last = m.at(T);
  if (m.finalIsUnknot) {
    std::string why;
    if (!projectionIsSimple(last.chain, why))
      return Error::internal("motion certificate: the final frame is not untangled: " + why);
    return ck.report;
  }
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : last.chain) xy.emplace_back(p.x(), p.y());
  auto d = certifyDiagram(m.target, xy, "motion-final");
  if (!d)
    return Error::internal("motion certificate: the final frame does not show " + m.target.toString() + ": " +
                           d.error().message);
  auto l = certifyLift(d.value(), last.chain, "motion-final");
  if (!l)
    return Error::internal("motion certificate: the final frame's heights are wrong: " + l.error().message);
  return ck.report;
}

}  // namespace

Result<MotionCheckReport> certifyMotion(const Motion& m, double fps, const MotionCheckOptions& opt,
                                        MotionCheckFailure* failure) {
  MotionCheckFailure found;
  auto r = certify(m, fps, opt, &found);
  if (!r) {
    found.message = r.error().message;
    found.ropeRadius = m.ropeRadius;
    if (found.kind == MotionCheckFailure::Kind::None) found.kind = MotionCheckFailure::Kind::Other;
    if (failure) *failure = std::move(found);
  }
  return r;
}

}  // namespace knot::core
