// The compact layout (docs/diagrams.md): the balanced drawing with its crossings taken off
// the vertices, bends merged and positions optimised, every step decided by the exact
// certificate. Lemma 9's bound of 2k − 1 segments is the target.
#include "core/diagram/layout_compact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "core/diagram/certificate.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/lift.hpp"

namespace knot::core {
namespace {

using Vec = Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kCornerTargetDeg = 50;  // interior angles at vertices below this cost in optimise()
constexpr double kMaxStrandTurnDeg = 10;  // readable turn of a strand through a crossing at a vertex
// Least distance of a crossing point from the segments not through it, over the diameter,
// below which the minimal layout does not end: a crossing nearly on a third strand is no
// picture and leaves no room for a rope (docs/diagrams.md).
constexpr double kMinCrossingClearance = 0.005;

// The largest distance between two vertices of v.
double diameterOf(const std::vector<Vec>& v) {
  double best = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j) best = std::max(best, (v[i] - v[j]).squaredNorm());
  return std::sqrt(best);
}

// The polyline without the vertices `drop` (sorted indices, no end among them).
std::vector<Vec> without(const std::vector<Vec>& v, const std::vector<std::size_t>& drop) {
  std::vector<Vec> out;
  out.reserve(v.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (j < drop.size() && drop[j] == i) {
      ++j;
      continue;
    }
    out.push_back(v[i]);
  }
  return out;
}

// The turn of the string at inner vertex i, in degrees (0: straight on).
double turnDeg(const std::vector<Vec>& v, std::size_t i) {
  const Vec a = v[i] - v[i - 1], b = v[i + 1] - v[i];
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)) * 180.0 / kPi;
}

// The least distance of a crossing point of `d` from a segment not through it, over the
// diameter (floating point; 1 without crossings). The vertex–segment clearance of
// DiagramQuality does not see a crossing inside two segments that lies near a third.
double crossingClearance(const Diagram& d) {
  const auto& v = d.vertices;
  const double diam = diameterOf(v);
  if (!(diam > 0)) return 1;
  double least = diam;
  for (std::size_t i = 0; i < d.code.size(); ++i) {
    const auto pos = d.code.positionsOf(d.code[i].label);
    if (pos[0] != i) continue;
    const Vec p = d.passPoint(i);
    auto through = [&](std::size_t seg) {
      for (std::size_t q : {pos[0], pos[1]}) {
        const PassSite& s = d.passes[q];
        if (seg == s.segment || (s.atVertex() && seg + 1 == s.segment)) return true;
      }
      return false;
    };
    for (std::size_t seg = 0; seg + 1 < v.size(); ++seg) {
      if (through(seg)) continue;
      const Vec a = v[seg], b = v[seg + 1];
      const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
      least = std::min(least, (a + t * (b - a) - p).norm());
    }
  }
  return least / diam;
}

// The working drawing: a certified diagram that has a polygonal lift on its own vertices.
class Compactor {
 public:
  Compactor(const GaussCode& code, const CompactOptions& o) : code_(code), o_(o) {}

  // Certifies `v` and checks that it is still readable and liftable: the diagram it makes,
  // or nothing. `floors`: the crossing angle and clearance may not fall below
  // min(floor, what they are now).
  std::optional<Diagram> accept(std::vector<Vec> v, bool floors) const {
    auto d = certifyDiagram(code_, std::move(v), "compact");
    if (!d) return std::nullopt;
    if (floors) {
      const DiagramQuality& now = current_.quality;
      if (d->quality.minCrossingAngleDeg < std::min(o_.minAngleDeg, now.minCrossingAngleDeg)) return std::nullopt;
      if (d->quality.minClearance < std::min(o_.minClearance, now.minClearance)) return std::nullopt;
      // A strand that turns at a crossing left at a vertex reads as two strands touching.
      if (d->quality.maxStrandTurnDeg > std::max(kMaxStrandTurnDeg, now.maxStrandTurnDeg)) return std::nullopt;
    }
    // Theorem 11 on the diagram's own vertices: a straight 3D segment has linear heights,
    // so a segment through several crossings constrains them (a 4-segment overhand has
    // no lift, cf. Theorem 13).
    if (!liftPolygonal(*d, false)) return std::nullopt;
    return std::move(d).value();
  }

  // Keep the drawing of fewest segments whose crossings keep clear of third strands
  // (clearest(); layoutMinimal's, which does not watch where crossings fall).
  void trackClearest() { trackClear_ = true; }

  void set(Diagram d) {
    current_ = std::move(d);
    if (trackClear_ && crossingClearance(current_) >= kMinCrossingClearance &&
        (!clear_ || current_.segmentCount() <= clear_->segmentCount()))
      clear_ = current_;
  }
  const Diagram& current() const { return current_; }
  // With trackClearest(): the latest drawing of fewest segments set so far with crossing
  // clearance at least kMinCrossingClearance, if any.
  const std::optional<Diagram>& clearest() const { return clear_; }

  // Drops the vertex groups `groups` (each a sorted set of inner vertices) that can go:
  // all of them at once when the result is accepted, else each half in turn (group
  // testing, so a long list that mostly succeeds costs few certificates).
  std::size_t dropGroups(std::vector<std::vector<std::size_t>> groups, bool floors) {
    groups.erase(std::remove_if(groups.begin(), groups.end(), [](const auto& g) { return g.empty(); }),
                 groups.end());
    if (groups.empty()) return 0;
    std::vector<std::size_t> drop;
    for (const auto& g : groups) drop.insert(drop.end(), g.begin(), g.end());
    std::sort(drop.begin(), drop.end());
    drop.erase(std::unique(drop.begin(), drop.end()), drop.end());
    if (auto d = accept(without(current_.vertices, drop), floors)) {
      set(std::move(*d));
      return groups.size();
    }
    if (groups.size() == 1) return 0;
    // Indices of the second half shift by what the first half removed.
    const std::size_t half = groups.size() / 2;
    std::vector<std::vector<std::size_t>> first(groups.begin(), groups.begin() + static_cast<std::ptrdiff_t>(half));
    std::vector<std::vector<std::size_t>> second(groups.begin() + static_cast<std::ptrdiff_t>(half), groups.end());
    const std::vector<Vec> before = current_.vertices;
    const std::size_t a = dropGroups(first, floors);
    if (a > 0) remap(second, before, current_.vertices);
    return a + dropGroups(second, floors);
  }

  // Moves vertices to raise the smallest crossing angle and clearance (soft penalties
  // below twice the floors), each move kept only if it is certified, liftable and lowers
  // the penalty without pushing the measured figures under min(floor, what they were).
  void optimise(int sweeps) {
    for (int s = 0; s < sweeps; ++s) {
      const double h = diameter() * 0.04 * std::pow(0.6, s % 6);
      bool moved = false;
      for (std::size_t i = 0; i < current_.vertices.size(); ++i) {
        double best = penalty(current_, current_.vertices);
        if (best == 0) return;
        for (int q = 0; q < 8; ++q) {
          const double a = 2 * kPi * q / 8;
          std::vector<Vec> v = current_.vertices;
          v[i] += h * Vec(std::cos(a), std::sin(a));
          // A quick look in floating point with the old crossing structure first.
          if (penalty(current_, v) >= best) continue;
          auto d = accept(v, true);
          if (!d) continue;
          const double p = penalty(*d, d->vertices);
          if (p >= best) continue;
          best = p;
          set(std::move(*d));
          moved = true;
        }
      }
      if (!moved && s % 6 == 5) break;
    }
  }

  // Soft penalty of a drawing's crossing angles and clearances, in floating point, with
  // the crossing structure of `d` (which segments cross, which vertex is a crossing).
  double penalty(const Diagram& d, const std::vector<Vec>& v) const {
    const double targetAngle = 2 * o_.minAngleDeg, targetClear = 2 * o_.minClearance;
    const double diam = diameterOf(v);
    if (!(diam > 0)) return std::numeric_limits<double>::infinity();
    double e = 0;
    const std::size_t n = v.size();
    // Crossings: the angle between the two strands (rays from the crossing point).
    std::vector<int> partner(d.passes.size(), -1);
    {
      std::vector<int> first(d.passes.size() + 1, -1);
      for (std::size_t i = 0; i < d.code.size(); ++i) {
        int& f = first[static_cast<std::size_t>(d.code[i].label)];
        if (f < 0) {
          f = static_cast<int>(i);
        } else {
          partner[i] = f;
          partner[static_cast<std::size_t>(f)] = static_cast<int>(i);
        }
      }
    }
    auto rays = [&](const PassSite& s) -> std::vector<Vec> {
      if (s.atVertex()) return {v[s.segment - 1] - v[s.segment], v[s.segment + 1] - v[s.segment]};
      const Vec dir = v[s.segment + 1] - v[s.segment];
      return {dir, -dir};
    };
    // Vertices at a crossing may touch the other strand's segments there.
    std::vector<std::array<std::size_t, 2>> touch(n, {n, n});
    for (std::size_t i = 0; i < d.passes.size(); ++i) {
      const PassSite& s = d.passes[i];
      const PassSite& o = d.passes[static_cast<std::size_t>(partner[i])];
      if (s.atVertex()) touch[s.segment] = o.atVertex() ? std::array<std::size_t, 2>{o.segment - 1, o.segment}
                                                        : std::array<std::size_t, 2>{o.segment, o.segment};
      if (partner[i] < static_cast<int>(i)) continue;
      double angle = 90;
      for (const Vec& a : rays(s))
        for (const Vec& b : rays(o))
          angle = std::min(angle, std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)) * 180.0 / kPi);
      if (angle < targetAngle) e += std::pow((targetAngle - angle) / targetAngle, 2);
    }
    // Corners: a spike reads badly, and the fixed-finger fold cuts corners sharper than 40°
    // (a link each), so interior angles below 50° cost too.
    for (std::size_t m = 1; m + 1 < n; ++m) {
      const Vec a = v[m - 1] - v[m], b = v[m + 1] - v[m];
      const double corner = std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)) * 180.0 / kPi;
      if (corner < kCornerTargetDeg) e += std::pow((kCornerTargetDeg - corner) / kCornerTargetDeg, 2);
    }
    // Clearance between each vertex and the segments not at it.
    for (std::size_t m = 0; m < n; ++m)
      for (std::size_t s = 0; s + 1 < n; ++s) {
        if (s == m || s + 1 == m || touch[m][0] == s || touch[m][1] == s) continue;
        const Vec ab = v[s + 1] - v[s];
        const double t = std::clamp((v[m] - v[s]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        const double dist = (v[m] - (v[s] + t * ab)).norm() / diam;
        if (dist < targetClear) e += std::pow((targetClear - dist) / targetClear, 2);
      }
    return e;
  }

  // Removes inner vertex `drop` and searches, by simulated annealing of the vertex
  // positions in floating point, for a polyline whose crossing word (each pass's partner,
  // in string order) is the code's; a candidate that matches goes through the exact
  // certificate and must lift. Deterministic for a given `rng` state. True if accepted.
  bool anneal(std::size_t drop, std::mt19937& rng, int iterations) {
    std::vector<Vec> v = without(current_.vertices, {drop});
    const double diam = diameter();
    std::vector<int> target(code_.size());
    for (std::size_t i = 0; i < code_.size(); ++i) {
      const auto pos = code_.positionsOf(code_[i].label);
      target[i] = static_cast<int>(pos[0] == i ? pos[1] : pos[0]);
    }
    int cost = wordCost(v, target);
    std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int rejected = 0;
    for (int it = 0; it < iterations; ++it) {
      const double f = static_cast<double>(it) / iterations;
      const double sigma = diam * (0.15 * (1 - f) + 0.005);
      const double temperature = 1.5 * (1 - f) + 0.05;
      const std::size_t i = pick(rng);
      const Vec old = v[i];
      v[i] += sigma * Vec(normal(rng), normal(rng));
      const int c = wordCost(v, target);
      if (c <= cost || unit(rng) < std::exp(-(c - cost) / temperature)) {
        cost = c;
        if (cost == 0) {
          if (auto d = accept(v, false)) {
            set(std::move(*d));
            return true;
          }
          // Matched in floating point only, or no lift: search on, a while.
          if (++rejected == 40) return false;
          cost = 1;
        }
      } else {
        v[i] = old;
      }
    }
    return false;
  }

 private:
  // How far the crossing word of polyline v (floating point, proper crossings of
  // non-adjacent segments) is from the code's: twice the difference in the number of
  // passes plus the passes whose partner differs.
  static int wordCost(const std::vector<Vec>& v, const std::vector<int>& target) {
    struct Hit {
      std::size_t seg;
      double t;
      std::size_t id;
    };
    std::vector<Hit> hits;
    std::size_t pairs = 0;
    const std::size_t n = v.size();
    for (std::size_t i = 0; i + 1 < n; ++i)
      for (std::size_t j = i + 2; j + 1 < n; ++j) {
        const Vec r = v[i + 1] - v[i], s = v[j + 1] - v[j], qp = v[j] - v[i];
        const double den = r.x() * s.y() - r.y() * s.x();
        if (den == 0) continue;
        const double t = (qp.x() * s.y() - qp.y() * s.x()) / den;
        const double u = (qp.x() * r.y() - qp.y() * r.x()) / den;
        if (!(t > 0 && t < 1 && u > 0 && u < 1)) continue;
        hits.push_back({i, t, pairs});
        hits.push_back({j, u, pairs});
        ++pairs;
      }
    std::sort(hits.begin(), hits.end(),
              [](const Hit& a, const Hit& b) { return a.seg != b.seg ? a.seg < b.seg : a.t < b.t; });
    std::vector<int> at(pairs * 2, -1);  // per crossing id: its two positions in the word
    for (std::size_t p = 0; p < hits.size(); ++p) at[2 * hits[p].id + (at[2 * hits[p].id] < 0 ? 0 : 1)] = static_cast<int>(p);
    const std::size_t m = std::min(hits.size(), target.size());
    int cost = 2 * static_cast<int>(hits.size() > target.size() ? hits.size() - target.size() : target.size() - hits.size());
    for (std::size_t p = 0; p < m; ++p) {
      const std::size_t id = hits[p].id;
      const int other = at[2 * id] == static_cast<int>(p) ? at[2 * id + 1] : at[2 * id];
      if (other != target[p]) ++cost;
    }
    return cost;
  }

  double diameter() const { return diameterOf(current_.vertices); }


 public:
  // Renumbers the vertex indices of `groups` from polyline `before` to `after` (a
  // subsequence of it); vertices no longer there are dropped from their group (which may
  // leave it empty).
  static void remap(std::vector<std::vector<std::size_t>>& groups, const std::vector<Vec>& before,
                    const std::vector<Vec>& after) {
    std::vector<std::size_t> to(before.size(), before.size());
    for (std::size_t i = 0, j = 0; i < before.size() && j < after.size(); ++i)
      if (before[i] == after[j]) to[i] = j++;
    for (auto& g : groups) {
      std::vector<std::size_t> r;
      for (std::size_t i : g)
        if (to[i] < before.size()) r.push_back(to[i]);
      g = r;
    }
  }

  // Removes one inner vertex i while moving a vertex j near it (i ± 1, i ± 2): by steps
  // of 2 %, 5 %, 10 % and 20 % of the diameter in 12 directions, or onto a crossing point
  // of j's segments (then j is a crossing at a vertex, shared by both strands). Each
  // candidate is certified exactly and must lift; the first accepted one is kept. Spends
  // at most `budget` certificates (decremented); false if none was accepted.
  bool removeWithNudge(std::size_t& budget) {
    const std::vector<Vec>& v = current_.vertices;
    const std::size_t n = v.size();
    const double diam = diameter();
    for (std::size_t i = 1; i + 1 < n; ++i) {
      std::vector<Vec> base = without(v, {i});
      std::vector<Vec> targets;
      for (int off : {-1, 1, -2, 2}) {
        const long jl = static_cast<long>(i) + off;
        if (jl < 0 || jl >= static_cast<long>(n)) continue;
        // Index of j in the polyline without i.
        const std::size_t j = static_cast<std::size_t>(jl) - (jl > static_cast<long>(i) ? 1 : 0);
        std::vector<Vec> cands;
        for (double r : {0.02, 0.05, 0.1, 0.2})
          for (int q = 0; q < 12; ++q) {
            const double a = 2 * kPi * q / 12;
            cands.push_back(base[j] + r * diam * Vec(std::cos(a), std::sin(a)));
          }
        // The crossings on the segments at j, as vertex positions for j.
        for (const PassSite& s : current_.passes)
          if (!s.atVertex()) {
            const Vec p = (1 - s.t) * v[s.segment] + s.t * v[s.segment + 1];
            if ((p - base[j]).norm() < 0.3 * diam) cands.push_back(p);
          }
        for (const Vec& p : cands) {
          if (budget == 0) return false;
          --budget;
          std::vector<Vec> t = base;
          t[j] = p;
          if (auto d = accept(std::move(t), false)) {
            set(std::move(*d));
            return true;
          }
        }
      }
    }
    return false;
  }

 private:

  const GaussCode& code_;
  const CompactOptions& o_;
  Diagram current_;
  bool trackClear_ = false;
  std::optional<Diagram> clear_;
};

// The two visits of each crossing that lies at polyline vertices of `d` on both strands,
// as vertex groups, straightest crossings first.
std::vector<std::vector<std::size_t>> crossingVertexGroups(const Diagram& d) {
  std::vector<std::pair<double, std::vector<std::size_t>>> found;
  const std::size_t n = d.vertices.size();
  for (std::size_t i = 0; i < d.code.size(); ++i) {
    const auto pos = d.code.positionsOf(d.code[i].label);
    if (pos[0] != i) continue;
    const PassSite &a = d.passes[pos[0]], &b = d.passes[pos[1]];
    if (!a.atVertex() || !b.atVertex()) continue;
    std::vector<std::size_t> g;
    double turn = 0;
    for (std::size_t m : {a.segment, b.segment})
      if (m > 0 && m + 1 < n) {
        g.push_back(m);
        turn = std::max(turn, turnDeg(d.vertices, m));
      }
    std::sort(g.begin(), g.end());
    if (!g.empty()) found.push_back({turn, g});
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::vector<std::size_t>> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

// Every inner vertex that is not a crossing of `d`, straightest bends first.
std::vector<std::vector<std::size_t>> bendGroups(const Diagram& d) {
  const std::size_t n = d.vertices.size();
  std::vector<char> crossing(n, 0);
  for (const PassSite& s : d.passes)
    if (s.atVertex()) crossing[s.segment] = 1;
  std::vector<std::pair<double, std::size_t>> found;
  for (std::size_t i = 1; i + 1 < n; ++i)
    if (!crossing[i]) found.push_back({turnDeg(d.vertices, i), i});
  std::stable_sort(found.begin(), found.end());
  std::vector<std::vector<std::size_t>> out;
  for (const auto& f : found) out.push_back({f.second});
  return out;
}

// Drops the vertex groups that can go. Large drawings: group testing in one go; small
// ones: one group at a time, in order, where the order matters more than the count of
// certificates.
std::size_t dropAll(Compactor& c, std::vector<std::vector<std::size_t>> groups, bool floors, bool small) {
  if (!small) return c.dropGroups(std::move(groups), floors);
  std::size_t dropped = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::vector<Vec> before = c.current().vertices;
    if (groups[g].empty() || c.dropGroups({groups[g]}, floors) == 0) continue;
    ++dropped;
    // Later groups' indices shift past the removed vertices.
    std::vector<std::vector<std::size_t>> rest(groups.begin() + static_cast<std::ptrdiff_t>(g) + 1, groups.end());
    c.remap(rest, before, c.current().vertices);
    std::copy(rest.begin(), rest.end(), groups.begin() + static_cast<std::ptrdiff_t>(g) + 1);
  }
  return dropped;
}

// Every inner vertex of `d`, crossings and bends alike, straightest first.
std::vector<std::vector<std::size_t>> innerGroups(const Diagram& d) {
  std::vector<std::pair<double, std::size_t>> found;
  for (std::size_t i = 1; i + 1 < d.vertices.size(); ++i) found.push_back({turnDeg(d.vertices, i), i});
  std::stable_sort(found.begin(), found.end());
  std::vector<std::vector<std::size_t>> out;
  for (const auto& f : found) out.push_back({f.second});
  return out;
}

// Lemma 4: ⌈(3 + √(8k + 1))/2⌉ segments at least.
std::size_t lemma4(std::size_t k) {
  std::size_t n = 1;
  while ((n - 1) * (n - 2) / 2 < k) ++n;
  return n;
}

}  // namespace

Result<Diagram> layoutCompact(const GaussCode& code, const CompactOptions& options) {
  auto balanced = layoutBalanced(code);
  if (!balanced) return balanced.error();
  const std::size_t k = static_cast<std::size_t>(code.crossingCount());
  const std::size_t bound = k == 0 ? 1 : 2 * k - 1;  // Lemma 9
  Compactor c(code, options);
  {
    auto start = certifyDiagram(code, balanced->vertices, "compact");
    if (!start) return start.error();
    c.set(std::move(start).value());
  }
  const bool small = c.current().vertices.size() <= options.optimiseLimit;
  // 1. Straight through the crossings: the balanced layout runs each strand (nearly)
  //    straight through its crossing, so both visits leave the polyline's vertices and
  //    the crossing lies inside two segments.
  dropAll(c, crossingVertexGroups(c.current()), true, small);
  // 2. Merge bends, readable first; optimise between rounds so that more can go.
  for (int round = 0; round < 4; ++round) {
    const std::size_t merged = dropAll(c, bendGroups(c.current()), true, small);
    if (small && options.optimiseSweeps > 0) c.optimise(options.optimiseSweeps);
    if (merged == 0 && round > 0) break;
  }
  // 3. Within Lemma 9's bound whatever it costs in readability: any vertex whose removal
  //    still certifies and lifts, crossings included.
  if (c.current().segmentCount() > bound) {
    dropAll(c, bendGroups(c.current()), false, small);
    dropAll(c, crossingVertexGroups(c.current()), false, small);
    // Then vertices that can go once a vertex near them moves (layoutMinimal's step).
    std::size_t budget = 4000;
    while (small && c.current().segmentCount() > bound && c.removeWithNudge(budget)) {
    }
    if (small && options.optimiseSweeps > 0) c.optimise(options.optimiseSweeps);
  }
  if (c.current().segmentCount() > bound)
    return Error::refused("compact layout: no drawing within 2k − 1 = " + std::to_string(bound) +
                          " segments found (best " + std::to_string(c.current().segmentCount()) + ")");
  return c.current();
}

Result<Diagram> layoutMinimal(const GaussCode& code, const CompactOptions& options) {
  const int k = code.crossingCount();
  if (k > kMinimalMaxCrossings)
    return Error::refused("minimal layout: the search is for codes of at most " +
                          std::to_string(kMinimalMaxCrossings) + " crossings; this one has " + std::to_string(k) +
                          " (use layout compact)");
  auto compact = layoutCompact(code, options);
  if (!compact) return compact.error();
  const std::size_t floor = lemma4(static_cast<std::size_t>(k));
  const double compactDiameter = diameterOf(compact->vertices);
  Compactor c(code, options);
  c.trackClearest();
  c.set(std::move(compact).value());
  // A fixed budget of certificates keeps the search to seconds.
  std::size_t budget = 6000;
  std::mt19937 rng(20260101u);
  for (int round = 0; round < 16 && c.current().segmentCount() > floor; ++round) {
    if (dropAll(c, innerGroups(c.current()), false, true) > 0) continue;
    // Removal with a nudge: vertex i goes, and a vertex near it moves by one of a fixed
    // set of steps, or onto a crossing of its segments (a bend shared by both strands).
    if (budget > 0 && c.removeWithNudge(budget)) continue;
    // Removal with a search: vertex i goes and all the others move (annealing), straightest
    // vertex first.
    bool found = false;
    for (const auto& g : innerGroups(c.current()))
      if ((found = c.anneal(g.front(), rng, options.annealIterations))) break;
    if (!found) break;
  }
  c.optimise(2 * options.optimiseSweeps);
  // The search decides on segments, the certificate and a lift, not on where crossings
  // fall: where it left a crossing nearly on a third strand (8-crossing random walks: two
  // crossings 1e-3 of the size apart), it keeps the last drawing of fewest segments
  // without one.
  Diagram d = c.current();
  if (crossingClearance(d) < kMinCrossingClearance && c.clearest()) d = *c.clearest();
  // The annealing moves vertices freely (moves that keep the word's cost are all taken),
  // so the drawing can drift to many times the compact one's size (5-crossing random
  // walks: 13 times), and what is measured in diagram units with it (a tying motion's
  // feed of one unit per second: 107 s instead of 15). Scaled back by the power of two
  // nearest the compact drawing's size: exact, so the certificate decides the same.
  const double minimalDiameter = diameterOf(d.vertices);
  const int exponent = compactDiameter > 0 && minimalDiameter > 0
                           ? static_cast<int>(std::lround(std::log2(compactDiameter / minimalDiameter)))
                           : 0;
  if (exponent != 0)
    for (Vec& p : d.vertices) p = Vec(std::ldexp(p.x(), exponent), std::ldexp(p.y(), exponent));
  d.method = "minimal";
  auto out = certifyDiagram(code, d.vertices, "minimal");
  if (!out) return out.error();
  return out;
}

}  // namespace knot::core
