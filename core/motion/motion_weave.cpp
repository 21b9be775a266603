#include "core/motion/motion_weave.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <tuple>

#include "core/motion/motion_spread.hpp"
#include "core/diagram/polyline_geometry.hpp"

namespace knot::core {
namespace {

// The aligned chain oriented so that the weft stretch is at the end of the string (the
// weaving end); `reversed` says whether states must be flipped back.
struct Oriented {
  std::vector<Eigen::Vector3d> chain;
  std::size_t stretchBegin = 0;  // first vertex of the straight stretch on the drag line
  bool reversed = false;
};

Oriented orient(const AlignedDiagram& a, const WeaveResult& w) {
  Oriented o;
  o.chain = a.lift.vertices;
  const std::vector<std::size_t> toLift = alignedLiftIndices(a);
  std::size_t b = toLift[a.stretchBegin], e = toLift[a.stretchEnd];
  if (w.end == WeaveEnd::Left) {
    std::reverse(o.chain.begin(), o.chain.end());
    const std::size_t n = o.chain.size() - 1;
    std::size_t nb = n - e;
    e = n - b;
    b = nb;
    o.reversed = true;
  }
  o.stretchBegin = b;
  (void)e;
  return o;
}

MotionState flipped(MotionState st, bool reversed) {
  if (reversed) std::reverse(st.chain.begin(), st.chain.end());
  return st;
}

// Posts beside the warp's bends, on the outside of each corner, touching the rope; a post
// that would come near any other part of the finished string, or any of the segments
// `alsoClear` (where the string passes during the motion: the slack loop), is left out.
std::vector<Fixture> warpPosts(const std::vector<Eigen::Vector3d>& c, std::size_t warpEnd, double r,
                               const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& alsoClear = {}) {
  std::vector<Fixture> posts;
  const double rp = r;
  for (std::size_t i = 1; i < warpEnd && i + 1 < c.size(); ++i) {
    Eigen::Vector3d a = (c[i - 1] - c[i]), b = (c[i + 1] - c[i]);
    a.z() = 0;
    b.z() = 0;
    if (a.norm() < 1e-12 || b.norm() < 1e-12) continue;
    Eigen::Vector3d out = -(a.normalized() + b.normalized());
    if (out.norm() < 1e-6) continue;
    out.normalize();
    Fixture f;
    f.kind = Fixture::Kind::Post;
    f.radius = rp;
    const Eigen::Vector3d base = c[i] + out * (r + rp) * 1.05;
    f.a = Eigen::Vector3d(base.x(), base.y(), c[i].z() - 4 * r);
    f.b = Eigen::Vector3d(base.x(), base.y(), c[i].z() - 1.5 * r);  // a post under the string's bend
    bool clear = true;
    for (std::size_t j = 0; j + 1 < c.size() && clear; ++j)
      clear = segmentSegmentDistance(f.a, f.b, c[j], c[j + 1]) >= (r + rp) * 1.02;
    for (std::size_t j = 0; j < alsoClear.size() && clear; ++j)
      clear = segmentSegmentDistance(f.a, f.b, alsoClear[j].first, alsoClear[j].second) >= (r + rp) * 1.02;
    if (clear) posts.push_back(f);
  }
  return posts;
}

// Offset of a finger that lets go of the string for good: it opens over [0, 0.4] (still
// holding) and rises to 4 reaches over [0.4, 1].
double releaseOffset(double s, double reach) {
  return s < 0.4 ? 1.01 * reach * (s / 0.4) : 1.01 * reach + 3 * reach * ((s - 0.4) / 0.6);
}

Eigen::Vector3d upPerpendicular(const Eigen::Vector3d& d) {
  Eigen::Vector3d u = Eigen::Vector3d::UnitZ() - d * d.dot(Eigen::Vector3d::UnitZ());
  if (u.norm() < 1e-9) u = Eigen::Vector3d::UnitY() - d * d.dot(Eigen::Vector3d::UnitY());
  return u.normalized();
}

// Arc length along the oriented chain of each pass of the lift's code (passes[i] is
// code[i]); `reversed` measures from the string's end.
std::vector<double> passArcLengths(const Lift& lift, bool reversed) {
  const std::vector<double> cum = cumulativeLengths(lift.vertices);
  std::vector<double> arcs;
  for (const PassSite& p : lift.passes) {
    const double s = cum[p.segment] + (p.atVertex() ? 0.0 : p.t * (cum[p.segment + 1] - cum[p.segment]));
    arcs.push_back(reversed ? cum.back() - s : s);
  }
  return arcs;
}

// The largest pass arc length below x (0 if none), the smallest above x (`none` if none).
double previousArc(const std::vector<double>& arcs, double x) {
  double best = 0;
  for (double a : arcs)
    if (a < x - 1e-12) best = std::max(best, a);
  return best;
}
double nextArc(const std::vector<double>& arcs, double x, double none) {
  double best = none;
  for (double a : arcs)
    if (a > x + 1e-12) best = std::min(best, a);
  return best;
}

// A weaving sequence of Algorithm 4 on the finished string: the stretch from the first to
// the last of the passes its removals took away (the passes the dragged end forms).
struct SequenceSpan {
  int sequence = 0;         // index into WeaveResult::sequences
  std::vector<int> labels;  // its labels in removal order
  double first = 0, last = 0;  // arc lengths of its passes on the oriented chain
};

// The sequences' spans, in the order the tip forms them (nearest the string's start first);
// `arcs` are the pass arc lengths of a's lift (passArcLengths).
std::vector<SequenceSpan> sequenceSpans(const AlignedDiagram& a, const WeaveResult& w, const std::vector<double>& arcs) {
  const GaussCode& code = a.lift.code;
  std::vector<SequenceSpan> spans;
  for (std::size_t q = 0; q < w.sequences.size(); ++q) {
    SequenceSpan sp;
    sp.sequence = static_cast<int>(q);
    sp.labels = w.sequences[q];
    sp.first = std::numeric_limits<double>::infinity();
    sp.last = -sp.first;
    for (const WeaveStep& step : w.steps) {
      if (step.sequence != static_cast<int>(q)) continue;
      for (std::size_t i = 0; i < code.size() && i < arcs.size(); ++i)
        if (code[i].label == step.label && code[i].over == step.over) {
          sp.first = std::min(sp.first, arcs[i]);
          sp.last = std::max(sp.last, arcs[i]);
        }
    }
    if (sp.first <= sp.last) spans.push_back(sp);
  }
  std::sort(spans.begin(), spans.end(), [](const SequenceSpan& x, const SequenceSpan& y) { return x.first < y.first; });
  return spans;
}

// Where the slack loop stands: on link k of the chain, its foot a0 (a vertex or a point
// inside the link) and the start h of the drag further along the same link.
struct Anchor {
  std::size_t k = 0;
  Eigen::Vector3d a0 = Eigen::Vector3d::Zero(), h = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // the direction the loop rises in (chooseLoopUp)
  double clearance = 0;                           // loopClearance of the loop standing there
};

// The direction the loop rises in from a0 on link `dir`, with `prev` the point of the
// string before a0: up, tilted away from the link before it.
Eigen::Vector3d loopUp(const Eigen::Vector3d& prev, const Eigen::Vector3d& a0, const Eigen::Vector3d& dir) {
  const Eigen::Vector3d back = (a0 - prev).norm() > 1e-12 ? Eigen::Vector3d((a0 - prev).normalized()) : Eigen::Vector3d::Zero();
  Eigen::Vector3d upv = Eigen::Vector3d::UnitZ() + back;
  upv -= dir * dir.dot(upv);
  return upv.norm() > 1e-6 ? Eigen::Vector3d(upv.normalized()) : upPerpendicular(dir);
}

// How far the loop standing on a0..h (arc lengths x .. x + base of the finished chain
// A), rising along `up` to height H, keeps from the rest of the finished string: its legs
// and its top at a few heights (the top sinks as the loop pays out). The end is dragged
// along A, so this is also how far the loop keeps from the moving end.
double loopClearance(const std::vector<Eigen::Vector3d>& A, const std::vector<double>& cum, double x, double base,
                     const Eigen::Vector3d& a0, const Eigen::Vector3d& h, const Eigen::Vector3d& up, double H,
                     double r) {
  double clear = std::numeric_limits<double>::infinity();
  auto against = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    clear = std::min({clear, segmentSegmentDistance(a0, a0 + up * H, p, q), segmentSegmentDistance(h, h + up * H, p, q)});
    for (double f : {0.25, 0.5, 0.75, 1.0})
      clear = std::min(clear, segmentSegmentDistance(a0 + up * (f * H), h + up * (f * H), p, q));
  };
  // The string outside the loop's own stretch (3 rope radii either side of a0..h).
  const double lo = x - 3 * r, hi = x + base + 3 * r;
  for (std::size_t j = 0; j + 1 < A.size(); ++j) {
    const double len = cum[j + 1] - cum[j];
    if (len <= 0) continue;
    auto at = [&](double s) { return Eigen::Vector3d(A[j] + (A[j + 1] - A[j]) * ((s - cum[j]) / len)); };
    if (cum[j] < lo) against(A[j], at(std::min(cum[j + 1], lo)));
    if (cum[j + 1] > hi) against(at(std::max(cum[j], hi)), A[j + 1]);
  }
  return clear;
}

// The direction the loop rises in: `preferred` (up, tilted away from the link before the
// loop) while the loop keeps 1.2 rope diameters from the rest of the string; else the
// clearest of straight up and up tilted to either side or back. `clearance` receives the
// chosen direction's loopClearance.
Eigen::Vector3d chooseLoopUp(const Eigen::Vector3d& preferred, const Eigen::Vector3d& dir,
                             const std::vector<Eigen::Vector3d>& A, const std::vector<double>& cum, double x,
                             double base, const Eigen::Vector3d& a0, const Eigen::Vector3d& h, double H, double r,
                             double* clearance) {
  double best = loopClearance(A, cum, x, base, a0, h, preferred, H, r);
  Eigen::Vector3d chosen = preferred;
  if (best < 2.4 * r) {
    Eigen::Vector3d side = dir.cross(Eigen::Vector3d::UnitZ());
    side = side.norm() > 1e-9 ? Eigen::Vector3d(side.normalized()) : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d lean = preferred - Eigen::Vector3d::UnitZ();
    for (const Eigen::Vector3d& raw : {Eigen::Vector3d(Eigen::Vector3d::UnitZ()), Eigen::Vector3d(Eigen::Vector3d::UnitZ() + 0.6 * side),
                                       Eigen::Vector3d(Eigen::Vector3d::UnitZ() - 0.6 * side), Eigen::Vector3d(Eigen::Vector3d::UnitZ() - lean)}) {
      Eigen::Vector3d u = raw - dir * dir.dot(raw);
      if (u.norm() < 1e-6) continue;
      u.normalize();
      const double c = loopClearance(A, cum, x, base, a0, h, u, H, r);
      if (c > best + 1e-12) {
        best = c;
        chosen = u;
      }
    }
  }
  if (clearance) *clearance = best;
  return chosen;
}

// The clearest foot for the loop between arc lengths lo and hi (no pass between them):
// of a few points and the vertices there, the one whose loop, at its first height, keeps
// farthest from the rest of the finished string (loopClearance).
Result<Anchor> loopAnchor(const std::vector<Eigen::Vector3d>& A, const std::vector<double>& cum, double lo, double hi,
                          double r) {
  std::vector<double> xs;
  for (double f : {0.2, 0.35, 0.5, 0.65}) xs.push_back(lo + f * (hi - lo));
  for (std::size_t v = 1; v + 1 < A.size(); ++v)
    if (cum[v] > lo && cum[v] < hi) xs.push_back(cum[v]);
  const double total = cum.back();
  double bestScore = -1;
  Anchor best;
  for (double x : xs) {
    std::size_t k = 0;
    while (k + 2 < cum.size() && cum[k + 1] <= x) ++k;
    const double room = std::min(cum[k + 1], hi) - x;
    const double base = std::min(6 * r, 0.5 * room);
    if (base < 2.5 * r) continue;
    const Eigen::Vector3d dir = (A[k + 1] - A[k]).normalized();
    const Eigen::Vector3d a0 = A[k] + dir * (x - cum[k]), h = a0 + dir * base;
    const Eigen::Vector3d prev = x - cum[k] > 1e-12 ? A[k] : (k > 0 ? A[k - 1] : a0);
    double score = 0;
    const Eigen::Vector3d up = chooseLoopUp(loopUp(prev, a0, dir), dir, A, cum, x, base, a0, h, 0.5 * (total - x - base), r, &score);
    if (score > bestScore) {
      bestScore = score;
      best.k = k;
      best.a0 = a0;
      best.h = h;
      best.up = up;
      best.clearance = score;
    }
  }
  if (bestScore < 0) return Error::internal("weave: no room for the slack loop before the first weaving sequence");
  return best;
}

// The way the arm backs off the end for a re-grasp in state `st` (tip = fingers[0]):
// forward along the end's last link, up, down or to a side, whichever keeps farthest
// from the string and the fixtures.
Eigen::Vector3d regraspDirection(const MotionState& st, bool reversed, double r, double reach) {
  const auto& c = st.chain;
  const Eigen::Vector3d tip = reversed ? c.front() : c.back();
  const Eigen::Vector3d before = reversed ? c[1] : c[c.size() - 2];
  const Eigen::Vector3d t = (tip - before).normalized();
  Eigen::Vector3d side = t.cross(Eigen::Vector3d::UnitZ());
  if (side.norm() < 1e-9) side = Eigen::Vector3d::UnitX();
  side.normalize();
  const Eigen::Vector3d z = upPerpendicular(t);
  Eigen::Vector3d best = t;
  double bestScore = -1;
  for (const Eigen::Vector3d& d : {t, z, Eigen::Vector3d(-z), side, Eigen::Vector3d(-side), Eigen::Vector3d((t + z).normalized())}) {
    const Eigen::Vector3d p = tip + d * (1.01 * reach), q = tip + d * (4 * reach);
    double score = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j + 1 < c.size(); ++j) score = std::min(score, segmentSegmentDistance(p, q, c[j], c[j + 1]));
    for (const Fixture& f : st.fixtures) score = std::min(score, segmentSegmentDistance(p, q, f.a, f.b) - f.radius + r);
    if (score > bestScore + 1e-12) {
      bestScore = score;
      best = d;
    }
  }
  return best;
}

// The warp stage (§5): `warpPath` fed follow-the-leader from a feed line behind its first
// vertex, the string's end leading and held by the arm (finger 0), with `posts` beside
// the warp's bends; one phase per link of the warp (its first `warpLinks` links: "warp: lay
// link j of N"), then one phase `restCaption` for the rest of the path, if any. The
// string is as long as the path.
void appendWarpFeed(Motion& m, const std::vector<Eigen::Vector3d>& warpPath, std::size_t warpLinks,
                    const std::vector<Fixture>& posts, bool rev, double r, double speed, const std::string& restCaption) {
  const double L = polylineLength(warpPath);
  const Eigen::Vector3d A0 = warpPath[0];
  auto feedPath = std::make_shared<std::vector<Eigen::Vector3d>>();
  // Feed line behind the first vertex, pointing away from the first link and upwards;
  // where that line comes within 1.2 rope diameters of the warp and loop it feeds, the
  // clearest direction instead (feedDirection).
  Eigen::Vector3d behind = (warpPath[0] - warpPath[1]).normalized();
  behind = (behind + Eigen::Vector3d(0, 0, 0.5)).normalized();
  {
    double clear = std::numeric_limits<double>::infinity();
    for (std::size_t j = 1; j + 1 < warpPath.size(); ++j)
      clear = std::min(clear, segmentSegmentDistance(A0 + 1e-9 * behind, A0 + L * behind, warpPath[j], warpPath[j + 1]));
    if (clear < 2.4 * r) behind = feedDirection(warpPath, L);
  }
  feedPath->push_back(A0 + L * behind);
  feedPath->insert(feedPath->end(), warpPath.begin(), warpPath.end());
  auto feedCum = std::make_shared<std::vector<double>>(cumulativeLengths(*feedPath));
  const std::vector<double> warpCum =
      cumulativeLengths(std::vector<Eigen::Vector3d>(warpPath.begin(), warpPath.begin() + warpLinks + 1));
  const double warpLen = warpCum.back();
  auto feedState = [=](double sigma) {
    MotionState st;
    st.chain = pathWindow(*feedPath, *feedCum, sigma, L);
    st.fingers.push_back({0, st.chain.back(), true});  // the arm holds the leading end
    st.fixtures = posts;
    return flipped(st, rev);
  };
  const int segs = static_cast<int>(warpLinks);
  for (int j = 0; j < segs; ++j) {
    const double a = warpCum[j], b = warpCum[j + 1];
    MotionPhase ph;
    ph.caption = "warp: lay link " + std::to_string(j + 1) + " of " + std::to_string(segs);
    ph.says = "The string is laid out around the posts";
    ph.duration = (b - a) / speed;
    ph.state = [feedState, a, b](double s) { return feedState(a + s * (b - a)); };
    m.phases.push_back(ph);
  }
  if (L - warpLen > 1e-12 * L) {
    const double a = warpLen, b = L;
    MotionPhase ph;
    ph.caption = restCaption;
    ph.says = "The rest of the string is held up as a loop";
    ph.duration = (b - a) / speed;
    ph.state = [feedState, a, b](double s) { return feedState(a + s * (b - a)); };
    m.phases.push_back(ph);
  }
}

}  // namespace

Result<Motion> weaveMotion(const AlignedDiagram& aligned, const WeaveResult& w, const FoldOptions& opt) {
  Oriented o = orient(aligned, w);
  const auto& A = o.chain;
  const std::size_t sb = o.stretchBegin, n = A.size() - 1;
  if (sb >= n) return Error::internal("weave: the aligned stretch is not inside the string");
  Motion m;
  m.kind = MotionKind::Weave;
  m.target = aligned.lift.code;
  auto radius = ropeRadiusFor(A, opt, "weave");
  if (!radius) return radius.error();
  m.ropeRadius = radius.value();
  m.fingerRadius = 0.5 * m.ropeRadius;  // fingertips are thinner than the rope
  const double r = m.ropeRadius;
  const std::vector<double> cumA = cumulativeLengths(A);
  const double reach = r + m.fingerRadius;  // rope radius + finger radius

  // The weaving sequences in the order the tip forms them (the reverse of Algorithm 4's
  // removals: the sequence nearest the string's start first), with the stretch of string
  // that carries the passes each one forms.
  const std::vector<double> passArcs = passArcLengths(aligned.lift, o.reversed);
  const std::vector<SequenceSpan> spans = sequenceSpans(aligned, w, passArcs);
  if (spans.empty()) return Error::internal("weave: the weave result has no weaving sequence");
  // The start of the aligned stretch, where the drag line begins.
  const double firstLen = (A[sb + 1] - A[sb]).norm();
  const double alignedStart = cumA[sb] + std::min(0.5 * firstLen, 6 * r);

  // The slack loop stands at the start of the first sequence formed. When that is the
  // aligned one (a single sequence), it stands at the aligned stretch's first vertex if
  // its legs fit 2.5 rope radii apart there and its sweep keeps 1.2 rope diameters from
  // the rest of the string, else at the clearest foot before the stretch if that is
  // clearer. Before a sequence that is not aligned, it stands at the clearest foot.
  Anchor an;
  if (spans.front().sequence == aligned.sequence) {
    an.k = sb;
    an.a0 = A[sb];
    const Eigen::Vector3d d = (A[sb + 1] - A[sb]).normalized();
    const double base = std::min(0.5 * firstLen, 6 * r);
    an.h = an.a0 + d * base;
    double clear = 0;
    an.up = chooseLoopUp(loopUp(sb > 0 ? A[sb - 1] : A[sb], A[sb], d), d, A, cumA, cumA[sb], base, an.a0, an.h,
                         0.5 * (cumA.back() - cumA[sb] - base), r, &clear);
    if (base < 2.5 * r || clear < 2.4 * r) {
      auto other = loopAnchor(A, cumA, previousArc(passArcs, spans.front().first), spans.front().first, r);
      if (other && other->clearance > std::min(clear, base)) {
        an = other.value();
      }
    }
  } else {
    auto chosen = loopAnchor(A, cumA, previousArc(passArcs, spans.front().first), spans.front().first, r);
    if (!chosen) return chosen.error();
    an = chosen.value();
  }
  const std::size_t k = an.k;
  const Eigen::Vector3d a0 = an.a0, h = an.h;
  const Eigen::Vector3d dir = (A[k + 1] - A[k]).normalized();
  const double base = (h - a0).norm();
  const double arcH = cumA[k] + (h - A[k]).norm();  // arc length of h on the finished string
  // The weft path the tip follows from h to the end of the string.
  auto weftPath = std::make_shared<std::vector<Eigen::Vector3d>>();
  weftPath->push_back(h);
  for (std::size_t j = k + 1; j <= n; ++j) weftPath->push_back(A[j]);
  auto weftCum = std::make_shared<std::vector<double>>(cumulativeLengths(*weftPath));
  const double D = weftCum->back();   // tip travel of the weft stage
  const double weftLen = base + D;    // string from a0 to the end
  // The warp laid before the loop: the string up to a0.
  auto warp = std::make_shared<std::vector<Eigen::Vector3d>>(A.begin(), A.begin() + k + 1);
  if ((a0 - A[k]).norm() > 1e-12) warp->push_back(a0);
  // The slack loop a0 → g1 → g2 → h holds the weft material not yet dragged: a U of
  // height H above the start of the drag line, held at its top corners by sliding fingers.
  auto loopHeight = [=](double travelled) { return std::max(0.0, 0.5 * (weftLen - travelled - base)); };
  const double H0 = loopHeight(0);
  // It rises on the side away from the last warp link, so it never folds back on it,
  // unless it would come near the rest of the string there (chooseLoopUp, with the anchor).
  const Eigen::Vector3d up = an.up;
  const Eigen::Vector3d g1 = a0 + up * H0, g2 = h + up * H0;
  // The loop's legs, and its top at the heights it sinks through, stay clear of the posts.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> loopSweep = {{a0, g1}, {h, g2}};
  for (int q = 0; q <= 10; ++q) loopSweep.emplace_back(a0 + up * (0.1 * q * H0), h + up * (0.1 * q * H0));
  const std::vector<Fixture> posts = warpPosts(A, k, r, loopSweep);
  const bool rev = o.reversed;

  // Warp stage: follow-the-leader feed along warp + loop, the string's end leading.
  std::vector<Eigen::Vector3d> warpPath(*warp);
  warpPath.push_back(g1);
  warpPath.push_back(g2);
  warpPath.push_back(h);
  appendWarpFeed(m, warpPath, warp->size() - 1, posts, rev, r, opt.speed, "warp: hold the weft as a loop");
  // Offset of a finger that lets go in [0, 0.3] (holding), backs off in [0.3, 0.5], and
  // comes back in [0.5, 1] to close again (one re-grasp).
  auto regraspOffset = [reach](double s) {
    const double far = 4 * reach, near = 1.01 * reach;
    if (s < 0.3) return near * (s / 0.3);
    if (s < 0.5) return near + (far - near) * ((s - 0.3) / 0.2);
    if (s < 0.7) return far - (far - near) * ((s - 0.5) / 0.2);
    return near * (1 - (s - 0.7) / 0.3);
  };
  const int mSeq = static_cast<int>(spans.size());
  auto sequenceName = [&](int q) {
    std::string s;
    for (int label : spans[q].labels) s += (s.empty() ? "" : " ") + std::to_string(label);
    return s;
  };
  // Re-grasp 1: the arm lets go of the end and two more fingers take the loop; the arm
  // takes the end again for the drag.
  {
    const std::vector<Eigen::Vector3d> loop = [&] {
      std::vector<Eigen::Vector3d> c(*warp);
      c.push_back(g1);
      c.push_back(g2);
      c.push_back(h);
      return c;
    }();
    const Eigen::Vector3d awayDir = dir;  // forward along the drag line, away from the loop
    MotionPhase ph;
    ph.caption = mSeq == 1 ? std::string("re-grasp 1: release the end, take the loop, grasp the end again")
                           : "re-grasp 1 of " + std::to_string(mSeq) + ": release the end, take the loop, grasp the end for " +
                                 sequenceName(0);
    ph.says = "Two fingers take the loop; the hand re-grasps the end";
    ph.duration = 1.5;
    ph.state = [=](double s) {
      MotionState st;
      st.chain = loop;
      const bool closed = s < 0.3 || s >= 0.7;
      st.fingers.push_back({0, h + awayDir * regraspOffset(s), closed});
      // Two more fingers come down onto the loop's top corners while the arm is away.
      const double u = std::clamp((s - 0.3) / 0.7, 0.0, 1.0);
      const double off = u < 0.5 ? 4 * reach - (4 * reach - 1.01 * reach) * (u / 0.5) : 1.01 * reach * (1 - (u - 0.5) / 0.5);
      st.fingers.push_back({1, g1 + up * off, u >= 0.5});
      st.fingers.push_back({2, g2 + up * off, u >= 0.5});
      st.fixtures = posts;
      return flipped(st, rev);
    };
    m.phases.push_back(ph);
  }
  // Weft stage: the end is dragged along the drag line through the aligned crossings.
  auto weftState = [=](double travelled) {
    MotionState st;
    st.chain = *warp;
    const double H = loopHeight(travelled);
    const Eigen::Vector3d c1 = a0 + up * H, c2 = h + up * H;
    if (H > 1e-12) {
      st.chain.push_back(c1);
      st.chain.push_back(c2);
    }
    auto rest = pathWindow(*weftPath, *weftCum, 0, std::max(travelled, 0.0));
    if (travelled <= 1e-12) rest = {h};
    for (const auto& p : rest)
      if ((p - st.chain.back()).norm() > 1e-12) st.chain.push_back(p);
    st.fingers.push_back({0, st.chain.back(), true});
    st.fingers.push_back({1, c1, true});
    st.fingers.push_back({2, c2, true});
    st.fixtures = posts;
    return flipped(st, rev);
  };
  // Tip travel [a, b] along the weft path, one phase per link it runs along.
  const auto& wc = *weftCum;
  auto travel = [&](double a, double b, const std::string& prefix, const std::string& says) {
    for (std::size_t j = 0; j + 1 < weftPath->size(); ++j) {
      const double lo = std::max(a, wc[j]), hi = std::min(b, wc[j + 1]);
      if (hi - lo <= 1e-12) continue;
      MotionPhase ph;
      ph.caption = prefix + " along link " + std::to_string(j + 1);
      ph.says = says;
      ph.duration = (hi - lo) / opt.speed;
      ph.state = [weftState, lo, hi](double s) { return weftState(lo + s * (hi - lo)); };
      m.phases.push_back(ph);
    }
  };
  if (mSeq == 1) {
    travel(0, D, "weft: drag the end", "The end is pulled through the crossings along the line");
  } else {
    // Sequence q is dragged from starts[q] to ends[q] (tip travel); the warp between two
    // sequences is laid by the arm leading the end; before each later sequence the arm
    // lets go of the end and grasps it again (one re-grasp per weaving sequence).
    std::vector<double> starts(mSeq, 0.0), ends(mSeq, D);
    for (int q = 1; q < mSeq; ++q) {
      const double prev = previousArc(passArcs, spans[q].first);
      double at = 0.5 * (prev + spans[q].first);
      if (spans[q].sequence == aligned.sequence && alignedStart > prev && alignedStart < spans[q].first) at = alignedStart;
      starts[q] = std::clamp(at - arcH, 0.0, D);
    }
    for (int q = 0; q + 1 < mSeq; ++q) {
      const double next = nextArc(passArcs, spans[q].last, cumA.back());
      ends[q] = std::clamp(0.5 * (spans[q].last + next) - arcH, starts[q], starts[q + 1]);
    }
    for (int q = 0; q < mSeq; ++q) {
      const std::string seq = "weft " + std::to_string(q + 1) + " of " + std::to_string(mSeq) + " (" + sequenceName(q) + ")";
      if (q > 0) {
        travel(ends[q - 1], starts[q], "warp: lay the end", "The end is laid along its path to the next crossings");
        const MotionState held = weftState(starts[q]);
        const Eigen::Vector3d tip = held.fingers[0].pos;
        const Eigen::Vector3d away = regraspDirection(held, rev, r, reach);
        MotionPhase ph;
        ph.caption = "re-grasp " + std::to_string(q + 1) + " of " + std::to_string(mSeq) +
                     ": release the end, grasp it again for " + sequenceName(q);
        ph.says = "The hand grasps the end again for the " + ordinal(q + 1) + " pass";
        ph.duration = 1.0;
        ph.state = [=](double s) {
          MotionState st = held;
          st.fingers[0].pos = tip + away * regraspOffset(s);
          st.fingers[0].holding = s < 0.3 || s >= 0.7;
          return st;
        };
        m.phases.push_back(ph);
      }
      travel(starts[q], ends[q], seq + ": drag the end",
             "The end is pulled through the crossings (pass " + std::to_string(q + 1) + " of " + std::to_string(mSeq) +
                 ")");
    }
  }
  // The loop is gone: the two loop fingers let go and rise; the string is the aligned lift.
  {
    const std::vector<Eigen::Vector3d> exact = aligned.lift.vertices;
    MotionPhase ph;
    ph.caption = "weft: release the loop fingers";
    ph.says = "The loop fingers let go: the knot is woven";
    ph.duration = 1.0;
    ph.state = [=](double s) {
      MotionState st;
      st.chain = exact;
      const double off = releaseOffset(s, reach);
      st.fingers.push_back({0, rev ? exact.front() : exact.back(), true});
      st.fingers.push_back({1, a0 + up * off, s < 0.4});
      st.fingers.push_back({2, h + up * off, s < 0.4});
      st.fixtures = posts;
      return st;  // the exact lift is already in the string's order
    };
    m.phases.push_back(ph);
  }
  m.links = static_cast<int>(A.size()) - 1 + 2;  // the aligned links plus the loop's two
  m.fingersUsed = 3;
  m.regrasps = mSeq;
  return m;
}

namespace {

// The caption of a weave phase played backwards, as a step of untangling with m pulls
// (first), and the same in plain words (second): the weave's sequence q of m is pulled
// out (m + 1 − q)-th, and its re-grasp q comes (m + 1 − q)-th, after that pull.
std::pair<std::string, std::string> untangleCaption(const std::string& weave, int m) {
  auto starts = [&](const std::string& p) { return weave.rfind(p, 0) == 0; };
  auto after = [&](const std::string& p) { return weave.substr(p.size()); };
  const std::string of = " of " + std::to_string(m);
  // The number q in "<prefix>q of m…", or 0.
  auto number = [&](const std::string& prefix) {
    std::size_t i = prefix.size(), q = 0;
    while (i < weave.size() && std::isdigit(static_cast<unsigned char>(weave[i]))) q = 10 * q + (weave[i++] - '0');
    return weave.compare(i, of.size(), of) == 0 ? static_cast<int>(q) : 0;
  };
  const std::string pullBack = "The end is pulled back through the crossings";
  if (starts("weft: release the loop fingers"))
    return {"take the loop: two fingers close on the string at the drag line",
            "Two fingers take the string at the line of crossings"};
  if (starts("weft: drag the end")) return {"pull the end back" + after("weft: drag the end"), pullBack};
  if (starts("weft ")) {
    const int q = number("weft ");
    const std::size_t open = weave.find(" ("), drag = weave.find("): drag the end");
    if (q > 0 && open != std::string::npos && drag != std::string::npos)
      return {"pull " + std::to_string(m + 1 - q) + of + weave.substr(open, drag + 1 - open) + ": the end back" +
                  weave.substr(drag + std::string("): drag the end").size()),
              "The end is pulled back through (pull " + std::to_string(m + 1 - q) + of + ")"};
  }
  if (starts("re-grasp 1: "))
    return {"re-grasp 1: release the end, let go of the loop, grasp the end again",
            "The loop is let go and the hand re-grasps the end"};
  if (starts("re-grasp ")) {
    const int q = number("re-grasp ");
    if (q > 0)
      return {"re-grasp " + std::to_string(m + 1 - q) + of + ": release the end" +
                  (q == 1 ? ", let go of the loop," : "") + " and grasp it again",
              "The hand lets go of the end and takes it again"};
  }
  if (starts("warp: lay the end"))
    return {"warp: draw the end back" + after("warp: lay the end"), "The end is drawn back along the string"};
  if (starts("warp: hold the weft as a loop")) return {"warp: pay the loop out", "The loop is let out"};
  if (starts("warp: lay link"))
    return {"warp: take up link" + after("warp: lay link"), "The string is taken up from around the posts"};
  if (starts("warp: let go of the end")) return {"warp: grasp the end", "The hand takes the end"};
  return {weave, ""};
}

// A weave played backwards as an untangle (§6): its phases in reverse order, each run
// from its end to its start, captioned as steps of untangling; ends where the weave
// starts, with a straight string.
Motion playedBackwards(const Motion& woven) {
  Motion m;
  m.kind = MotionKind::Untangle;
  m.target = woven.target;
  m.finalIsUnknot = true;
  m.ropeRadius = woven.ropeRadius;
  m.fingerRadius = woven.fingerRadius;
  m.links = woven.links;
  m.fingersUsed = woven.fingersUsed;
  m.regrasps = woven.regrasps;
  for (auto it = woven.phases.rbegin(); it != woven.phases.rend(); ++it) {
    MotionPhase ph;
    std::tie(ph.caption, ph.says) = untangleCaption(it->caption, woven.regrasps);
    ph.duration = it->duration;
    ph.state = [f = it->state](double s) { return f(1 - s); };
    m.phases.push_back(ph);
  }
  return m;
}

// Least distance from a rod (capsule a..b) to a state's string and fingers, less what
// they need: the string the two radii, a finger the rod's and its own.
double rodClearance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const MotionState& st, double r, double rf,
                    double rodR) {
  double clear = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j + 1 < st.chain.size(); ++j)
    clear = std::min(clear, segmentSegmentDistance(a, b, st.chain[j], st.chain[j + 1]) - (r + rodR));
  for (const FingerState& f : st.fingers) clear = std::min(clear, pointSegmentDistance(f.pos, a, b) - (rf + rodR));
  return clear;
}

// The rod of the untangling: a capsule of radius `radius` beside the drag line (from
// `start` along `dir`, `length` long) that slides in along its own axis from beyond the
// end of the line. at(extent) is the rod when it has slid in by extent ∈ [0, 1].
struct Rod {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero(), dir = Eigen::Vector3d::UnitX();
  double length = 0, radius = 0;
  Fixture at(double extent) const {
    Fixture f;
    f.kind = Fixture::Kind::Rod;
    f.radius = radius;
    const Eigen::Vector3d shift = dir * (length * (1 - extent));
    f.a = a + shift;
    f.b = b + shift;
    return f;
  }
};

// The first offset of the rod from the line (to a side, above or below, growing) for
// which `clear(a, b, sweptEnd)` holds: a..b the rod in place, a..sweptEnd all it sweeps.
Result<Rod> placeRod(const Eigen::Vector3d& start, const Eigen::Vector3d& dir, double length, double r,
                     const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&, const Eigen::Vector3d&)>& clear,
                     const std::string& motion) {
  const Eigen::Vector3d upDir = upPerpendicular(dir), sideDir = dir.cross(upDir).normalized();
  Rod rod;
  rod.dir = dir;
  rod.length = length;
  rod.radius = r;
  for (double scale : {1.6, 2.5, 4.0, 6.0, 9.0})
    for (const Eigen::Vector3d& offDir : {sideDir, Eigen::Vector3d(-sideDir), upDir, Eigen::Vector3d(-upDir)}) {
      rod.a = start + offDir * (2 * r * scale) - dir * (4 * r);
      rod.b = rod.a + dir * length;
      if (clear(rod.a, rod.b, rod.b + dir * length)) return rod;
    }
  return Error::internal(motion + ": no clear place for the rod beside the drag line");
}

}  // namespace

Result<Motion> untangleMotion(const AlignedDiagram& aligned, const WeaveResult& w, const FoldOptions& opt) {
  // §6 is the weave played backwards: "with each pull of the string, we remove all
  // consecutive weft crossings that extend to the current end of the string". The end is
  // pulled back along the straight line of the aligned weft crossings, with a rod laid
  // beside them, while the string it frees gathers in a loop at the start of the line;
  // then, for each further weaving sequence, one re-grasp and one pull; the warp is taken
  // up last. Crossings go in Algorithm 4's order; the string ends straight.
  auto woven = weaveMotion(aligned, w, opt);
  if (!woven) return Error::internal("untangle: " + woven.error().message);
  Oriented o = orient(aligned, w);
  const auto& A = o.chain;
  const std::size_t sb = o.stretchBegin, n = A.size() - 1;
  Motion m = playedBackwards(woven.value());
  const double r = m.ropeRadius, rf = m.fingerRadius;
  std::vector<MotionPhase> back = std::move(m.phases);
  m.phases.clear();
  // The first pull (the aligned sequence) runs until the first re-grasp.
  std::size_t firstPullEnd = 0;
  while (firstPullEnd < back.size() && back[firstPullEnd].caption.rfind("re-grasp", 0) != 0) ++firstPullEnd;

  // The rod, placed where it keeps clear of the string and the fingers while it slides
  // in, through the first pull, and while it slides out.
  const double rodR = r;
  const Eigen::Vector3d dir = (A[n] - A[sb]).normalized();
  const MotionState first = back.front().state(0);
  const MotionState last = back[firstPullEnd == back.size() ? back.size() - 1 : firstPullEnd].state(0);
  std::vector<MotionState> during;
  for (std::size_t i = 0; i < firstPullEnd; ++i)
    for (int q = 0; q <= 24; ++q) during.push_back(back[i].state(q / 24.0));
  const double margin = 0.05 * (r + rodR);
  auto rodPlaced = placeRod(
      A[sb], dir, (A[n] - A[sb]).norm() + 8 * r, rodR,
      [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& swept) {
        if (rodClearance(a, swept, first, r, rf, rodR) < margin || rodClearance(a, swept, last, r, rf, rodR) < margin)
          return false;
        for (const MotionState& st : during)
          if (rodClearance(a, b, st, r, rf, rodR) < margin) return false;
        return true;
      },
      "untangle");
  if (!rodPlaced) return rodPlaced.error();
  const Rod rod = rodPlaced.value();
  auto rodAt = [rod](double extent) { return rod.at(extent); };
  {
    MotionPhase ph;
    ph.caption = "lay the rod along the weft crossings";
    ph.says = "A rod is laid beside the line of crossings";
    ph.duration = 1.5;
    ph.state = [first, rodAt](double s) {
      MotionState st = first;
      st.fixtures.push_back(rodAt(s));
      return st;
    };
    m.phases.push_back(ph);
  }
  for (std::size_t i = 0; i < back.size(); ++i) {
    if (i == firstPullEnd) {
      MotionPhase ph;
      ph.caption = "withdraw the rod";
      ph.says = "The rod is taken away";
      ph.duration = 1.5;
      ph.state = [last, rodAt](double s) {
        MotionState st = last;
        if (s < 1) st.fixtures.push_back(rodAt(1 - s));
        return st;
      };
      m.phases.push_back(ph);
    }
    MotionPhase ph = back[i];
    if (i < firstPullEnd)
      ph.state = [f = back[i].state, rodAt](double s) {
        MotionState st = f(s);
        st.fixtures.push_back(rodAt(1));
        return st;
      };
    m.phases.push_back(ph);
  }
  if (firstPullEnd == back.size()) return Error::internal("untangle: the weave it reverses has no re-grasp");
  return m;
}

Result<Motion> layWarpMotion(const Lift& target, const FoldOptions& opt) {
  const std::vector<Eigen::Vector3d>& A = target.vertices;
  if (A.size() < 2) return Error::input("weave: the target chain is empty");
  Motion m;
  m.kind = MotionKind::Weave;
  m.target = target.code;
  auto radius = ropeRadiusFor(A, opt, "weave");
  if (!radius) return radius.error();
  m.ropeRadius = radius.value();
  m.fingerRadius = 0.5 * m.ropeRadius;  // fingertips are thinner than the rope
  const double r = m.ropeRadius, reach = r + m.fingerRadius;
  const std::size_t n = A.size() - 1;
  const std::vector<Fixture> posts = warpPosts(A, n, r);
  // Every crossing is a warp crossing: the warp stage lays the whole string.
  appendWarpFeed(m, A, n, posts, false, r, opt.speed, "");
  // The arm lets go of the end and rises; the string lies as the target exactly.
  const Eigen::Vector3d up = upPerpendicular((A[n] - A[n - 1]).normalized());
  MotionPhase ph;
  ph.caption = "warp: let go of the end";
  ph.says = "The hand lets go: the string lies as the knot";
  ph.duration = 1.0;
  ph.state = [=](double s) {
    MotionState st;
    st.chain = A;
    st.fingers.push_back({0, A[n] + up * releaseOffset(s, reach), s < 0.4});
    st.fixtures = posts;
    return st;
  };
  m.phases.push_back(ph);
  m.links = static_cast<int>(n);
  m.fingersUsed = 1;
  m.regrasps = 0;
  return m;
}

Result<Motion> takeUpWarpMotion(const Lift& target, const FoldOptions& opt) {
  auto laid = layWarpMotion(target, opt);
  if (!laid) return Error::internal("untangle: " + laid.error().message);
  return playedBackwards(laid.value());
}

Result<Motion> untanglePullThrough(const AlignedDiagram& aligned, const WeaveResult& w, const FoldOptions& opt) {
  Oriented o = orient(aligned, w);
  const auto& A = o.chain;
  const std::size_t sb = o.stretchBegin, n = A.size() - 1;
  if (sb >= n) return Error::internal("untangle (pull-through): the aligned stretch is not inside the string");
  Motion m;
  m.kind = MotionKind::Untangle;
  m.target = aligned.lift.code;
  m.finalIsUnknot = true;
  auto radius = ropeRadiusFor(A, opt, "untangle (pull-through)");
  if (!radius) return radius.error();
  m.ropeRadius = radius.value();
  m.fingerRadius = 0.5 * m.ropeRadius;  // fingertips are thinner than the rope
  const double r = m.ropeRadius, rf = m.fingerRadius, L = polylineLength(A);
  const Eigen::Vector3d dir = (A[n] - A[sb]).normalized();
  // Pull: the string slides along its own path and out along the drag line.
  auto path = std::make_shared<std::vector<Eigen::Vector3d>>(A);
  path->push_back(A[n] + dir * (L + 1));
  auto cum = std::make_shared<std::vector<double>>(cumulativeLengths(*path));
  // The rod lies beside the drag line and slides in along its own axis, clear of the
  // path the string occupies during the motion.
  const double rodR = r;
  auto rodPlaced = placeRod(
      A[sb], dir, (A[n] - A[sb]).norm() + 8 * r, rodR,
      [&](const Eigen::Vector3d& a, const Eigen::Vector3d&, const Eigen::Vector3d& swept) {
        double clear = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j + 1 < path->size(); ++j)
          clear = std::min(clear, segmentSegmentDistance(a, swept, (*path)[j], (*path)[j + 1]));
        return clear >= (r + rodR) * 1.05;
      },
      "untangle (pull-through)");
  if (!rodPlaced) return rodPlaced.error();
  const Rod rod = rodPlaced.value();
  auto rodAt = [rod](double extent) { return rod.at(extent); };
  const bool rev = o.reversed;
  {
    MotionPhase ph;
    ph.caption = "lay the rod along the weft crossings";
    ph.says = "A rod is laid by the crossings; the hand takes the end";
    ph.duration = 1.5;
    ph.state = [=](double s) {
      MotionState st;
      st.chain = A;
      st.fixtures.push_back(rodAt(s));
      // The arm comes in along the line and closes on the end of the string.
      const double reach = r + rf;
      const double off = s < 0.6 ? reach * (1.01 + 3 * (1 - s / 0.6)) : reach * 1.01 * (1 - (s - 0.6) / 0.4);
      st.fingers.push_back({0, A[n] + dir * off, s >= 0.6});
      return flipped(st, rev);
    };
    m.phases.push_back(ph);
  }
  {
    MotionPhase ph;
    ph.caption = "pull the end along the rod";
    ph.says = "The end is pulled out along the rod, through the crossings";
    ph.duration = L / opt.speed;
    ph.state = [=](double s) {
      MotionState st;
      st.chain = pathWindow(*path, *cum, s * L, L);
      st.fixtures.push_back(rodAt(1));
      st.fingers.push_back({0, st.chain.back(), true});
      return flipped(st, rev);
    };
    m.phases.push_back(ph);
  }
  {
    MotionPhase ph;
    ph.caption = "withdraw the rod";
    ph.says = "The rod is taken away";
    ph.duration = 1.5;
    ph.state = [=](double s) {
      MotionState st;
      st.chain = pathWindow(*path, *cum, L, L);
      if (s < 1) st.fixtures.push_back(rodAt(1 - s));
      st.fingers.push_back({0, st.chain.back(), true});
      return flipped(st, rev);
    };
    m.phases.push_back(ph);
  }
  m.links = static_cast<int>(A.size()) - 1;
  m.fingersUsed = 1;
  m.regrasps = 1;  // the one grasp of the end
  return m;
}

}  // namespace knot::core
