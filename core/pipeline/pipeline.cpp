#include "core/pipeline/pipeline.hpp"

#include <algorithm>
#include <utility>

#include "core/codes/gauss_parser.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/layout_compact.hpp"
#include "core/diagram/lift.hpp"
#include "core/diagram/planar_embedding.hpp"
#include "core/weave/weaving.hpp"

namespace knot::core {

const char* layoutMethodName(LayoutMethod m) {
  switch (m) {
    case LayoutMethod::Balanced: return "balanced";
    case LayoutMethod::Paper: return "paper";
    case LayoutMethod::Compact: return "compact";
    case LayoutMethod::Minimal: return "minimal";
  }
  return "";
}

std::optional<LayoutMethod> layoutMethodFromName(std::string_view name) {
  for (LayoutMethod m : {LayoutMethod::Balanced, LayoutMethod::Paper, LayoutMethod::Compact, LayoutMethod::Minimal})
    if (name == layoutMethodName(m)) return m;
  return std::nullopt;
}

const std::vector<std::string>& layoutMethodNames() {
  static const std::vector<std::string> names = {"balanced", "paper", "compact", "minimal"};
  return names;
}

const char* liftKindName(LiftKind k) { return k == LiftKind::Smooth ? "smooth" : "polygonal"; }

std::optional<LiftKind> liftKindFromName(std::string_view name) {
  if (name == "polygonal") return LiftKind::Polygonal;
  if (name == "smooth") return LiftKind::Smooth;
  return std::nullopt;
}

std::string describeAttempt(const Attempt& a) {
  std::string s = std::string(layoutMethodName(a.layout)) + " layout";
  if (a.motion) s += ", " + describeAttempt(*a.motion);
  return s;
}

Result<ResolvedKnot> resolveKnot(const KnotSpec& spec) {
  const std::string& text = spec.text;
  if (spec.code) {
    ResolvedKnot out;
    out.code.format = CodeFormat::Paper;
    out.code.open = spec.code->normalized();
    if (spec.cut != 0) {
      auto cut = cutClosedCode(out.code.open.closure(), spec.cut);
      if (!cut) return cut.error();
      out.code.open = cut.value();
    }
    return out;
  }
  if (spec.notation == KnotNotation::Auto) {
    auto r = spec.table ? core::resolveKnot(text, spec.cut, *spec.table) : core::resolveKnot(text, spec.cut);
    if (!r) return r.error().subject == ErrorSubject::Unspecified ? r.error().about(ErrorSubject::Code) : r.error();
    return r;
  }
  ResolvedKnot out;
  if (spec.notation == KnotNotation::DT) {
    auto closed = parseDTCode(text);
    if (!closed) return closed.error().about(ErrorSubject::Code);
    auto open = cutClosedCode(closed.value(), spec.cut);
    if (!open) return open.error();
    out.code.format = CodeFormat::DT;
    out.code.closed = closed.value();
    out.code.open = open.value();
    return out;
  }
  auto open = parseGaussCode(text);
  if (!open) return open.error().about(ErrorSubject::Code);
  out.code.format = CodeFormat::Paper;
  out.code.open = open.value().normalized();
  if (spec.cut != 0) {
    auto cut = cutClosedCode(out.code.open.closure(), spec.cut);
    if (!cut) return cut.error();
    out.code.open = cut.value();
  }
  return out;
}

Result<void> checkRealizable(const GaussCode& code) {
  if (code.crossingCount() == 0) return success();  // the straight string
  auto embedding = embedDiagram(code);
  if (!embedding) return embedding.error().about(ErrorSubject::Code);
  return success();
}

namespace {

// The layout of `code` by `method`, certified by the layout itself. A code without
// crossings is the straight string, one segment, on every layout.
Result<Diagram> layOut(const GaussCode& code, const LayoutSpec& spec, LayoutMethod method,
                       std::optional<PaperLayoutTrace>* trace) {
  if (code.crossingCount() == 0) {
    auto d = certifyDiagram(code, {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)}, layoutMethodName(method));
    if (d) d->method = layoutMethodName(method);
    return d;
  }
  if (method == LayoutMethod::Paper) {
    PaperLayoutTrace steps;
    auto d = layoutPaper(code, spec.paper, spec.keepTrace ? &steps : nullptr);
    if (spec.keepTrace) *trace = std::move(steps);
    return d;
  }
  if (method == LayoutMethod::Compact) return layoutCompact(code, spec.compact);
  if (method == LayoutMethod::Minimal) return layoutMinimal(code, spec.compact);
  return layoutBalanced(code, spec.balanced);
}

// The errors of several layouts as one: the first one when there is one, else every
// layout's message, of the gravest kind among them.
Error combined(const std::vector<std::pair<LayoutMethod, Error>>& errors) {
  if (errors.size() == 1) return errors.front().second;
  auto rank = [](ErrorKind k) {
    switch (k) {
      case ErrorKind::Internal: return 3;
      case ErrorKind::Runtime: return 2;
      case ErrorKind::Input: return 1;
      case ErrorKind::Refused: return 0;
    }
    return 0;
  };
  Error out = errors.front().second;
  out.message.clear();
  out.offset.reset();
  for (const auto& [layout, e] : errors) {
    if (rank(e.kind) > rank(out.kind)) out.kind = e.kind;
    out.message += (out.message.empty() ? "" : "; ") + std::string(layoutMethodName(layout)) + " layout: " + e.message;
  }
  return out;
}

}  // namespace

Result<ResolvedKnot> checkSpec(const BuildSpec& spec) {
  auto knot = resolveKnot(spec.knot);
  if (!knot) return knot.error();
  if (auto ok = checkRealizable(knot->code.open); !ok) return ok.error();
  if (spec.align) {
    // Algorithm 4 alone decides whether the sequence to align exists.
    const WeaveResult weave = weaveBest(knot->code.open);
    if (weave.regrasps() == 0) return Error::input("no weaving sequence to align (m = 0)").about(ErrorSubject::Layout);
    if (spec.align->sequence < 0 || spec.align->sequence >= weave.regrasps())
      return Error::input("sequence=" + std::to_string(spec.align->sequence + 1) + " but the better end has " +
                          std::to_string(weave.regrasps()) + " weaving sequence(s)")
          .about(ErrorSubject::Layout);
    if (spec.lift.kind == LiftKind::Smooth)
      return Error::input("the aligned layout has its own lift (Algorithm 5, step 5); use 'lift polygonal'")
          .about(ErrorSubject::Lift);
  }
  return knot;
}

Result<BuildResult> build(const BuildSpec& spec) {
  auto knot = checkSpec(spec);
  if (!knot) return knot.error();
  BuildResult r;
  r.knot = std::move(knot).value();
  const GaussCode& code = r.knot.code.open;
  r.layout = spec.layout.chosen();
  auto diagram = layOut(code, spec.layout, r.layout, &r.trace);
  Attempt tried{r.layout, std::nullopt, diagram.ok(), diagram ? "" : diagram.error().message};
  r.attempts.push_back(tried);
  if (!diagram) return diagram.error().about(ErrorSubject::Layout);
  r.diagram = std::move(diagram).value();
  if (!r.diagram.certified)
    return Error::internal(std::string("the ") + layoutMethodName(r.layout) + " layout returned an uncertified diagram");
  if (spec.align) {
    auto aligned = alignBuilt(r, *spec.align);
    if (!aligned) return aligned.error();
    r.diagram = aligned->diagram;
    r.grasp = r.lift = aligned->lift;
    r.aligned = std::move(aligned).value();
    return r;
  }
  auto grasp = liftPolygonal(r.diagram);
  if (!grasp) return grasp.error().about(ErrorSubject::Lift);
  r.grasp = std::move(grasp).value();
  if (spec.lift.kind == LiftKind::Smooth) {
    auto smooth = liftSmooth(r.diagram, spec.lift.samples);
    if (!smooth) return smooth.error().about(ErrorSubject::Lift);
    r.lift = std::move(smooth).value();
  } else {
    r.lift = r.grasp;
  }
  if (!r.lift.certified || !r.grasp.certified)
    return Error::internal(std::string("the ") + liftKindName(spec.lift.kind) + " lift is not certified");
  return r;
}

Result<AlignedDiagram> alignBuilt(const BuildResult& built, const AlignSpec& spec) {
  if (built.aligned) return Error::input("the diagram is aligned already").about(ErrorSubject::Layout);
  // Algorithm 4 from the better end, then ALIGN (Algorithm 5) of the chosen sequence; the
  // aligned diagram comes with its own certified lift (step 5: the weft crossings on one
  // line).
  const WeaveResult weave = weaveBest(built.knot.code.open);
  if (weave.regrasps() == 0) return Error::input("no weaving sequence to align (m = 0)").about(ErrorSubject::Layout);
  if (spec.sequence < 0 || spec.sequence >= weave.regrasps())
    return Error::input("sequence=" + std::to_string(spec.sequence + 1) + " but the better end has " +
                        std::to_string(weave.regrasps()) + " weaving sequence(s)")
        .about(ErrorSubject::Layout);
  AlignOptions options;
  options.sequence = spec.sequence;
  options.readable = spec.readable;
  auto aligned = alignDiagram(built.diagram, weave, options);
  if (!aligned) return aligned.error().about(ErrorSubject::Layout);
  return aligned;
}

namespace {

// Where a try on one layout stopped.
enum class TryStage { Done, Build, Plan };

// Whether a failure at `stage` holds for every layout, so that no other is worth trying:
// the knot itself is wrong (a build error that is not the layout's or the lift's), or
// the code has no motion of this kind (a planning error on the input, e.g. no weaving
// sequence).
bool failsOnEveryLayout(TryStage stage, const Error& e) {
  return (stage == TryStage::Build && e.subject != ErrorSubject::Layout && e.subject != ErrorSubject::Lift) ||
         (stage == TryStage::Plan && e.kind == ErrorKind::Input);
}

// Builds `spec` on `layout` and plans the motion there; every try goes to `attempts`,
// and `stage` says where a failure came from.
Result<MotionBuild> planOn(const BuildSpec& spec, LayoutMethod layout, const MotionSpec& motion,
                           std::vector<Attempt>& attempts, TryStage& stage) {
  BuildSpec s = spec;
  s.layout.method = layout;
  auto built = build(s);
  if (!built) {
    attempts.push_back({layout, std::nullopt, false, built.error().message});
    stage = TryStage::Build;
    return built.error();
  }
  std::vector<MotionAttempt> tries;
  auto planned = planMotion(motion.kind, built->diagram, motion.fps, &tries);
  for (const MotionAttempt& t : tries) attempts.push_back({layout, t, t.succeeded, t.failure});
  if (!planned) {
    stage = TryStage::Plan;
    return planned.error();
  }
  stage = TryStage::Done;
  return MotionBuild{std::move(built).value(), std::move(planned).value(), {}};
}

// Fixed fingers count links, which the layout's segments bound (Theorem 12): without a
// layout in the spec, a fixed-finger fold is planned on the layouts with the fewest
// segments (minimal for k ≤ 10, compact) and on those of `order`, and the one with the
// fewest links is kept (the first of them on a tie), among those within the proof's 3S
// of their own target where there are any. Planning is cheap beside certifying: every
// layout's folds (as laid out) are planned first, the layouts are certified in order of
// the links of the plan each certifies first (ties: the order above), and on each the
// plans in the planner's order only while they could beat the best fold certified so far
// (FixedFoldBound: fewer links, or within 3S where the best is not). So no plan is
// certified that today's order of every layout would not certify, and the fold kept is
// that order's unless a plan left out would have failed and one after it beaten the best. Unset if none certifies; the tries go to `attempts` in the order above, each
// layout's failure to `errors` and, where a failure holds for every layout (the knot is
// wrong, or the code has no motion of this kind), the first of them to `stop`; nothing
// is tried if the knot does not resolve.
std::optional<MotionBuild> fewestLinks(const BuildSpec& spec, const MotionSpec& motion,
                                       const std::vector<LayoutMethod>& order, std::vector<Attempt>& attempts,
                                       std::vector<std::pair<LayoutMethod, Error>>& errors,
                                       std::optional<Error>& stop) {
  std::optional<MotionBuild> best;
  auto knot = resolveKnot(spec.knot);
  if (!knot) return best;  // planMotionFor's loop reports it as build() does
  std::vector<LayoutMethod> layouts = {LayoutMethod::Compact};
  if (knot->code.open.crossingCount() <= kMinimalMaxCrossings) layouts.insert(layouts.begin(), LayoutMethod::Minimal);
  for (LayoutMethod m : order)
    if (std::find(layouts.begin(), layouts.end(), m) == layouts.end()) layouts.push_back(m);
  // Each layout built and its folds planned; its fewest links orders the certificates.
  struct Layout {
    std::optional<BuildResult> built;
    FixedFoldPlans plans;
    bool planned = false;  // plans are the fold's first try (the lift certified)
    std::pair<int, int> fewest{2, 0};  // (over 3S, links) of its first plan; 2 if unknown
    std::vector<Attempt> attempts;
    std::optional<Error> error;
    TryStage stage = TryStage::Done;
  };
  std::vector<Layout> all(layouts.size());
  for (std::size_t i = 0; i < layouts.size(); ++i) {
    Layout& l = all[i];
    BuildSpec s = spec;
    s.layout.method = layouts[i];
    auto built = build(s);
    if (!built) {
      l.attempts.push_back({layouts[i], std::nullopt, false, built.error().message});
      l.error = built.error();
      l.stage = TryStage::Build;
      continue;
    }
    l.built = std::move(built).value();
    if (auto lift = liftPolygonal(l.built->diagram)) {
      l.plans = planFixedFolds(lift.value(), false);
      l.planned = true;
      if (auto n = firstCertifiedLinks(l.plans))
        l.fewest = {*n > 3 * static_cast<int>(l.built->diagram.segmentCount()), *n};
    }
  }
  std::vector<std::size_t> byFewest(layouts.size());
  for (std::size_t i = 0; i < byFewest.size(); ++i) byFewest[i] = i;
  std::stable_sort(byFewest.begin(), byFewest.end(),
                   [&](std::size_t a, std::size_t b) { return all[a].fewest < all[b].fewest; });
  // Within the proof's 3S for its own target of S segments first, then fewest links.
  auto key = [](const MotionBuild& m) {
    const int links = m.planned.motion.links;
    return std::make_pair(links > 3 * static_cast<int>(m.build.diagram.segmentCount()), links);
  };
  std::size_t bestAt = 0;  // the layout (index in `layouts`) of `best`
  for (std::size_t i : byFewest) {
    Layout& l = all[i];
    if (!l.built) continue;
    // The links a fold on this layout must stay below to beat the best: an earlier layout
    // wins a tie; within 3S beats over it.
    FixedFoldBound bound;
    if (best) {
      const auto [over, links] = key(*best);
      const int below = links + (i < bestAt ? 1 : 0);
      const int within = 3 * static_cast<int>(l.built->diagram.segmentCount()) + 1;
      bound.linksBelow = over ? std::max(within, below) : std::min(within, below);
    }
    if (l.planned) bound.laidOut = &l.plans;
    std::vector<MotionAttempt> tries;
    auto planned = planMotion(motion.kind, l.built->diagram, motion.fps, &tries, bound);
    for (const MotionAttempt& t : tries) l.attempts.push_back({layouts[i], t, t.succeeded, t.failure});
    if (!planned) {
      l.error = planned.error();
      l.stage = TryStage::Plan;
      continue;
    }
    MotionBuild mb{*l.built, std::move(planned).value(), {}};
    if (!best || key(mb) < key(*best) || (key(mb) == key(*best) && i < bestAt)) {
      best = std::move(mb);
      bestAt = i;
    }
  }
  if (!best && motion.kind == MotionKind::FoldFixed) {
    // Where no layout certifies a fold within the bounds: the plans the bounds left out,
    // within the larger ones (foldFixedCertified's last resort), layout by layout in the
    // same order, the first certified kept, their certificates' work within one budget.
    // Where none is, the answer is as before.
    double workLeft = kFixedFoldWorkLast;
    for (std::size_t i : byFewest) {
      Layout& l = all[i];
      if (!l.built) continue;
      FixedFoldBound bound;
      bound.lastResortWork = &workLeft;
      if (l.planned) bound.laidOut = &l.plans;
      std::vector<MotionAttempt> tries;
      auto planned = planMotion(motion.kind, l.built->diagram, motion.fps, &tries, bound);
      if (!planned) continue;
      for (MotionAttempt& t : tries) {
        t.change += ", larger bounds";
        l.attempts.push_back({layouts[i], t, t.succeeded, t.failure});
      }
      best = MotionBuild{*l.built, std::move(planned).value(), {}};
      break;
    }
  }
  for (Layout& l : all) attempts.insert(attempts.end(), l.attempts.begin(), l.attempts.end());
  // The failures of the layouts of `order`, in its order, as planMotionFor reports them.
  for (LayoutMethod m : order) {
    const Layout& l = all[static_cast<std::size_t>(std::find(layouts.begin(), layouts.end(), m) - layouts.begin())];
    if (!l.error) continue;
    const Error& e = *l.error;
    if (!stop && failsOnEveryLayout(l.stage, e)) stop = e;
    errors.emplace_back(m, e);
  }
  return best;
}

}  // namespace

Result<MotionBuild> planMotionFor(const BuildSpec& spec, const MotionSpec& motion) {
  const std::vector<LayoutMethod> layouts =
      spec.layout.method ? std::vector<LayoutMethod>{*spec.layout.method} : spec.layout.motionOrder;
  if (layouts.empty()) return Error::internal("planMotionFor(): no layout to try");
  std::vector<Attempt> attempts;
  std::vector<std::pair<LayoutMethod, Error>> errors;
  if (!spec.layout.method && motion.kind == MotionKind::FoldFixed) {
    // Every layout is tried there; where none certifies, its errors are the answer.
    std::optional<Error> stop;
    if (auto mb = fewestLinks(spec, motion, layouts, attempts, errors, stop)) {
      mb->attempts = attempts;
      return std::move(*mb);
    }
    if (stop) return *stop;
    if (!errors.empty()) return combined(errors);
  }
  std::optional<MotionBuild> secondBest;
  for (std::size_t i = 0; i < layouts.size(); ++i) {
    TryStage stage = TryStage::Done;
    auto tried = planOn(spec, layouts[i], motion, attempts, stage);
    if (!tried) {
      const Error& e = tried.error();
      if (failsOnEveryLayout(stage, e)) return e;
      errors.emplace_back(layouts[i], e);
      continue;
    }
    MotionBuild mb = std::move(tried).value();
    // An untangle pulled through its own path is kept only if no later layout certifies
    // §6's pulls.
    if (motion.kind == MotionKind::Untangle && mb.planned.untangleMethod == "pull-through" && layouts.size() > 1) {
      if (!secondBest) secondBest = std::move(mb);
      continue;
    }
    mb.attempts = attempts;
    return mb;
  }
  if (secondBest) {
    secondBest->attempts = attempts;
    return *secondBest;
  }
  return combined(errors);
}

Result<Identification> identifyFinalFrame(const PlannedMotion& planned, const IdentifyOptions& options) {
  const Motion& m = planned.motion;
  if (m.finalIsUnknot) return identifyCode(SignedCode{}, true, options);
  const MotionState last = m.at(m.duration());
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : last.chain) xy.emplace_back(p.x(), p.y());
  auto diagram = certifyDiagram(m.target, xy, "motion-final");
  if (!diagram) return diagram.error();
  auto lift = certifyLift(diagram.value(), last.chain, "motion-final");
  if (!lift) return lift.error();
  auto signs = crossingSigns(lift.value());
  if (!signs) return signs.error();
  std::vector<int> signByLabel(signs->size() + 1, 1);
  for (std::size_t l = 0; l < signs->size(); ++l) signByLabel[l + 1] = (*signs)[l];
  return identifyCode(normalizedSignedCode(m.target.passes(), signByLabel), true, options);
}

PaperLayoutTrace paperConstruction(const GaussCode& code, const PaperLayoutOptions& options) {
  PaperLayoutTrace trace;
  (void)layoutPaper(code, options, &trace);
  return trace;
}

}  // namespace knot::core
