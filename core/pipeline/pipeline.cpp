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
// of their own target where there are any. Unset if none certifies; tries go
// to `attempts`.
std::optional<MotionBuild> fewestLinks(const BuildSpec& spec, const MotionSpec& motion,
                                       const std::vector<LayoutMethod>& order, std::vector<Attempt>& attempts) {
  std::optional<MotionBuild> best;
  auto knot = resolveKnot(spec.knot);
  if (!knot) return best;
  std::vector<LayoutMethod> layouts = {LayoutMethod::Compact};
  if (knot->code.open.crossingCount() <= kMinimalMaxCrossings) layouts.insert(layouts.begin(), LayoutMethod::Minimal);
  for (LayoutMethod m : order)
    if (std::find(layouts.begin(), layouts.end(), m) == layouts.end()) layouts.push_back(m);
  for (LayoutMethod layout : layouts) {
    TryStage stage = TryStage::Done;
    auto mb = planOn(spec, layout, motion, attempts, stage);
    if (!mb) continue;
    // Within the proof's 3S for its own target of S segments first, then fewest links.
    auto key = [](const MotionBuild& m) {
      const int links = m.planned.motion.links;
      return std::make_pair(links > 3 * static_cast<int>(m.build.diagram.segmentCount()), links);
    };
    if (!best || key(*mb) < key(*best)) best = std::move(mb).value();
  }
  return best;
}

}  // namespace

Result<MotionBuild> planMotionFor(const BuildSpec& spec, const MotionSpec& motion) {
  const std::vector<LayoutMethod> layouts =
      spec.layout.method ? std::vector<LayoutMethod>{*spec.layout.method} : spec.layout.motionOrder;
  if (layouts.empty()) return Error::internal("planMotionFor(): no layout to try");
  std::vector<Attempt> attempts;
  if (!spec.layout.method && motion.kind == MotionKind::FoldFixed) {
    if (auto mb = fewestLinks(spec, motion, layouts, attempts)) {
      mb->attempts = attempts;
      return std::move(*mb);
    }
  }
  std::vector<std::pair<LayoutMethod, Error>> errors;
  std::optional<MotionBuild> secondBest;
  for (std::size_t i = 0; i < layouts.size(); ++i) {
    TryStage stage = TryStage::Done;
    auto tried = planOn(spec, layouts[i], motion, attempts, stage);
    if (!tried) {
      const Error& e = tried.error();
      // The knot itself is wrong, whatever the layout.
      if (stage == TryStage::Build && e.subject != ErrorSubject::Layout && e.subject != ErrorSubject::Lift) return e;
      // A code with no weaving sequence has none on any layout.
      if (stage == TryStage::Plan && e.kind == ErrorKind::Input) return e;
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
