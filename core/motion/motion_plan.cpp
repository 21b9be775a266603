#include "core/motion/motion_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <optional>

#include "core/weave/align.hpp"
#include "core/base/plural.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/lift.hpp"
#include "core/diagram/polyline_geometry.hpp"
#include "core/motion/motion_fold.hpp"
#include "core/motion/motion_weave.hpp"
#include "core/weave/weaving.hpp"

namespace knot::core {

Result<MotionKind> parseMotionKind(const std::string& name) {
  for (MotionKind k :
       {MotionKind::FoldSliding, MotionKind::FoldFixed, MotionKind::Weave, MotionKind::Untangle})
    if (name == motionKindName(k)) return k;
  return Error::input("unknown motion '" + name + "' (fold-sliding, fold-fixed, weave or untangle)");
}

namespace {

using Chain = std::vector<Eigen::Vector3d>;

// A target worth spreading before planning: the rope would be thinner than a thousandth
// of the configuration's size (0.3 × its clearance).
bool tooTight(const Chain& chain) { return 0.3 * spreadFigures(chain).clearanceBefore < 1e-3; }

// The rope a configuration carries relative to its size (suggestedRopeRadius: 0.3 × its
// clearance, at most 2 % of its diameter).
double ropeShare(const Chain& chain) { return std::min(0.02, 0.3 * spreadFigures(chain).clearanceBefore); }

// ALIGN's readable result is woven first when its rope is at least this much thicker
// (relative to its size) than the plain result's.
constexpr double kReadableRopeGain = 1.5;

// A target is flattened before its first try when flattenLift would scale its heights by
// less than this: a link steeper than about 86°, as Theorem 11's ±1 over a diagram of
// many crossings in a unit of space.
constexpr double kSteepScale = 0.04;

// Each thinning of the rope keeps this share of it.
constexpr double kRopeThinning = 0.8;

// Local spreads move at most this many times.
constexpr int kLocalSpreadMoves = 60;

// The target of a try: a lift (folds, and weaving with an empty weft) or an aligned
// configuration (weave and untangle).
struct Target {
  std::string align;       // "plain" or "readable"; "" for a lift
  bool isAligned = false;
  AlignedDiagram aligned;  // isAligned
  Lift lift;               // the lift; for an aligned target, aligned.lift
  const Chain& chain() const { return lift.vertices; }
};

Result<Target> flattened(const Target& t) {
  Target out = t;
  if (t.isAligned) {
    auto a = flattenAligned(t.aligned);
    if (!a) return a.error();
    out.aligned = a.value();
    out.lift = out.aligned.lift;
  } else {
    auto l = flattenLift(t.lift);
    if (!l) return l.error();
    out.lift = l.value();
  }
  return out;
}

Result<Target> spreadTarget(const Target& t, const SpreadOptions& options, SpreadReport* report) {
  Target out = t;
  if (t.isAligned) {
    auto a = spreadAligned(t.aligned, options, report);
    if (!a) return a.error();
    out.aligned = a.value();
    out.lift = out.aligned.lift;
  } else {
    auto l = spreadLift(t.lift, options, report);
    if (!l) return l.error();
    out.lift = l.value();
  }
  return out;
}

// Where on a target a certificate failed: the target's vertices within a few rope radii
// (along the target) of the points of the target nearest to the failure's points, for the
// points that lie on or near the target (in the plane for fixed fingers, whose heights
// are their own), and the stretch between two such points close along the string (a
// hairpin), and the ends of the segments they lie on.
struct Region {
  std::vector<std::size_t> vertices;
  std::string where;  // "target segments 12 and 40"
};

Region failureRegion(const Chain& target, const MotionCheckFailure& f, bool planar) {
  Region out;
  if (f.kind == MotionCheckFailure::Kind::None || f.kind == MotionCheckFailure::Kind::Other || f.points.empty() ||
      target.size() < 3)
    return out;
  const double r = f.ropeRadius > 0 ? f.ropeRadius : suggestedRopeRadius(target);
  const std::vector<double> cum = cumulativeLengths(target);
  auto flat = [&](const Eigen::Vector3d& p) { return planar ? Eigen::Vector3d(p.x(), p.y(), 0) : p; };
  std::vector<double> arcs;
  std::vector<std::size_t> segs;
  for (const Eigen::Vector3d& p : f.points) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t seg = 0;
    for (std::size_t i = 0; i + 1 < target.size(); ++i) {
      const double d = pointSegmentDistance(flat(p), flat(target[i]), flat(target[i + 1]));
      if (d < best) best = d, seg = i;
    }
    if (best > 4 * r) continue;  // off the target: the loop, the feed line, a finger above it
    const Eigen::Vector3d q = closestPointOnSegment(flat(p), flat(target[seg]), flat(target[seg + 1]));
    arcs.push_back(cum[seg] + (q - flat(target[seg])).norm());
    segs.push_back(seg);
  }
  if (arcs.empty()) return out;
  std::vector<std::pair<double, double>> spans;
  for (double a : arcs) spans.emplace_back(a - 6 * r, a + 6 * r);
  const auto [lo, hi] = std::minmax_element(arcs.begin(), arcs.end());
  if (*hi - *lo <= 16 * r) spans.emplace_back(*lo - 6 * r, *hi + 6 * r);
  std::vector<char> in(target.size(), 0);
  for (std::size_t v = 0; v < target.size(); ++v)
    for (const auto& [a, b] : spans) in[v] = in[v] || (cum[v] >= a && cum[v] <= b);
  for (std::size_t s : segs) in[s] = in[s + 1] = 1;
  for (std::size_t v = 0; v < target.size(); ++v)
    if (in[v]) out.vertices.push_back(v);
  std::sort(segs.begin(), segs.end());
  segs.erase(std::unique(segs.begin(), segs.end()), segs.end());
  out.where = segs.size() == 1 ? "target segment " + std::to_string(segs[0])
                               : "target segments " + std::to_string(segs[0]) + " and " + std::to_string(segs[1]);
  return out;
}

// One try: the motion on the target, certified (fixed fingers certify their own).
struct Try {
  Result<Motion> motion = Error::internal("no motion");
  MotionCheckReport report;
  MotionCheckFailure failure;
};

Try runTry(MotionKind kind, const std::string& method, const Target& target, const WeaveResult& w, double fps,
           double ropeScale, int fixedLinksBelow, const FixedFoldPlans* fixedLaidOut, double* fixedLastResortWork) {
  Try t;
  FoldOptions options;
  if (ropeScale < 1 && kind != MotionKind::FoldFixed)
    options.ropeRadius = ropeScale * suggestedRopeRadius(target.chain());
  switch (kind) {
    case MotionKind::FoldSliding: t.motion = foldSliding(target.lift, options); break;
    case MotionKind::FoldFixed:
      t.motion = foldFixedCertified(target.lift, fps, {}, &t.report, &t.failure, fixedLinksBelow, fixedLaidOut,
                                    fixedLastResortWork);
      break;
    case MotionKind::Weave:
      t.motion = target.isAligned ? weaveMotion(target.aligned, w, options) : layWarpMotion(target.lift, options);
      break;
    case MotionKind::Untangle:
      t.motion = !target.isAligned           ? takeUpWarpMotion(target.lift, options)
                 : method == "pull-through" ? untanglePullThrough(target.aligned, w, options)
                                            : untangleMotion(target.aligned, w, options);
      break;
  }
  if (t.motion && kind != MotionKind::FoldFixed) {
    auto cert = certifyMotion(t.motion.value(), fps, {}, &t.failure);
    if (cert) t.report = cert.value();
    else t.motion = cert.error();
  }
  if (!t.motion && t.failure.kind == MotionCheckFailure::Kind::None) {
    t.failure.kind = MotionCheckFailure::Kind::Other;
    t.failure.message = t.motion.error().message;
  }
  return t;
}

// "1.5 %".
std::string percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", 100 * share);
  return buf;
}

std::string ropeScaleText(double scale) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "rope %.3g as thick", scale);
  return buf;
}

}  // namespace

std::string describeAttempt(const MotionAttempt& a) {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
  if (!a.align.empty()) add(a.align + " ALIGN");
  if (!a.method.empty()) add(a.method);
  if (a.flattened) add("flattened");
  if (a.spread) add("spread");
  if (a.localSpreads > 0)
    add("spread locally " + std::to_string(a.localSpreads) + (a.localSpreads == 1 ? " time" : " times"));
  if (!a.flattened && !a.spread && a.localSpreads == 0) add("as laid out");
  if (a.ropeScale != 1) add(ropeScaleText(a.ropeScale));
  return s;
}

Result<PlannedMotion> planMotion(MotionKind kind, const Diagram& diagram, double fps,
                                 std::vector<MotionAttempt>* log, const FixedFoldBound& fixedBound) {
  const bool fold = kind == MotionKind::FoldSliding || kind == MotionKind::FoldFixed;
  std::vector<MotionAttempt> tried;
  auto record = [&](const MotionAttempt& a) {
    tried.push_back(a);
    if (log) log->push_back(a);
  };

  // The targets, in the order they are tried.
  std::vector<Target> targets;
  WeaveResult w;
  if (!fold) w = weaveBest(diagram.code);
  if (fold || w.sequences.empty()) {
    // Folds, and a weave or untangle with an empty weft (every crossing a warp crossing:
    // the warp alone is laid, or taken up), start from the Theorem 11 lift.
    auto lift = liftPolygonal(diagram);
    if (!lift) return lift.error();
    Target t;
    t.lift = lift.value();
    targets.push_back(t);
  } else {
    auto plain = alignDiagram(diagram, w);
    if (!plain) return plain.error();
    // ALIGN's readable result (relaxed with the drag line pinned) gives the rope room
    // where the straightening squeezed the diagram against the line. It goes first when
    // it carries a rope kReadableRopeGain times as thick relative to its size (a thin
    // rope is hard to see and needs many certified states); else the plain one, which
    // keeps the layout's geometry.
    AlignOptions readableOptions;
    readableOptions.readable = true;
    auto readable = alignDiagram(diagram, w, readableOptions);
    Target p{"plain", true, plain.value(), plain->lift};
    if (readable) {
      Target r{"readable", true, readable.value(), readable->lift};
      const bool readableFirst = ropeShare(r.lift.vertices) >= kReadableRopeGain * ropeShare(p.lift.vertices);
      targets = readableFirst ? std::vector<Target>{r, p} : std::vector<Target>{p, r};
    } else {
      targets = {p};
    }
  }
  // Untangle: §6's pulls on every target first; the string pulled out through its own path
  // (which keeps clear of itself by construction) only where none certifies.
  std::vector<std::string> methods = {""};
  if (kind == MotionKind::Untangle) methods = targets.front().isAligned ? std::vector<std::string>{"reverse-weave", "pull-through"}
                                                                        : std::vector<std::string>{"reverse-weave"};

  std::string reason;  // why the last target was given up
  for (const std::string& method : methods) {
    for (const Target& start : targets) {
      Target cur = start;
      MotionAttempt a;
      a.align = start.align;
      a.alignMethod = start.aligned.method;
      a.method = method;
      a.change = "as laid out";
      SpreadReport spreading;
      bool flatTried = kind == MotionKind::FoldFixed, wholeSpreadTried = kind == MotionKind::FoldFixed;
      // A target steeper than a rope can follow is flattened before its first try.
      if (!flatTried && flatteningScale(cur.chain()) < kSteepScale) {
        flatTried = true;
        if (auto f = flattened(cur)) {
          cur = f.value();
          a.flattened = true;
          a.change = "flattened";
        }
      }
      // A target too tight for a rope is spread before its first try.
      if (!wholeSpreadTried && tooTight(cur.chain())) {
        wholeSpreadTried = true;
        if (auto sp = spreadTarget(cur, {}, &spreading)) {
          cur = sp.value();
          a.spread = true;
          a.change += ", spread";
        }
      }
      const int maxTries = method == "pull-through" ? 2 : kMaxTriesPerTarget;
      int tries = 0;
      for (;; ++tries) {
        if (tries == maxTries) {
          reason = std::to_string(maxTries) + " tries on the " + (start.align.empty() ? "" : start.align + " ") +
                   "target";
          break;
        }
        // The caller's plans are of the first target as laid out: the first try only.
        const bool first = tried.empty() && tries == 0;
        Try t = runTry(kind, method, cur, w, fps, a.ropeScale, fixedBound.linksBelow,
                       first ? fixedBound.laidOut : nullptr, fixedBound.lastResortWork);
        if (t.motion) {
          a.succeeded = true;
          record(a);
          PlannedMotion out;
          out.motion = std::move(t.motion).value();
          out.target = cur.lift;
          {
            const Motion& m = out.motion;
            const MotionState knotted = m.at(m.finalIsUnknot ? 0.0 : m.duration());
            std::vector<Eigen::Vector2d> xy;
            for (const Eigen::Vector3d& v : knotted.chain) xy.push_back(v.head<2>());
            if (auto d = certifyDiagram(m.target, std::move(xy), "motion")) out.knotted = std::move(d).value();
          }
          out.fps = fps;
          out.statesChecked = t.report.statesChecked;
          out.minClearance = t.report.minClearance;
          out.weaveRegrasps = fold ? 0 : w.regrasps();
          out.spread = a.spread;
          out.spreading = a.spread ? spreading : SpreadReport{};
          out.relaxedAlign = start.align == "readable";
          out.alignMethod = cur.aligned.method;
          out.ropeThinned = a.ropeScale < 1;
          out.ropeScale = a.ropeScale;
          out.flattened = a.flattened;
          out.localSpreads = a.localSpreads;
          out.untangleMethod = kind == MotionKind::Untangle ? (method.empty() ? "reverse-weave" : method) : "";
          out.attempts = tried;
          return out;
        }
        a.failure = t.motion.error().message;
        record(a);
        a.failure.clear();
        // Change the target where it failed: the first change that is possible.
        if (!flatTried) {
          flatTried = true;
          if (flatteningScale(cur.chain()) < 1 - 1e-12) {
            if (auto f = flattened(cur)) {
              cur = f.value();
              a.flattened = true;
              a.change = "flattened";
              continue;
            }
          }
        }
        if (method != "pull-through") {
          const Region region = failureRegion(cur.chain(), t.failure, kind == MotionKind::FoldFixed);
          if (!region.vertices.empty()) {
            SpreadOptions o;
            o.movable = region.vertices;
            o.maxMoves = kLocalSpreadMoves;
            o.planar = kind == MotionKind::FoldFixed;
            SpreadReport local;
            auto sp = spreadTarget(cur, o, &local);
            if (sp && local.moves > 0) {
              cur = sp.value();
              ++a.localSpreads;
              a.change = "spread around " + region.where;
              continue;
            }
          }
          if (!wholeSpreadTried) {
            wholeSpreadTried = true;
            auto sp = spreadTarget(cur, {}, &spreading);
            if (sp && spreading.moves > 0) {
              cur = sp.value();
              a.spread = true;
              a.change = "spread";
              continue;
            }
          }
        }
        if (kind != MotionKind::FoldFixed && ropeShare(cur.chain()) * a.ropeScale * kRopeThinning >= kThinnestRopeShare) {
          a.ropeScale *= kRopeThinning;
          a.change = ropeScaleText(a.ropeScale);
          continue;
        }
        reason = "no change of the " + (start.align.empty() ? std::string() : start.align + " ") +
                 "target left to try: " +
                 (t.failure.kind == MotionCheckFailure::Kind::Other
                      ? std::string("the failure names no place to make room at")
                      : "spreading where it failed makes no more room") +
                 (kind == MotionKind::FoldFixed
                      ? ""
                      : ", and the rope is at its readability floor (" + percent(kThinnestRopeShare) +
                            " of the size) or thinner already");
        break;
      }
    }
  }
  const std::string last = tried.empty() ? std::string() : "[" + describeAttempt(tried.back()) + "] " + tried.back().failure;
  return Error::refused(std::string(motionKindName(kind)) + ": no certified motion found in " +
                        counted(static_cast<long long>(tried.size()), "try", "tries") + " (" + reason + "); the last try, " + last);
}

namespace {
Json point(const Eigen::Vector3d& p) {
  Json a = Json::array();
  a.push(p.x());
  a.push(p.y());
  a.push(p.z());
  return a;
}
}  // namespace

Json motionJson(const PlannedMotion& pm) {
  const Motion& m = pm.motion;
  Json j = Json::object();
  j.set("motion", motionKindName(m.kind));
  j.set("fps", pm.fps);
  j.set("target_code", m.target.toString());
  j.set("links", m.links);
  j.set("fingers_used", m.fingersUsed);
  j.set("regrasps", m.regrasps);
  j.set("rope_radius", m.ropeRadius);
  j.set("certified", true);
  const double T = m.duration();
  const long frames = static_cast<long>(std::floor(T * pm.fps + 1e-9)) + 1;
  Json fr = Json::array();
  for (long n = 0; n < frames; ++n) {
    const double t = std::min(T, n / pm.fps);
    const MotionState st = m.at(t);
    Json f = Json::object();
    f.set("t", t);
    f.set("caption", m.captionAt(t));
    Json chain = Json::array();
    for (const auto& p : st.chain) chain.push(point(p));
    f.set("chain", chain);
    Json fingers = Json::array();
    for (const auto& fs : st.fingers) {
      Json o = Json::object();
      o.set("id", fs.id);
      o.set("pos", point(fs.pos));
      o.set("holding", fs.holding);
      fingers.push(o);
    }
    f.set("fingers", fingers);
    fr.push(f);
  }
  j.set("frames", fr);
  return j;
}

}  // namespace knot::core
