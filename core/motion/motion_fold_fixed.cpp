// Theorem 12 (paper §4): folding a knot with fixed fingers. Each finger holds one joint
// of a linkage for the whole motion; the joints are placed one by one along the string
// (follow-the-leader) and never move again once placed. See core/motion/motion_fold.hpp for the
// construction and docs/motions.md for what it uses against the 6k − 3 bound.
#include <algorithm>
#include <optional>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "core/motion/motion_fold.hpp"
#include "core/motion/motion_spread.hpp"
#include "core/diagram/polyline_geometry.hpp"

namespace knot::core {
namespace {

using V3 = Eigen::Vector3d;
using Chain = std::vector<V3>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
constexpr double kPassAtVertex = 1e-9;   // a pass this close to a segment's start is at its vertex
constexpr double kMaxSlopeDeg = 45;      // steepest link of the final chain
constexpr double kClearRadii = 2.5;      // planar clearance of a ray or a slot, in rope radii
constexpr double kCapFraction = 0.8;     // links after a threading, relative to its U-turn
constexpr double kChordFraction = 0.95;  // the link a threading places, relative to its U-turn
constexpr double kMinRayAngleDeg = 50;   // least angle between a ray and the link into its pivot
constexpr int kRayDirections = 360;
constexpr double kMinCornerDeg = 40;     // sharper corners of the diagram are cut first
constexpr double kSpreadBelow = 0.02;    // planar clearance (of the size) below which spreading is tried

V3 flat(const V3& p) { return {p.x(), p.y(), 0.0}; }

double planarDistance(const V3& a0, const V3& a1, const V3& b0, const V3& b1) {
  return segmentSegmentDistance(flat(a0), flat(a1), flat(b0), flat(b1));
}

double diameterOf(const Chain& c, bool planar) {
  V3 lo = c.front(), hi = c.front();
  for (const V3& p : c) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  V3 d = hi - lo;
  if (planar) d.z() = 0;
  return d.norm();
}

// A joint of the final chain: its point and the crossing it passes, if any.
struct Joint {
  V3 p = V3::Zero();
  int label = 0;  // crossing label, 0 for none
  bool over = false;
  bool inner = false;  // a pass inside a segment (Lemma 9's rerouting, the compact layout)
};

// The target's diagram with every pass made a joint, at the target's heights (a pass
// inside a segment at the height there). Both passes of a crossing get one planar point
// (computed once), so each crossing is a point shared by two joints.
std::vector<Joint> jointsOf(const Lift& lift) {
  const auto& V = lift.vertices;
  const GaussCode& code = lift.code;
  // Passes at a vertex (either end of a segment) are at t = 0 of the segment they start.
  std::vector<PassSite> passes;
  for (PassSite s : lift.passes) {
    if (s.t > 1 - kPassAtVertex && s.segment + 1 < V.size()) s = {s.segment + 1, 0.0};
    passes.push_back(s);
  }
  auto planarAt = [&](std::size_t i) -> V3 {
    const PassSite& s = passes[i];
    if (s.t < kPassAtVertex) return flat(V[s.segment]);
    return flat((1 - s.t) * V[s.segment] + s.t * V[s.segment + 1]);
  };
  // The point of each crossing: a pass at a vertex fixes it, else the first pass's.
  std::map<int, V3> point;
  for (std::size_t i = 0; i < code.size(); ++i) {
    const int label = code[i].label;
    const bool atVertex = passes[i].t < kPassAtVertex;
    auto it = point.find(label);
    if (it == point.end()) {
      point.emplace(label, planarAt(i));
    } else if (atVertex) {
      // The other pass was inside a segment: this one's vertex is the shared point.
      bool otherAtVertex = false;
      for (std::size_t j = 0; j < i; ++j)
        if (code[j].label == label) otherAtVertex = passes[j].t < kPassAtVertex;
      if (!otherAtVertex) it->second = planarAt(i);
    }
  }
  std::vector<std::vector<std::pair<double, std::size_t>>> on(V.size());
  for (std::size_t i = 0; i < code.size(); ++i) on[passes[i].segment].push_back({passes[i].t, i});
  std::vector<Joint> out;
  for (std::size_t s = 0; s + 1 < V.size(); ++s) {
    auto& here = on[s];
    std::sort(here.begin(), here.end());
    auto withHeight = [](V3 p, double z) {
      p.z() = z;
      return p;
    };
    Joint start{V[s], 0, false, false};
    std::size_t k = 0;
    if (k < here.size() && here[k].first < kPassAtVertex) {
      const std::size_t i = here[k++].second;
      // A crossing at a vertex where the string runs straight on (in projection) is a
      // crossing inside a segment too: it was one before the diagram was spread or had its
      // corners cut, which make every crossing a vertex.
      bool straight = false;
      if (s > 0) {
        const V3 a = flat(V[s] - V[s - 1]), b = flat(V[s + 1] - V[s]);
        straight = a.dot(b) > 0 && std::abs(a.x() * b.y() - a.y() * b.x()) <= 1e-9 * a.norm() * b.norm();
      }
      start = {withHeight(point.at(code[i].label), V[s].z()), code[i].label, code[i].over, straight};
    }
    out.push_back(start);
    for (; k < here.size(); ++k) {
      const std::size_t i = here[k].second;
      const double t = here[k].first, z = (1 - t) * V[s].z() + t * V[s + 1].z();
      out.push_back({withHeight(point.at(code[i].label), z), code[i].label, code[i].over, true});
    }
  }
  out.push_back({V.back(), 0, false, false});
  return out;
}

// A flip as planned on the joints (before the caps subdivide links).
struct PlannedFlip {
  FixedFoldFlip::Kind kind = FixedFoldFlip::Kind::Rotate;
  std::size_t link = 0;  // the pivot is on link J[link] → J[link + 1] ...
  double along = 0;      // ... at this planar distance from J[link] (0: the joint itself)
  V3 direction = V3::Zero();
  double width = 0;  // Thread: the U-turn's width
  double reach = 0;  // Thread: the slot's length
  double chord = 0;  // Thread: the link it places
  double clearance = 0;
};

struct Planner {
  std::vector<Joint> J;     // folding order
  std::vector<int> side;    // per joint: +1 the tail must be above, −1 below, 0 free
  std::vector<double> cum;  // arc length at each joint (3D)
  double r = 0;
  double size = 0;          // planar diameter

  // Links 0 … last − 1 are placed, plus link `last` up to its point at `along` (not
  // counted as an obstacle: the pivot's own link). Least planar distance from [a, b].
  double clearanceOf(const V3& a, const V3& b, std::size_t last, double along) const {
    double c = kInf;
    const std::size_t placed = along > 0 ? last : (last == 0 ? 0 : last - 1);
    for (std::size_t i = 0; i < placed; ++i) c = std::min(c, planarDistance(a, b, J[i].p, J[i + 1].p));
    return c;
  }

  V3 pointOn(std::size_t link, double along) const {
    const V3 a = J[link].p, b = J[link + 1].p;
    const double len = (flat(b) - flat(a)).norm();
    return a + (b - a) * (along / len);
  }

  // The proof's rotation about the pivot: the horizontal direction whose ray from the
  // pivot stays farthest from the placed links (at a clear angle to the pivot's own link).
  void rayFrom(std::size_t link, double along, PlannedFlip& best) const {
    const V3 x = pointOn(link, along);
    const V3 back = along > 0 ? V3(J[link].p - x) : V3(J[link - 1].p - x);
    const V3 b = flat(back).normalized();
    const double tail = cum.back() - (cum[link] + (cum[link + 1] - cum[link]) *
                                                       (along / (flat(J[link + 1].p) - flat(J[link].p)).norm()));
    const double reach = tail + size;
    for (int k = 0; k < kRayDirections; ++k) {
      const double a = 2 * kPi * (k + 0.5) / kRayDirections;
      const V3 u(std::cos(a), std::sin(a), 0);
      if (u.dot(b) > std::cos(kMinRayAngleDeg * kPi / 180)) continue;
      const double c = clearanceOf(x, x + reach * u, link, along);
      if (c > best.clearance) {
        best.kind = FixedFoldFlip::Kind::Rotate;
        best.link = link;
        best.along = along;
        best.direction = u;
        best.clearance = c;
      }
    }
  }

  // The proof's threading: the widest U-turn over link `link` from the nearest pivot on it
  // whose vertical line is clear, the tail on side `tailSide`; the link it places is no
  // longer than `cap`. The U-turn's far end is on the link's own line; when the link falls
  // on the tail's side, its half circle bulges past the far leg, and the slot reaches that far.
  void slotOn(std::size_t link, int tailSide, double cap, PlannedFlip& best) const {
    const V3 a = J[link].p, b = J[link + 1].p;
    const double lenXY = (flat(b) - flat(a)).norm();
    const V3 dir = (flat(b) - flat(a)) / lenXY;
    const double slope = (b.z() - a.z()) / lenXY;
    const double reachFactor = tailSide * slope < 0 ? 0.5 * (1 + std::sqrt(1 + slope * slope)) : 1.0;
    const double need = kClearRadii * r;
    // The pivot: the joint itself if it is free, else the nearest clear point after it.
    double along = -1;
    if (side[link] == 0 && clearanceOf(a, a, link, 0) >= need) along = 0;
    for (double d = r; along < 0 && d < 0.5 * lenXY; d += 0.5 * r)
      if (clearanceOf(pointOn(link, d), pointOn(link, d), link, d) >= need) along = d;
    if (along < 0) return;
    const V3 x = pointOn(link, along);
    double hi = lenXY - along - 2 * r;  // the far leg stays over the link
    if (hi <= 0) return;
    auto clear = [&](double w) { return clearanceOf(x, x + reachFactor * w * dir, link, along) >= need; };
    if (!clear(hi)) {
      double lo = 0;
      for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + hi);
        (clear(mid) ? lo : hi) = mid;
      }
      hi = lo;
    }
    if (hi < 4 * r || hi <= best.width) return;
    best.kind = FixedFoldFlip::Kind::Thread;
    best.link = link;
    best.along = along;
    best.direction = dir;
    best.width = hi;
    best.reach = reachFactor * hi;
    // Shorter than the U-turn is wide, so it always reaches it: a chord as long as the
    // U-turn's diameter ends where the half circle meets the far leg, and closing the
    // U-turn onto it would hang on rounding there (the link jumping to the far leg).
    best.chord = std::min(kChordFraction * hi, cap);
    best.clearance = need;
  }
};

// Joints' final heights: the target's (a lift: every over pass above its under pass),
// scaled so that no link is steeper than 45° and no crossing's two passes are farther apart
// in height than the planar clearance. Returns the least height between the two passes of
// a crossing, the heights in J.
double scaleHeights(std::vector<Joint>& J, double planarClearance) {
  double s = kInf, widest = 0, narrowest = kInf;
  for (std::size_t i = 0; i + 1 < J.size(); ++i) {
    const double dz = std::abs(J[i + 1].p.z() - J[i].p.z());
    if (dz > 0) s = std::min(s, std::tan(kMaxSlopeDeg * kPi / 180) * (flat(J[i + 1].p) - flat(J[i].p)).norm() / dz);
  }
  std::map<int, double> over, under;
  for (const Joint& j : J)
    if (j.label != 0) (j.over ? over : under)[j.label] = j.p.z();
  for (const auto& [label, z] : over) {
    const double gap = z - under.at(label);
    widest = std::max(widest, gap);
    narrowest = std::min(narrowest, gap);
  }
  if (widest > 0) s = std::min(s, planarClearance / widest);
  if (!std::isfinite(s) || !(narrowest > 0)) {
    for (Joint& j : J) j.p.z() = 0;  // not a lift: the rope gets no room and the plan is refused
    return 0;
  }
  for (Joint& j : J) j.p.z() *= s;
  return s * narrowest;
}

// The joints with their heights and the figures the plan needs.
struct Measured {
  std::vector<Joint> J;
  double planar = 0;   // least planar distance between links that do not meet at a crossing
  double spatial = 0;  // least distance between non-adjacent links
  double size = 0;     // planar diameter
  double h = 0;        // least height between a crossing's two passes
  double sharpestCorner = 180;  // degrees
};

Result<Measured> measure(std::vector<Joint> J) {
  const std::size_t n = J.size();
  for (std::size_t i = 0; i + 1 < n; ++i)
    if ((flat(J[i + 1].p) - flat(J[i].p)).norm() <= 0)
      return Error::internal("fold-fixed: link " + std::to_string(i) + " of the diagram has no length in projection");
  // Links that meet at a crossing are kept apart by height, not in the plane.
  auto meet = [&](std::size_t i, std::size_t j) {
    for (std::size_t a : {i, i + 1})
      for (std::size_t b : {j, j + 1})
        if (J[a].label != 0 && J[a].label == J[b].label) return true;
    return false;
  };
  Measured m;
  Chain flatChain;
  for (const Joint& j : J) flatChain.push_back(flat(j.p));
  m.size = diameterOf(flatChain, true);
  m.planar = kInf;
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (std::size_t j = i + 2; j + 1 < n; ++j)
      if (!meet(i, j)) m.planar = std::min(m.planar, planarDistance(J[i].p, J[i + 1].p, J[j].p, J[j + 1].p));
  if (!std::isfinite(m.planar)) m.planar = m.size;
  m.h = scaleHeights(J, m.planar);
  m.spatial = kInf;
  for (std::size_t i = 0; i + 1 < n; ++i)
    for (std::size_t j = i + 2; j + 1 < n; ++j)
      m.spatial = std::min(m.spatial, segmentSegmentDistance(J[i].p, J[i + 1].p, J[j].p, J[j + 1].p));
  if (!std::isfinite(m.spatial)) m.spatial = m.size;
  // Corners in projection: placing a link sweeps it past the one before at about its
  // planar angle.
  for (std::size_t v = 1; v + 1 < n; ++v) {
    const V3 a = flat(J[v - 1].p - J[v].p), b = flat(J[v + 1].p - J[v].p);
    m.sharpestCorner =
        std::min(m.sharpestCorner, std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) * 180 / kPi);
  }
  m.J = std::move(J);
  return m;
}

// The figures of the joints of a lift made here from the target (spread out, corners
// cut). jointsOf reads a pass of the lift for every entry of its code, so a lift without
// them (one built from joints and never certified) is refused rather than read past its
// end.
Result<Measured> measureLift(const Lift& lift) {
  if (lift.passes.size() != lift.code.size())
    return Error::internal("fold-fixed: the lift's passes do not match its code (" + std::to_string(lift.passes.size()) +
                           " passes, " + std::to_string(lift.code.size()) + " entries)");
  return measure(jointsOf(lift));
}

}  // namespace

Result<FixedFoldPlan> planFixedFold(const Lift& target, bool fromEnd, bool spreadFirst, const FoldOptions& opt) {
  if (target.vertices.size() < 2) return Error::input("fold-fixed: the target chain is empty");
  if (target.passes.size() != target.code.size())
    return Error::input("fold-fixed: the target's passes do not match its code");
  auto measured = measure(jointsOf(target));  // its passes checked just above
  if (!measured) return measured.error();
  bool spread = false;
  // A lift so flat that its figures are those of the projection (heights a millionth of
  // its size), for the moves below, each certified again.
  auto flatLiftOf = [&](const Measured& m) {
    Lift flatLift;
    flatLift.code = target.code;
    double top = 0;
    for (const Joint& j : m.J) top = std::max(top, std::abs(j.p.z()));
    const double factor = top > 0 ? 1e-6 * m.size / top : 0.0;
    for (const Joint& j : m.J) flatLift.vertices.push_back(flat(j.p) + factor * j.p.z() * V3::UnitZ());
    return flatLift;
  };
  // A diagram whose links nearly touch in projection, or with corners too sharp for a rope
  // laid flat, may be spread in the plane first (corners are opened too): the vertical tail
  // sweeps over every link, so the rope's radius follows the planar clearance.
  if (spreadFirst &&
      (measured->planar < kSpreadBelow * measured->size || measured->sharpestCorner < kMinCornerDeg)) {
    SpreadOptions so;
    so.planar = true;
    so.minCornerDeg = kMinCornerDeg;
    auto spreadOut = spreadLift(flatLiftOf(measured.value()), so);
    if (spreadOut) {
      auto again = measureLift(spreadOut.value());
      if (again && (again->planar > measured->planar || again->sharpestCorner > measured->sharpestCorner)) {
        measured = again;
        spread = true;
      }
    }
  }
  // A corner the rope cannot take flat is cut (the diagram certified again); a few rounds,
  // as a cut corner may leave corners that are still sharp.
  for (int round = 0; round < 3 && measured->sharpestCorner < kMinCornerDeg; ++round) {
    const Lift flatLift = flatLiftOf(measured.value());
    auto cut = cutAcuteCorners(flatLift, kMinCornerDeg);
    // Nothing cut: the corner left is at the limit to rounding (a cut's own chords turn by
    // exactly the most they may), and the lift came back as it went in, uncertified.
    if (!cut || cut->vertices == flatLift.vertices) break;
    auto again = measureLift(cut.value());
    if (!again) break;
    measured = again;
  }
  if (measured->sharpestCorner < kMinCornerDeg - 5) {
    std::ostringstream os;
    os.precision(3);
    os << "fold-fixed: a corner of the diagram is " << measured->sharpestCorner
       << "° in projection: too sharp for a rope of real thickness laid flat";
    return Error::internal(os.str());
  }
  Planner pl;
  pl.J = measured->J;
  if (fromEnd) std::reverse(pl.J.begin(), pl.J.end());
  std::vector<Joint>& J = pl.J;
  const std::size_t n = J.size();
  const double planar = measured->planar, spatial = measured->spatial, size = measured->size, h = measured->h;
  pl.size = size;
  pl.r = opt.ropeRadius > 0 ? opt.ropeRadius : std::min({0.3 * spatial, 0.3 * planar, 0.02 * size});
  if (pl.r < kMinRopeRadiusRelative * size) {
    std::ostringstream os;
    os.precision(3);
    os << "fold-fixed: the diagram's links are " << std::min(spatial, planar) / size
       << " of its size apart: too close for a rope of real thickness";
    return Error::internal(os.str());
  }
  pl.cum.assign(1, 0.0);
  for (std::size_t i = 1; i < n; ++i) pl.cum.push_back(pl.cum.back() + (J[i].p - J[i - 1].p).norm());
  // The side the tail must be on at each joint: a second pass (in folding order) under a
  // placed strand needs it below, over a placed strand above.
  pl.side.assign(n, 0);
  std::set<int> seen;
  for (std::size_t i = 0; i < n; ++i) {
    if (J[i].label == 0) continue;
    if (seen.count(J[i].label)) pl.side[i] = J[i].over ? 1 : -1;
    seen.insert(J[i].label);
  }
  std::vector<std::size_t> forced;
  for (std::size_t i = 0; i < n; ++i)
    if (pl.side[i] != 0) forced.push_back(i);
  FixedFoldPlan plan;
  plan.code = target.code;
  plan.fromEnd = fromEnd;
  plan.spread = spread;
  plan.firstSide = forced.empty() ? 1 : pl.side[forced.front()];
  plan.height = h;
  // One flip between consecutive forced joints of opposite sides; where one has no room
  // for the rope, a rope half as thick (a few times), unless the caller fixed it.
  std::vector<PlannedFlip> flips;
  std::string firstError;
  for (int attempt = 0; attempt < (opt.ropeRadius > 0 ? 1 : 4); ++attempt, pl.r *= 0.5) {
    flips.clear();
    double cap = kInf;  // links after a threading are shorter than its U-turn
    std::string error;
    for (std::size_t f = 0; f + 1 < forced.size() && error.empty(); ++f) {
      const std::size_t a = forced[f], b = forced[f + 1];
      if (pl.side[a] == pl.side[b]) continue;
      PlannedFlip ray;
      const double need = kClearRadii * pl.r;
      // Rotation: a free joint strictly between them (no extra link) or a point on a link.
      for (std::size_t p = a + 1; p < b && ray.clearance < need; ++p)
        if (pl.side[p] == 0) pl.rayFrom(p, 0, ray);
      if (ray.clearance < need)
        for (std::size_t q = a; q < b; ++q) {
          const double lenXY = (flat(J[q + 1].p) - flat(J[q].p)).norm();
          for (double t : {0.5, 0.35, 0.65, 0.2, 0.8}) pl.rayFrom(q, t * lenXY, ray);
        }
      if (ray.clearance >= need) {
        flips.push_back(ray);
        continue;
      }
      PlannedFlip slot;
      for (std::size_t q = a; q < b; ++q) pl.slotOn(q, pl.side[a], cap, slot);
      if (slot.width <= 0) {
        std::ostringstream os;
        os.precision(3);
        os << "fold-fixed: the tail cannot change side between joints " << a << " and " << b
           << ": no ray from there is clear of the placed links (best " << ray.clearance / pl.r
           << " rope radii) and no link there has room to thread it";
        error = os.str();
        break;
      }
      cap = std::min(cap, kCapFraction * slot.width);
      flips.push_back(slot);
    }
    if (error.empty()) {
      firstError.clear();
      break;
    }
    if (firstError.empty()) firstError = error;
  }
  if (!firstError.empty()) return Error::internal(firstError);
  if (pl.r < kMinRopeRadiusRelative * size)
    return Error::internal("fold-fixed: the flips need a rope thinner than " + std::to_string(kMinRopeRadiusRelative) +
                           " of the diagram's size");
  // The final chain: the joints, each flip's new joints, and links after a threading split
  // to be shorter than its U-turn.
  Chain F;
  std::vector<int> sides;
  std::vector<Joint> meta;     // what each joint of F passes (its point unused)
  std::vector<double> capOf;   // per link of F: the longest it may be
  std::vector<bool> pivot;     // joints a flip turns about or places
  std::size_t next = 0;
  double cap = kInf;
  auto pushOne = [&](const V3& p, int s, const Joint& m, bool isPivot) {
    if (!F.empty()) capOf.push_back(cap);
    F.push_back(p);
    sides.push_back(s);
    meta.push_back(m);
    pivot.push_back(isPivot);
  };
  auto push = [&](const V3& p, int s, const Joint& m) {
    if (!F.empty() && std::isfinite(cap)) {
      const V3 from = F.back();
      const int pieces = static_cast<int>(std::ceil((p - from).norm() / cap));
      for (int k = 1; k < pieces; ++k) pushOne(from + (p - from) * (double(k) / pieces), 0, Joint{}, false);
    }
    pushOne(p, s, m, false);
  };
  for (std::size_t q = 0; q < n; ++q) {
    push(J[q].p, pl.side[q], J[q]);
    if (q + 1 == n) break;
    if (next < flips.size() && flips[next].link == q) {
      const PlannedFlip& pf = flips[next++];
      FixedFoldFlip flip;
      flip.kind = pf.kind;
      flip.direction = pf.direction;
      flip.width = pf.width;
      flip.chord = pf.chord;
      flip.reach = pf.reach;
      flip.clearance = pf.clearance;
      const V3 x = pl.pointOn(q, pf.along);
      if (pf.along > 0) push(x, 0, Joint{});
      flip.joint = F.size() - 1;
      pivot.back() = true;
      plan.flips.push_back(flip);
      if (pf.kind == FixedFoldFlip::Kind::Thread) {
        pushOne(x + pf.chord * (J[q + 1].p - J[q].p).normalized(), 0, Joint{}, true);  // one link, never split
        cap = std::min(cap, kCapFraction * pf.width);
      }
    }
  }
  // A crossing the diagram has inside a segment needs no joint of its own where the
  // straight link past it keeps it over (or under) its other strand and clear of every
  // link by the rope's margin: such joints are taken out again.
  for (std::size_t k = 1; k + 1 < F.size();) {
    bool merge = meta[k].inner && !pivot[k] && (F[k + 1] - F[k - 1]).norm() <= std::min(capOf[k - 1], capOf[k]);
    if (merge) {
      const double t = (flat(F[k]) - flat(F[k - 1])).norm() / (flat(F[k + 1]) - flat(F[k - 1])).norm();
      const double z = F[k - 1].z() + t * (F[k + 1].z() - F[k - 1].z());
      for (std::size_t j = 0; j < F.size(); ++j)
        if (j != k && meta[j].label == meta[k].label) merge = merge && (meta[k].over ? z > F[j].z() : z < F[j].z());
      // The rope radius is at most 0.3 of the least distance between links, and a joint on
      // the straight line of its neighbours (a crossing inside one of the lift's segments)
      // leaves every distance as it was: rounding must not keep it.
      for (std::size_t i = 0; merge && i + 1 < F.size(); ++i)
        if (i + 2 < k || i > k + 1)
          merge = segmentSegmentDistance(F[k - 1], F[k + 1], F[i], F[i + 1]) * 0.3 >= pl.r * (1 - 1e-9);
    }
    if (!merge) {
      ++k;
      continue;
    }
    F.erase(F.begin() + k);
    sides.erase(sides.begin() + k);
    meta.erase(meta.begin() + k);
    pivot.erase(pivot.begin() + k);
    capOf[k - 1] = std::min(capOf[k - 1], capOf[k]);
    capOf.erase(capOf.begin() + k);
    for (FixedFoldFlip& f : plan.flips)
      if (f.joint > k) --f.joint;
  }
  plan.ropeRadius = pl.r;
  plan.chain = F;
  plan.sides = sides;
  // Travel: each link turns a quarter circle or so, a tail turning through a ray half a
  // circle of its length, a threaded tail twice its length.
  const auto cumF = cumulativeLengths(F);
  for (std::size_t k = 0; k + 1 < F.size(); ++k) plan.travel += 0.5 * kPi * (F[k + 1] - F[k]).norm();
  for (const FixedFoldFlip& f : plan.flips)
    plan.travel += (f.kind == FixedFoldFlip::Kind::Rotate ? kPi : 2.0) * (cumF.back() - cumF[f.joint]);
  plan.linkCap = std::isfinite(cap) ? cap : 0.0;
  return plan;
}

namespace {

// The threading's path in the vertical plane of `h` through the pivot x, with `v` the
// vertical the tail starts on: up from x to height H, a half circle of diameter w over to
// x + w h, then down that vertical line for good. Parameter: arc length from x.
struct UTurn {
  V3 x, h, v;
  double H = 0, w = 0;
  double slope = 0;  // of the link along h, in the (h, v) plane: the far leg starts w × slope higher
  double radius() const { return 0.5 * w * std::sqrt(1 + slope * slope); }
  double arcEnd() const { return H + kPi * radius(); }
  // The half circle runs from x + H v to x + w h + (H + w slope) v, bulging towards +v.
  V3 at(double p) const {
    if (p <= H) return x + p * v;
    const double q = p - H, R = radius();
    if (q <= kPi * R) {
      const double s = std::sqrt(1 + slope * slope), c = -std::cos(q / R), n = std::sin(q / R);
      const double a = w / 2 + R * (c - n * slope) / s;
      const double b = H + w * slope / 2 + R * (c * slope + n) / s;
      return x + a * h + b * v;
    }
    return x + w * h + (H + w * slope - (q - kPi * R)) * v;
  }
  // The half circle as centre + R (−cos ψ e1 + sin ψ e2), ψ = (p − H) / R ∈ [0, π]: e1 along
  // its diameter (from the up leg's top to the far leg's), e2 across it, towards +v.
  V3 centre() const { return x + 0.5 * w * h + (H + 0.5 * w * slope) * v; }
  V3 e1() const { return (h + slope * v) / std::sqrt(1 + slope * slope); }
  V3 e2() const { return (v - slope * h) / std::sqrt(1 + slope * slope); }
  // The first parameter after p0 whose point is len from at(p0): follow-the-leader with
  // rigid links, every joint on the path (continuous while len ≤ w). Solved exactly on each
  // piece in turn (the up leg, the half circle, the far leg): the distance from at(p0) is
  // not monotone along the path (it falls down the far leg when that starts higher than
  // the pivot), so a search by steps could step over the stretch of the half circle that
  // reaches len and land far down the far leg: closing a threading ends with the joint at
  // the half circle's end, where the distance has its maximum, and jumped there.
  double next(double p0, double len) const {
    if (p0 + len <= H || p0 >= arcEnd()) return p0 + len;
    const V3 a = at(p0);
    const double R = radius(), end = arcEnd();
    const double reachesEnd = (at(end) - a).norm();
    // The half circle: |c + R u(ψ) − a|² = len², i.e. ρ cos(ψ − β) = K.
    const V3 d = centre() - a;
    const double A = -d.dot(e1()), B = d.dot(e2());
    const double rho = std::hypot(A, B), K = (len * len - d.squaredNorm() - R * R) / (2 * R);
    const double from = std::max(0.0, (p0 - H) / R);
    if (rho > 0 && (std::abs(K) <= rho || reachesEnd >= len)) {
      // The distance at `from` is below len (a is on the path before it, less than len
      // away), so the first root after it is where the distance reaches len. Where the
      // half circle's end reaches len there is one (rounding aside: clamped).
      const double g = std::acos(std::clamp(K / rho, -1.0, 1.0)), beta = std::atan2(B, A);
      double first = kInf;
      for (int n = -2; n <= 2; ++n)
        for (double root : {beta - g + 2 * kPi * n, beta + g + 2 * kPi * n})
          if (root > from && root < first) first = root;
      if (first <= kPi) return H + R * first;
      if (reachesEnd >= len) return end;  // the root is at the end, past it by rounding only
    }
    // The far leg, down from the half circle's end f0: |f0 − t v − a| = len for one t > 0
    // (at t = 0 the distance is below len).
    const V3 f0 = at(end) - a;
    const double gv = f0.dot(v);
    return end + gv + std::sqrt(std::max(0.0, gv * gv + len * len - f0.squaredNorm()));
  }
};

// One step of the fold: place a link, or turn the tail to the other side.
struct Step {
  enum class Kind { Place, Rotate, Thread, Close } kind = Kind::Place;
  std::size_t joint = 0;  // the pivot: joints up to it are placed
  int side = 1;           // the tail's side at the start of the step
  FixedFoldFlip flip;
};

struct FoldGeometry {
  Chain F;                  // final joints, folding order
  std::vector<double> cum;  // arc length at each joint
  bool fromEnd = false;

  // The state with joints `J` (folding order) as the motion shows it: string order,
  // one holding finger per joint, ids in string order.
  MotionState show(const Chain& J) const {
    MotionState st;
    const std::size_t n = J.size();
    st.chain.reserve(n);
    st.fingers.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = fromEnd ? n - 1 - i : i;
      st.chain.push_back(J[k]);
      st.fingers.push_back({static_cast<int>(i), J[k], true});
    }
    return st;
  }
  // Joints after `from` hanging straight from J[from] on side `side`.
  void hang(Chain& J, std::size_t from, int side) const {
    for (std::size_t k = from + 1; k < J.size(); ++k) J[k] = J[from] + side * (cum[k] - cum[from]) * V3::UnitZ();
  }

  Chain at(const Step& st, double s) const {
    Chain J = F;
    const std::size_t m = st.joint;
    const int side = st.side;
    switch (st.kind) {
      case Step::Kind::Place: {
        // Rotation about the placed joint m in the vertical plane over link m, from the
        // tail's side to the link's direction; the tail stays vertical.
        if (s < 1) {
          const V3 d = F[m + 1] - F[m];
          const V3 hor = flat(d).normalized();
          const double t0 = side * kPi / 2, t1 = std::atan2(d.z(), flat(d).norm());
          const double th = t0 + (t1 - t0) * s;
          J[m + 1] = F[m] + d.norm() * (std::cos(th) * hor + std::sin(th) * V3::UnitZ());
        }
        hang(J, m + 1, side);
        break;
      }
      case Step::Kind::Rotate: {
        // The straight tail turns about the pivot through the clear horizontal ray.
        const double a = side * kPi / 2 * (1 - 2 * s);
        const V3 u = std::cos(a) * st.flip.direction + std::sin(a) * V3::UnitZ();
        for (std::size_t k = m + 1; k < J.size(); ++k) J[k] = F[m] + (cum[k] - cum[m]) * u;
        break;
      }
      case Step::Kind::Thread:
      case Step::Kind::Close: {
        // Threading: the U-turn comes down the tail to the pivot, the tail running down
        // the far vertical line; closing: the U-turn narrows to the chord's length.
        // The U-turn's far end lies on the link's own line, so the chord lands on it.
        const bool closing = st.kind == Step::Kind::Close;
        const V3 d = F[m + 1] - F[m];
        const double chordXY = flat(d).norm();
        if (s >= 1 && (closing || chordXY >= st.flip.width)) {
          hang(J, m + 1, -side);
          break;
        }
        const double H = closing ? 0.0 : (1 - s) * (cum.back() - cum[m]);
        const double w = closing ? st.flip.width + (chordXY - st.flip.width) * s : st.flip.width;
        UTurn u{F[m], st.flip.direction, side * V3::UnitZ(), H, w, side * d.z() / chordXY};
        double p = 0;
        for (std::size_t k = m + 1; k < J.size(); ++k) {
          p = u.next(p, cum[k] - cum[k - 1]);
          J[k] = u.at(p);
        }
        break;
      }
    }
    return J;
  }
};

}  // namespace

Result<Motion> foldFixed(const FixedFoldPlan& plan, const FoldOptions& opt) {
  const Chain& F = plan.chain;
  if (F.size() < 2) return Error::input("fold-fixed: the plan has no links");
  auto geo = std::make_shared<FoldGeometry>();
  geo->F = F;
  geo->cum = cumulativeLengths(F);
  geo->fromEnd = plan.fromEnd;
  // The steps: every link placed in folding order, each flip before the link it turns the
  // tail for (a threading places its chord itself).
  std::vector<Step> steps;
  int side = plan.firstSide;
  std::size_t f = 0;
  for (std::size_t m = 0; m + 1 < F.size(); ++m) {
    if (f < plan.flips.size() && plan.flips[f].joint == m) {
      const FixedFoldFlip& flip = plan.flips[f++];
      Step st;
      st.kind = flip.kind == FixedFoldFlip::Kind::Rotate ? Step::Kind::Rotate : Step::Kind::Thread;
      st.joint = m;
      st.side = side;
      st.flip = flip;
      steps.push_back(st);
      if (flip.kind == FixedFoldFlip::Kind::Thread && flat(F[m + 1] - F[m]).norm() < flip.width) {
        st.kind = Step::Kind::Close;
        steps.push_back(st);
      }
      side = -side;
      if (flip.kind == FixedFoldFlip::Kind::Thread) continue;
    }
    if (!plan.sides.empty() && ((plan.sides[m] != 0 && plan.sides[m] != side) ||
                                (plan.sides[m + 1] != 0 && plan.sides[m + 1] != side)))
      return Error::internal("fold-fixed: link " + std::to_string(m) + " would be placed with the tail on the wrong side");
    Step st;
    st.joint = m;
    st.side = side;
    steps.push_back(st);
  }
  if (f != plan.flips.size()) return Error::internal("fold-fixed: a flip of the plan is at no joint");
  Motion m;
  m.kind = MotionKind::FoldFixed;
  m.target = plan.code;
  m.ropeRadius = plan.ropeRadius;
  m.fingerRadius = 0.5 * m.ropeRadius;  // fingertips are thinner than the rope
  m.linkLengthsFixed = true;
  m.links = static_cast<int>(F.size()) - 1;
  m.fingersUsed = static_cast<int>(F.size());
  m.regrasps = 0;
  const double speed = opt.speed > 0 ? opt.speed : 1.0;
  const std::size_t links = F.size() - 1;
  for (const Step& st : steps) {
    MotionPhase ph;
    const std::size_t j = st.joint + 1;  // 1-based for captions
    const double tail = geo->cum.back() - geo->cum[st.joint];
    const char* to = st.side > 0 ? "below" : "above";
    switch (st.kind) {
      case Step::Kind::Place: {
        const V3 d = F[st.joint + 1] - F[st.joint];
        const double sweep = std::abs(st.side * kPi / 2 - std::atan2(d.z(), flat(d).norm()));
        ph.caption = "place link " + std::to_string(j) + " of " + std::to_string(links);
        ph.says = "The next piece of string swings into place (" + std::to_string(j) + " of " +
                  std::to_string(links) + ")";
        ph.duration = 0.25 + d.norm() * sweep / speed;
        break;
      }
      case Step::Kind::Rotate:
        ph.caption = std::string("turn the tail ") + to + " at joint " + std::to_string(j);
        ph.says = std::string("The loose end swings round to pass ") + (st.side > 0 ? "under" : "over") + " the string";
        ph.duration = 0.5 + kPi * tail / (4 * speed);
        break;
      case Step::Kind::Thread:
        ph.caption = std::string("thread the tail ") + to + " at joint " + std::to_string(j);
        ph.says = std::string("The loose end is threaded ") + (st.side > 0 ? "under" : "over") + " the string";
        ph.duration = 0.5 + tail / (2 * speed);
        break;
      case Step::Kind::Close:
        ph.caption = "close the thread at joint " + std::to_string(j);
        ph.says = "The threaded end is drawn into place";
        ph.duration = 0.25 + (st.flip.width - flat(F[st.joint + 1] - F[st.joint]).norm()) / speed;
        break;
    }
    ph.state = [geo, st](double s) { return geo->show(geo->at(st, s)); };
    m.phases.push_back(ph);
  }
  return m;
}

namespace {
// The states a fixed fold's certificate may need, estimated from its travel and rope.
double fixedFoldStates(const FixedFoldPlan& p) { return p.travel / (0.5 * p.ropeRadius); }
// The certificate's work: each state tests every link and every finger (one per joint).
double fixedFoldWork(const FixedFoldPlan& p) { return fixedFoldStates(p) * static_cast<double>(p.links()); }
}  // namespace

FixedFoldPlans planFixedFolds(const Lift& target, bool spread, const FoldOptions& opt) {
  FixedFoldPlans out;
  for (bool fromEnd : {false, true}) {
    auto p = planFixedFold(target, fromEnd, spread, opt);
    if (!p) {
      out.last = p.error();
      continue;
    }
    if (spread && !p->spread) continue;  // the same as laid out
    out.plans.push_back(p.value());
    // A rope half as thick leaves wider slots, so narrower caps and fewer links may follow.
    if (opt.ropeRadius > 0) continue;
    FoldOptions thinner = opt;
    thinner.ropeRadius = 0.5 * p->ropeRadius;
    auto q = planFixedFold(target, fromEnd, spread, thinner);
    if (q && q->links() < p->links()) out.plans.push_back(q.value());
  }
  return out;
}

std::optional<int> firstCertifiedLinks(const FixedFoldPlans& laidOut) {
  std::optional<int> fewest;
  for (const FixedFoldPlan& p : laidOut.plans)
    if (fixedFoldStates(p) <= kFixedFoldStates && fixedFoldWork(p) <= kFixedFoldWork &&
        (!fewest || static_cast<int>(p.links()) < *fewest))
      fewest = static_cast<int>(p.links());
  return fewest;
}

Result<Motion> foldFixedCertified(const Lift& target, double fps, const FoldOptions& opt, MotionCheckReport* report,
                                  MotionCheckFailure* failure, int linksBelow, const FixedFoldPlans* laidOutPlanned,
                                  double* lastResortWork) {
  Error last = Error::internal("fold-fixed: no plan");
  const auto& states = fixedFoldStates;
  const auto& work = fixedFoldWork;
  const FixedFoldPlan* costliest = nullptr;  // the plan of least work left out for its work
  bool certified = false;                    // whether a certificate ran
  bool bounded = false;                      // whether the bound stopped the certificates
  // Plans from both ends, each with its rope and (where that gives fewer links) one half
  // as thick; of the diagram as laid out, or spread in the plane.
  auto plansOf = [&](bool spread) {
    FixedFoldPlans p = !spread && laidOutPlanned ? *laidOutPlanned : planFixedFolds(target, spread, opt);
    if (p.last) last = *p.last;
    return std::move(p.plans);
  };
  // The motion of a plan, if it passes its certificate (else the error is kept in `last`).
  auto certifyPlan = [&](const FixedFoldPlan& p) -> std::optional<Motion> {
    auto m = foldFixed(p, opt);
    if (!m) {
      last = m.error();
      return std::nullopt;
    }
    MotionCheckFailure found;
    certified = true;
    auto cert = certifyMotion(m.value(), fps, {}, &found);
    if (cert) {
      if (report) *report = cert.value();
      return std::move(m).value();
    }
    last = cert.error();
    if (failure) *failure = found;
    return std::nullopt;
  };
  // Certifies the plans whose certificate needs more than `above` and at most `most`
  // states, in order of links (or, byStates, of states), until one passes.
  auto certifyFirst = [&](const std::vector<FixedFoldPlan>& all, double above, double most,
                          bool byStates) -> std::optional<Motion> {
    std::vector<const FixedFoldPlan*> plans;
    for (const FixedFoldPlan& p : all) {
      if (!(states(p) > above && states(p) <= most)) continue;
      if (work(p) > kFixedFoldWork) {
        if (!costliest || work(p) < work(*costliest)) costliest = &p;
        continue;
      }
      plans.push_back(&p);
    }
    std::stable_sort(plans.begin(), plans.end(), [&](const FixedFoldPlan* a, const FixedFoldPlan* b) {
      return byStates ? states(*a) < states(*b) : a->links() < b->links();
    });
    for (const FixedFoldPlan* p : plans) {
      // The caller's bound: the next plan could not beat its fold, and would be kept
      // here if it passed, so nothing after it is certified either.
      if (static_cast<int>(p->links()) >= linksBelow) {
        bounded = true;
        return std::nullopt;
      }
      if (auto m = certifyPlan(*p)) return m;
    }
    return std::nullopt;
  };
  if (lastResortWork) {
    // The last resort: the plans the bounds left out, within the larger ones, the least
    // work first, while the work of what it certifies, over every call that shares the
    // budget, adds up to at most kFixedFoldWorkLast.
    std::vector<FixedFoldPlan> all = plansOf(false), spread = plansOf(true);
    all.insert(all.end(), spread.begin(), spread.end());
    std::vector<const FixedFoldPlan*> plans;
    for (const FixedFoldPlan& p : all)
      if ((states(p) > kFixedFoldStatesMost || work(p) > kFixedFoldWork) && states(p) <= kFixedFoldStatesLast &&
          work(p) <= kFixedFoldWorkLast)
        plans.push_back(&p);
    std::stable_sort(plans.begin(), plans.end(),
                     [&](const FixedFoldPlan* a, const FixedFoldPlan* b) { return work(*a) < work(*b); });
    for (const FixedFoldPlan* p : plans) {
      if (work(*p) > *lastResortWork) {
        *lastResortWork = 0;
        if (!certified) {
          std::ostringstream os;
          os.precision(3);
          os << "fold-fixed: the larger bounds' work (" << kFixedFoldWorkLast << " link-states) is spent";
          return Error::internal(os.str());
        }
        break;
      }
      *lastResortWork -= work(*p);
      if (auto m = certifyPlan(*p)) return *m;
    }
    if (plans.empty()) {
      if (failure) *failure = MotionCheckFailure{};
      std::ostringstream os;
      os.precision(3);
      os << "fold-fixed: no plan within the larger bounds (" << kFixedFoldStatesLast << " states, "
         << kFixedFoldWorkLast << " link-states)";
      return Error::internal(os.str());
    }
    return last;
  }
  // The diagram as laid out, then spread (spreading costs many certified moves), each
  // within kFixedFoldStates in order of links; then the plans up to kFixedFoldStatesMost,
  // the quickest first.
  const std::vector<FixedFoldPlan> laidOut = plansOf(false);
  if (auto m = certifyFirst(laidOut, -1, kFixedFoldStates, false)) return *m;
  std::vector<FixedFoldPlan> spread;
  if (!bounded) spread = plansOf(true);
  if (!bounded)
    if (auto m = certifyFirst(spread, -1, kFixedFoldStates, false)) return *m;
  std::vector<FixedFoldPlan> all = laidOut;
  all.insert(all.end(), spread.begin(), spread.end());
  if (!bounded)
    if (auto m = certifyFirst(all, kFixedFoldStates, kFixedFoldStatesMost, true)) return *m;
  if (bounded) {
    // No place to make room at: the planner does not change the target for a bound.
    if (failure) *failure = MotionCheckFailure{};
    return Error::internal("fold-fixed: the next plan to certify has " + std::to_string(linksBelow) +
                           " links or more (the bound of a fold found already): not certified");
  }
  const auto quickest = std::min_element(all.begin(), all.end(), [&](const FixedFoldPlan& a, const FixedFoldPlan& b) {
    return states(a) < states(b);
  });
  if (quickest != all.end() && states(*quickest) > kFixedFoldStatesMost) {
    std::ostringstream os;
    os.precision(3);
    os << "fold-fixed: the rope the diagram allows (radius " << quickest->ropeRadius << ") would need about "
       << states(*quickest) << " certified states (more than " << kFixedFoldStatesMost << "): too thin for its motion";
    last = Error::internal(os.str());
  } else if (costliest && !certified) {
    std::ostringstream os;
    os.precision(3);
    os << "fold-fixed: the plan of least work (" << costliest->links() << " links, rope radius "
       << costliest->ropeRadius << ") would need about " << states(*costliest) << " certified states of "
       << costliest->links() << " links each (" << work(*costliest) << " link-states, more than " << kFixedFoldWork
       << "): too many links to certify";
    last = Error::internal(os.str());
  }
  return last;
}

}  // namespace knot::core
