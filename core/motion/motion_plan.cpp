#include "core/motion/motion_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <optional>

#include "core/weave/align.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/lift.hpp"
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

// A target worth spreading before planning: the rope would be thinner than a thousandth
// of the configuration's size (0.3 × its clearance).
bool tooTight(const std::vector<Eigen::Vector3d>& chain) {
  return 0.3 * spreadFigures(chain).clearanceBefore < 1e-3;
}

// The rope a configuration carries relative to its size (suggestedRopeRadius: 0.3 × its
// clearance, at most 2 % of its diameter).
double ropeShare(const std::vector<Eigen::Vector3d>& chain) {
  return std::min(0.02, 0.3 * spreadFigures(chain).clearanceBefore);
}

// ALIGN's readable result is woven first when its rope is at least this much thicker
// (relative to its size) than the plain result's.
constexpr double kReadableRopeGain = 1.5;

// The share of its rope a weave or untangle is planned with when neither ALIGN result
// certifies with the whole rope.
constexpr double kThinnerRope = 0.6;

}  // namespace

std::string describeAttempt(const MotionAttempt& a) {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
  if (!a.align.empty()) add(a.align + " ALIGN");
  if (!a.method.empty()) add(a.method);
  add(a.spread ? "spread" : "as laid out");
  if (a.ropeScale != 1) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "rope %g as thick", a.ropeScale);
    add(buf);
  }
  return s;
}

Result<PlannedMotion> planMotion(MotionKind kind, const Diagram& diagram, double fps,
                                 std::vector<MotionAttempt>* log) {
  const bool fold = kind == MotionKind::FoldSliding || kind == MotionKind::FoldFixed;
  std::vector<MotionAttempt> tried;
  auto record = [&](const MotionAttempt& a) {
    tried.push_back(a);
    if (log) log->push_back(a);
  };

  // The targets, in the order they are tried.
  struct Target {
    std::string align;       // "plain" or "readable"; "" for folds
    AlignedDiagram aligned;  // weave and untangle
    Lift lift;
  };
  std::vector<Target> targets;
  WeaveResult w;
  if (fold) {
    auto lift = liftPolygonal(diagram);
    if (!lift) return lift.error();
    targets.push_back({"", {}, lift.value()});
  } else {
    w = weaveBest(diagram.code);
    if (w.sequences.empty())
      return Error::input(std::string(motionKindName(kind)) +
                          ": the code has no weaving sequence to drag along a line");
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
    Target p{"plain", plain.value(), plain->lift};
    if (readable) {
      Target r{"readable", readable.value(), readable->lift};
      const bool readableFirst = ropeShare(r.lift.vertices) >= kReadableRopeGain * ropeShare(p.lift.vertices);
      targets = readableFirst ? std::vector<Target>{r, p} : std::vector<Target>{p, r};
    } else {
      targets = {p};
    }
  }

  // The rounds: the rope each target carries, then kThinnerRope of it (a near miss of the
  // loop, a post or a finger by a fraction of a diameter); an untangle whose §6 pulls do
  // not certify is then pulled through its own path, which keeps clear of itself by
  // construction.
  struct Round {
    std::string method;
    double ropeScale;
  };
  std::vector<Round> rounds;
  if (fold) rounds = {{"", 1}};
  else if (kind == MotionKind::Weave) rounds = {{"", 1}, {"", kThinnerRope}};
  else rounds = {{"reverse-weave", 1}, {"reverse-weave", kThinnerRope}, {"pull-through", 1}};

  for (const Round& round : rounds) {
    for (const Target& target : targets) {
      // As laid out, then spread; spread first when the target is too tight for a rope.
      const bool spreadFirst = tooTight(target.lift.vertices);
      for (const bool spread : {spreadFirst, !spreadFirst}) {
        MotionAttempt a;
        a.align = target.align;
        a.alignMethod = target.aligned.method;
        a.spread = spread;
        a.ropeScale = round.ropeScale;
        a.method = round.method;
        Lift lift = target.lift;
        AlignedDiagram aligned = target.aligned;
        SpreadReport spreading;
        if (spread) {
          if (fold) {
            auto s = spreadLift(lift, {}, &spreading);
            if (!s) {
              a.failure = "cannot be spread: " + s.error().message;
              record(a);
              continue;
            }
            lift = s.value();
          } else {
            auto s = spreadAligned(aligned, {}, &spreading);
            if (!s) {
              a.failure = "cannot be spread: " + s.error().message;
              record(a);
              continue;
            }
            aligned = s.value();
            lift = aligned.lift;
          }
        }
        FoldOptions options;
        if (!fold && round.ropeScale < 1 && !tooTight(aligned.lift.vertices))
          options.ropeRadius = round.ropeScale * suggestedRopeRadius(aligned.lift.vertices);
        Result<Motion> motion = Error::internal("no motion");
        MotionCheckReport report;
        switch (kind) {
          case MotionKind::FoldSliding: motion = foldSliding(lift); break;
          case MotionKind::FoldFixed: motion = foldFixedCertified(lift, fps, {}, &report); break;
          case MotionKind::Weave: motion = weaveMotion(aligned, w, options); break;
          case MotionKind::Untangle:
            motion = round.method == "pull-through" ? untanglePullThrough(aligned, w, options)
                                                    : untangleMotion(aligned, w, options);
            break;
        }
        if (motion && kind != MotionKind::FoldFixed) {  // foldFixedCertified has certified it
          auto cert = certifyMotion(motion.value(), fps);
          if (cert) report = cert.value();
          else motion = cert.error();
        }
        if (!motion) {
          a.failure = motion.error().message;
          record(a);
          continue;
        }
        a.succeeded = true;
        record(a);
        PlannedMotion out;
        out.motion = std::move(motion).value();
        out.target = lift;
        {
          const Motion& m = out.motion;
          const MotionState knotted = m.at(m.finalIsUnknot ? 0.0 : m.duration());
          std::vector<Eigen::Vector2d> xy;
          for (const Eigen::Vector3d& v : knotted.chain) xy.push_back(v.head<2>());
          if (auto d = certifyDiagram(m.target, std::move(xy), "motion")) out.knotted = std::move(d).value();
        }
        out.fps = fps;
        out.statesChecked = report.statesChecked;
        out.minClearance = report.minClearance;
        out.weaveRegrasps = fold ? 0 : w.regrasps();
        out.spread = spread;
        out.spreading = spread ? spreading : SpreadReport{};
        out.relaxedAlign = target.align == "readable";
        out.alignMethod = aligned.method;
        out.ropeThinned = round.ropeScale < 1;
        out.untangleMethod = round.method;
        out.attempts = tried;
        return out;
      }
    }
  }
  std::string why;
  for (const MotionAttempt& a : tried) why += (why.empty() ? "" : "; ") + ("[" + describeAttempt(a) + "] " + a.failure);
  return Error::internal(std::string(motionKindName(kind)) + ": no try certifies: " + why);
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
