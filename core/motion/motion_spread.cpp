#include "core/motion/motion_spread.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/diagram/certificate.hpp"
#include "core/diagram/polyline_geometry.hpp"

namespace knot::core {
namespace {

using Chain = std::vector<Eigen::Vector3d>;

double diameterOf(const Chain& c) {
  Eigen::Vector3d lo = c.front(), hi = c.front();
  for (const auto& p : c) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Interior angle at vertex v (degrees).
double cornerAt(const Chain& c, std::size_t v) {
  const Eigen::Vector3d a = c[v - 1] - c[v], b = c[v + 1] - c[v];
  const double na = a.norm(), nb = b.norm();
  if (na <= 0 || nb <= 0) return 0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0)) * 180 / M_PI;
}

// The worst figures of a chain and what the greedy search compares.
struct Figures {
  double clearance = std::numeric_limits<double>::infinity();  // least non-adjacent distance / size
  double corner = 180;                                         // sharpest interior angle
  std::size_t a = 0, b = 0;                                    // the closest non-adjacent segments
  std::size_t v = 0;                                           // the sharpest corner
  double score = 0;    // min(clearance / target, corner / minCorner, 1)
  double deficit = 0;  // how far all pairs and corners are below target, summed
  // The clearance and corner figures alone, each at most 1 (the local spread compares both).
  double clearanceScore = 0, cornerScore = 0;
};

// Which segments and corners a local spread measures (SpreadOptions::movable), and the
// segments near enough to them to matter.
struct Local {
  std::vector<char> touched;       // per segment: it has a movable vertex
  std::vector<std::size_t> seg;    // the touched segments
  std::vector<char> corner;        // per vertex: its corner moves with a movable vertex
  std::vector<std::size_t> near;   // segments that can come within the target of a touched one
};

bool isMovable(const SpreadOptions& o, std::size_t v) {
  return o.movable.empty() || std::find(o.movable.begin(), o.movable.end(), v) != o.movable.end();
}

// A corner of `th` degrees at vertex v, counted into the figures.
void addCorner(Figures& f, std::size_t v, double th, const SpreadOptions& o) {
  if (th < f.corner) f.corner = th, f.v = v;
  if (th < o.minCornerDeg) f.deficit += (o.minCornerDeg - th) / o.minCornerDeg;
}

// The scores of figures whose clearance and corner are counted.
void scoreFigures(Figures& f, const SpreadOptions& o) {
  f.clearanceScore = std::min(f.clearance / o.targetClearance, 1.0);
  f.cornerScore = std::min(f.corner / o.minCornerDeg, 1.0);
  f.score = std::min(f.clearanceScore, f.cornerScore);
}

Figures figuresOf(const Chain& chain, const SpreadOptions& o, const Local* local = nullptr) {
  Figures f;
  Chain flat;
  if (o.planar)
    for (const auto& p : chain) flat.emplace_back(p.x(), p.y(), 0.0);
  const Chain& c = o.planar ? flat : chain;
  const double size = diameterOf(c), want = o.targetClearance * size;
  const std::size_t n = c.size() - 1;
  auto pair = [&](std::size_t i, std::size_t j) {
    const double d = segmentSegmentDistance(c[i], c[i + 1], c[j], c[j + 1]);
    if (o.planar && d <= 1e-12 * size) return;  // they cross in projection
    if (d / size < f.clearance) f.clearance = d / size, f.a = std::min(i, j), f.b = std::max(i, j);
    if (d < want) f.deficit += (want - d) / want;
  };
  if (local) {
    // Pairs with a touched segment, each once.
    for (std::size_t i : local->seg)
      for (std::size_t j : local->near) {
        if ((j > i ? j - i : i - j) < 2 || (local->touched[j] && j < i)) continue;
        pair(i, j);
      }
  } else {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 2; j < n; ++j) pair(i, j);
  }
  for (std::size_t v = 1; v < n; ++v)
    if (!local || local->corner[v]) addCorner(f, v, cornerAt(c, v), o);
  scoreFigures(f, o);
  return f;
}

// The global spread improves the worst figure; the local one never makes either figure
// worse and improves one of them (or, both equal, the deficit).
bool better(const Figures& x, const Figures& y, bool local) {
  if (local) {
    if (x.clearanceScore < y.clearanceScore * (1 - 1e-9) || x.cornerScore < y.cornerScore * (1 - 1e-9))
      return false;
    if (x.clearanceScore > y.clearanceScore * (1 + 1e-9) || x.cornerScore > y.cornerScore * (1 + 1e-9))
      return true;
    return x.deficit < y.deficit * (1 - 1e-9);
  }
  if (x.score > y.score * (1 + 1e-9)) return true;
  return x.score >= y.score && x.deficit < y.deficit * (1 - 1e-9);
}

// A certified lift of the chain's own projection, or an error.
Result<std::pair<Diagram, Lift>> certifyChain(const GaussCode& code, const Chain& c,
                                              const std::string& method) {
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : c) xy.emplace_back(p.x(), p.y());
  auto d = certifyDiagram(code, xy, method);
  if (!d) return d.error();
  auto l = certifyLift(d.value(), c, method);
  if (!l) return l.error();
  return std::make_pair(d.value(), l.value());
}

// A move that may improve a figure: the vertex, a unit direction, and whether it serves
// the closest pair (steps on the pair's scale) or a corner (steps on its links' scale).
struct Move {
  std::size_t v;
  Eigen::Vector3d dir;
  bool forPair;
};

// Moves that may improve the worst figure (both figures, for a local spread).
std::vector<Move> movesFor(const Chain& c, const Figures& f, const SpreadOptions& o, bool local) {
  std::vector<Move> out;
  bool forPair = true;
  auto add = [&](std::size_t v, Eigen::Vector3d d) {
    if (std::find(o.pinned.begin(), o.pinned.end(), v) != o.pinned.end() || !isMovable(o, v)) return;
    if (o.planar) d.z() = 0;
    if (d.norm() < 1e-300) return;
    out.push_back({v, d.normalized(), forPair});
  };
  // Away from the other segment; across it in the plane when the two nearly meet.
  auto away = [&](std::size_t v, std::size_t s) {
    const Eigen::Vector3d x = c[v], q = closestOnSegment(x, c[s], c[s + 1]);
    const double size = diameterOf(c);
    if ((x - q).norm() > 1e-9 * size) add(v, x - q);
    const Eigen::Vector3d t = c[s + 1] - c[s];
    const Eigen::Vector3d perp(-t.y(), t.x(), 0);
    add(v, perp);
    add(v, -perp);
  };
  const bool pairWorst = f.clearance / o.targetClearance <= f.corner / o.minCornerDeg;
  if (local ? f.clearanceScore < 1 && std::isfinite(f.clearance) : pairWorst) {
    for (std::size_t v : {f.a, f.a + 1}) away(v, f.b);
    for (std::size_t v : {f.b, f.b + 1}) away(v, f.a);
  }
  if (local ? f.cornerScore < 1 : !pairWorst) {
    forPair = false;
    const std::size_t v = f.v;
    const Eigen::Vector3d ua = (c[v - 1] - c[v]).normalized(), ub = (c[v + 1] - c[v]).normalized();
    add(v, -(ua + ub));               // the corner moves out of its wedge
    add(v - 1, c[v - 1] - c[v + 1]);  // or its neighbours move apart
    add(v + 1, c[v + 1] - c[v - 1]);
  }
  return out;
}

// The fallback moves: every vertex of the worst pair or corner (both, for a local
// spread) along the axes.
std::vector<Move> axisMoves(const Figures& f, const SpreadOptions& o, std::size_t n, bool local) {
  std::vector<std::pair<std::size_t, bool>> vs;
  const bool pairWorst = f.clearance / o.targetClearance <= f.corner / o.minCornerDeg;
  if (local ? f.clearanceScore < 1 && std::isfinite(f.clearance) : pairWorst)
    for (std::size_t v : {f.a, f.a + 1, f.b, f.b + 1}) vs.push_back({v, true});
  if (local ? f.cornerScore < 1 : !pairWorst)
    for (std::size_t v : {f.v - 1, f.v, f.v + 1}) vs.push_back({v, false});
  std::vector<Move> out;
  for (const auto& [v, forPair] : vs) {
    if (v > n || std::find(o.pinned.begin(), o.pinned.end(), v) != o.pinned.end() || !isMovable(o, v)) continue;
    for (int k = 0; k < (o.planar ? 2 : 3); ++k)
      for (double sign : {1.0, -1.0}) out.push_back({v, sign * Eigen::Vector3d::Unit(k), forPair});
  }
  return out;
}

double stepBase(const Chain& c, std::size_t v) {
  double l = std::numeric_limits<double>::infinity();
  if (v > 0) l = std::min(l, (c[v] - c[v - 1]).norm());
  if (v + 1 < c.size()) l = std::min(l, (c[v + 1] - c[v]).norm());
  return l;
}

// What a local spread measures on chain c: the touched segments and corners, and the
// segments whose boxes come within the target clearance plus the largest step of them.
Local localOf(const Chain& c, const SpreadOptions& o) {
  const std::size_t n = c.size() - 1;
  Local l;
  l.touched.assign(n, 0);
  l.corner.assign(n + 1, 0);
  double step = 0;
  for (std::size_t v : o.movable) {
    if (v > n) continue;
    if (v < n) l.touched[v] = 1;
    if (v > 0) l.touched[v - 1] = 1;
    for (std::size_t w : {v - 1, v, v + 1})
      if (w >= 1 && w < n) l.corner[w] = 1;
    step = std::max(step, 0.3 * stepBase(c, v));
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t s = 0; s < n; ++s)
    if (l.touched[s]) {
      l.seg.push_back(s);
      lo = lo.cwiseMin(c[s].cwiseMin(c[s + 1]));
      hi = hi.cwiseMax(c[s].cwiseMax(c[s + 1]));
    }
  Chain flat;
  if (o.planar)
    for (const auto& p : c) flat.emplace_back(p.x(), p.y(), 0.0);
  const double reach = o.targetClearance * diameterOf(o.planar ? flat : c) * (1 + 1e-6) + 2 * step;
  for (std::size_t s = 0; s < n; ++s) {
    Eigen::Vector3d a = c[s].cwiseMin(c[s + 1]), b = c[s].cwiseMax(c[s + 1]);
    if (o.planar) a.z() = lo.z(), b.z() = hi.z();
    if ((a.array() <= hi.array() + reach).all() && (b.array() >= lo.array() - reach).all()) l.near.push_back(s);
  }
  return l;
}

// The global spread's figures kept move by move: every pair's distance is stored, so that
// a trial moving one vertex recomputes only the pairs of its two segments (and the three
// corners it changes) instead of all of them. The figures are those figuresOf gives (the
// same pairs, corners, score and deficit; of equally close pairs, the first in order).
class Tracked {
 public:
  Tracked(const Chain& chain, const SpreadOptions& o) : o_(o) {
    c_ = flatIf(chain);
    n_ = c_.size() - 1;
    size_ = diameterOf(c_);
    d_.assign(n_ * n_, kInf);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = i + 2; j < n_; ++j) d_[i * n_ + j] = d_[j * n_ + i] = distance(c_, i, j, size_);
    rowMin_.assign(n_, kInf);
    rowArg_.assign(n_, 0);
    for (std::size_t i = 0; i < n_; ++i) rescan(i);
    angle_.assign(n_ + 1, 180);
    for (std::size_t v = 1; v < n_; ++v) angle_[v] = cornerAt(c_, v);
    current_ = evaluate(n_, {}, {}, size_);
  }

  const Figures& figures() const { return current_; }

  // The figures of the current chain with vertex v moved to `to` (planar: its z ignored).
  Figures trial(std::size_t v, const Eigen::Vector3d& to) {
    Chain t = c_;
    t[v] = to;
    if (o_.planar) t[v].z() = 0;
    trialV_ = v;
    trialPoint_ = t[v];
    trialSize_ = diameterOf(t);
    trialRows_.clear();
    for (std::size_t s : segmentsOf(v)) {
      std::vector<double> row(n_, kInf);
      for (std::size_t j = 0; j < n_; ++j)
        if ((j > s ? j - s : s - j) >= 2) row[j] = distance(t, s, j, trialSize_);
      trialRows_.emplace_back(s, std::move(row));
    }
    trialAngles_.clear();
    for (std::size_t w : {v - 1, v, v + 1})
      if (w >= 1 && w < n_) trialAngles_.emplace_back(w, cornerAt(t, w));
    trialFigures_ = evaluate(n_, trialRows_, trialAngles_, trialSize_);
    return trialFigures_;
  }

  // Keeps the last trial.
  void accept() {
    const std::size_t v = trialV_;
    c_[v] = trialPoint_;
    size_ = trialSize_;
    for (const auto& [s, row] : trialRows_) {
      for (std::size_t j = 0; j < n_; ++j) {
        const double old = d_[j * n_ + s];
        d_[s * n_ + j] = d_[j * n_ + s] = row[j];
        if (j == s || (j > s ? j - s : s - j) < 2) continue;
        // Row j: the pair got closer, or its closest partner moved away.
        if (row[j] < rowMin_[j] || (row[j] == rowMin_[j] && s < rowArg_[j])) {
          rowMin_[j] = row[j];
          rowArg_[j] = s;
        } else if (rowArg_[j] == s && row[j] > old) {
          rescan(j);
        }
      }
    }
    for (const auto& [s, row] : trialRows_) rescan(s);
    for (const auto& [w, a] : trialAngles_) angle_[w] = a;
    // Figures from the stored distances alone (the deficit summed afresh, no drift).
    current_ = evaluate(n_, {}, {}, size_);
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  Chain flatIf(const Chain& c) const {
    if (!o_.planar) return c;
    Chain f;
    for (const auto& p : c) f.emplace_back(p.x(), p.y(), 0.0);
    return f;
  }
  std::vector<std::size_t> segmentsOf(std::size_t v) const {
    std::vector<std::size_t> out;
    if (v >= 1) out.push_back(v - 1);
    if (v < n_) out.push_back(v);
    return out;
  }
  // A pair's distance as figuresOf counts it: +inf for pairs that cross in projection
  // when planar (their heights keep them apart).
  double distance(const Chain& c, std::size_t i, std::size_t j, double size) const {
    if (i > j) std::swap(i, j);  // in the order figuresOf measures it
    const double d = segmentSegmentDistance(c[i], c[i + 1], c[j], c[j + 1]);
    return o_.planar && d <= 1e-12 * size ? kInf : d;
  }
  void rescan(std::size_t i) {
    rowMin_[i] = kInf;
    rowArg_[i] = 0;
    for (std::size_t j = 0; j < n_; ++j)
      if (d_[i * n_ + j] < rowMin_[i]) rowMin_[i] = d_[i * n_ + j], rowArg_[i] = j;
  }

  // The figures with the rows and corners given replaced (a trial), the stored ones else.
  Figures evaluate(std::size_t n, const std::vector<std::pair<std::size_t, std::vector<double>>>& rows,
                   const std::vector<std::pair<std::size_t, double>>& angles, double size) const {
    Figures f;
    const double want = o_.targetClearance * size;
    auto replaced = [&](std::size_t i) -> const std::vector<double>* {
      for (const auto& [s, row] : rows)
        if (s == i) return &row;
      return nullptr;
    };
    auto at = [&](std::size_t i, std::size_t j) {
      if (const auto* r = replaced(i)) return (*r)[j];
      if (const auto* r = replaced(j)) return (*r)[i];
      return d_[i * n + j];
    };
    double best = kInf;
    std::size_t a = 0, b = 0;
    auto consider = [&](double d, std::size_t i, std::size_t j) {
      const std::size_t lo = std::min(i, j), hi = std::max(i, j);
      if (d < best || (d == best && std::make_pair(lo, hi) < std::make_pair(a, b))) best = d, a = lo, b = hi;
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (replaced(i)) {
        for (std::size_t j = 0; j < n; ++j) consider(at(i, j), i, j);
      } else if (!replaced(rowArg_[i])) {
        consider(rowMin_[i], i, rowArg_[i]);
      } else {
        for (std::size_t j = 0; j < n; ++j) consider(at(i, j), i, j);
      }
    }
    f.clearance = best / size;
    f.a = a;
    f.b = b;
    auto below = [&](double d) { return d < want ? (want - d) / want : 0.0; };
    if (!rows.empty() && size == size_) {
      // Only the moved segments' pairs change (they are never paired with each other).
      f.deficit = pairDeficit_;
      for (const auto& [s, row] : rows)
        for (std::size_t j = 0; j < n; ++j) f.deficit += below(row[j]) - below(d_[s * n + j]);
    } else {
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 2; j < n; ++j) f.deficit += below(at(i, j));
    }
    if (rows.empty()) pairDeficit_ = f.deficit;
    for (std::size_t v = 1; v < n; ++v) {
      double th = angle_[v];
      for (const auto& [w, x] : angles)
        if (w == v) th = x;
      addCorner(f, v, th, o_);
    }
    scoreFigures(f, o_);
    return f;
  }

  const SpreadOptions& o_;
  Chain c_;
  std::size_t n_ = 0;
  double size_ = 0;
  std::vector<double> d_;  // n × n, +inf for adjacent pairs and the diagonal
  std::vector<double> rowMin_;
  std::vector<std::size_t> rowArg_;
  std::vector<double> angle_;
  mutable double pairDeficit_ = 0;  // the pairs' part of the current deficit
  Figures current_;
  std::size_t trialV_ = 0;
  Eigen::Vector3d trialPoint_ = Eigen::Vector3d::Zero();
  double trialSize_ = 0;
  std::vector<std::pair<std::size_t, std::vector<double>>> trialRows_;
  std::vector<std::pair<std::size_t, double>> trialAngles_;
  Figures trialFigures_;
};

struct Spread {
  Diagram diagram;
  Lift lift;
  SpreadReport report;
};

Result<Spread> spread(const Lift& lift, const SpreadOptions& o) {
  if (lift.vertices.size() < 3) return Error::input("spread: the chain has fewer than two links");
  Chain c = lift.vertices;
  auto start = certifyChain(lift.code, c, lift.method);
  if (!start) return Error::internal("spread: the configuration is not certified: " + start.error().message);
  Spread out{start->first, start->second, {}};
  const bool local = !o.movable.empty();
  Local region;
  std::optional<Tracked> tracked;  // the global spread's figures, kept move by move
  if (local) region = localOf(c, o);
  else tracked.emplace(c, o);
  Figures f = local ? figuresOf(c, o, &region) : tracked->figures();
  out.report.clearanceBefore = f.clearance;
  out.report.cornerBefore = f.corner;
  while (out.report.moves < o.maxMoves && f.score < 1) {
    bool moved = false;
    auto moves = movesFor(c, f, o, local);
    for (const auto& m : axisMoves(f, o, c.size() - 1, local)) moves.push_back(m);
    for (std::size_t mi = 0; mi < moves.size() && !moved; ++mi) {
      const Move& mv = moves[mi];
      // Steps scale with the local feature: a squeezed pair needs small moves; a corner
      // opens by moves on the scale of its links.
      const double base =
          mv.forPair ? std::min(stepBase(c, mv.v), 30 * f.clearance * diameterOf(c)) : stepBase(c, mv.v);
      for (double frac : {0.3, 0.1, 0.03, 0.01, 0.003, 0.001}) {
        Chain trial = c;
        trial[mv.v] += frac * base * mv.dir;
        const Figures g = local ? figuresOf(trial, o, &region) : tracked->trial(mv.v, trial[mv.v]);
        if (!better(g, f, local)) continue;
        auto cert = certifyChain(lift.code, trial, lift.method);
        if (!cert) continue;
        c = std::move(trial);
        out.diagram = cert->first;
        out.lift = cert->second;
        ++out.report.moves;
        moved = true;
        if (local) {
          region = localOf(c, o);
          f = figuresOf(c, o, &region);
        } else {
          tracked->accept();
          f = tracked->figures();
        }
        break;
      }
    }
    if (!moved) break;
  }
  out.report.clearanceAfter = f.clearance;
  out.report.cornerAfter = f.corner;
  return out;
}

}  // namespace

SpreadReport spreadFigures(const std::vector<Eigen::Vector3d>& chain) {
  SpreadReport r;
  if (chain.size() < 3) return r;
  const Figures f = figuresOf(chain, SpreadOptions{});
  r.clearanceBefore = r.clearanceAfter = f.clearance;
  r.cornerBefore = r.cornerAfter = f.corner;
  return r;
}

Result<Lift> spreadLift(const Lift& lift, const SpreadOptions& options, SpreadReport* report) {
  auto s = spread(lift, options);
  if (!s) return s.error();
  if (report) *report = s->report;
  return s->lift;
}

std::vector<std::size_t> alignedLiftIndices(const AlignedDiagram& a) {
  const auto& chain = a.lift.vertices;
  std::vector<std::size_t> toLift(a.diagram.vertices.size(), 0);
  for (std::size_t i = 0, j = 0; i < a.diagram.vertices.size(); ++i) {
    while (j + 1 < chain.size() && (chain[j].head<2>() - a.diagram.vertices[i]).norm() > 1e-9) ++j;
    toLift[i] = j;
    if (j + 1 < chain.size()) ++j;
  }
  return toLift;
}

Result<AlignedDiagram> spreadAligned(const AlignedDiagram& aligned, SpreadOptions options,
                                     SpreadReport* report) {
  const auto toLift = alignedLiftIndices(aligned);
  const std::size_t b = toLift[aligned.stretchBegin], e = toLift[aligned.stretchEnd];
  for (std::size_t v = b; v <= e; ++v) options.pinned.push_back(v);
  auto s = spread(aligned.lift, options);
  if (!s) return s.error();
  if (report) *report = s->report;
  AlignedDiagram out = aligned;
  out.diagram = s->diagram;
  out.diagram.method = aligned.diagram.method;
  out.lift = s->lift;
  out.stretchBegin = b;
  out.stretchEnd = e;
  out.segments = out.diagram.vertices.size() - 1;
  return out;
}

double flatteningScale(const std::vector<Eigen::Vector3d>& chain, double maxSlopeDeg) {
  const double slope = std::tan(maxSlopeDeg * M_PI / 180);
  double s = 1;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const double dz = std::abs(chain[i + 1].z() - chain[i].z());
    if (dz > 0) s = std::min(s, slope * (chain[i + 1] - chain[i]).head<2>().norm() / dz);
  }
  return s;
}

Result<Lift> flattenLift(const Lift& lift, double maxSlopeDeg) {
  const double s = flatteningScale(lift.vertices, maxSlopeDeg);
  if (s >= 1) return lift;
  if (!(s > 0)) return Error::internal("flatten: a link of the lift is vertical");
  Chain c = lift.vertices;
  for (auto& p : c) p.z() *= s;
  auto cert = certifyChain(lift.code, c, lift.method);
  if (!cert) return Error::internal("flatten: the flattened lift fails its certificate: " + cert.error().message);
  return cert->second;
}

Result<AlignedDiagram> flattenAligned(const AlignedDiagram& aligned, double maxSlopeDeg) {
  auto flat = flattenLift(aligned.lift, maxSlopeDeg);
  if (!flat) return flat.error();
  AlignedDiagram out = aligned;
  out.lift = flat.value();
  return out;
}

}  // namespace knot::core
