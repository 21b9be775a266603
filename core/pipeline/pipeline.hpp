#pragma once
// The pipeline: one path from a BuildSpec to what every command shows. It resolves the
// knot, decides realizability, lays the diagram out, aligns it (Algorithm 5) when asked,
// lifts it (Theorem 11), and plans tying motions; every diagram, lift and motion it
// returns was certified once, by the stage that made it, and nothing after it certifies
// again. The fallback policy lives here, and each try it makes is recorded.

#include <optional>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/codes/catalog.hpp"
#include "core/codes/identify.hpp"
#include "core/diagram/diagram.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/motion/motion_plan.hpp"
#include "core/pipeline/build_spec.hpp"
#include "core/weave/align.hpp"

namespace knot::core {

// One try of the pipeline, and how it ended.
struct Attempt {
  LayoutMethod layout = kDefaultLayout;  // the layout it was made on
  // A motion try (motion_plan.hpp); unset for a try that failed at the layout.
  std::optional<MotionAttempt> motion;
  bool succeeded = false;
  std::string failure;  // why it failed ("" if it succeeded)
};

// "balanced layout, readable ALIGN, spread": for messages and reports.
std::string describeAttempt(const Attempt& a);

// Everything built for a spec; certified.
struct BuildResult {
  ResolvedKnot knot;
  LayoutMethod layout = kDefaultLayout;   // the layout used
  Diagram diagram;                        // certified; ALIGN's when the spec aligns
  Lift lift;                              // certified, of the spec's kind
  Lift grasp;                             // certified Theorem 11 lift: where fingers grasp
  std::optional<AlignedDiagram> aligned;  // the spec aligns: ALIGN's result
  std::optional<PaperLayoutTrace> trace;  // paper layout with keepTrace: its steps
  std::vector<Attempt> attempts;          // the layouts tried, in order
};

// A certified tying motion with what it was planned on.
struct MotionBuild {
  BuildResult build;        // the diagram the motion was planned for
  PlannedMotion planned;    // the motion and its certificate's figures
  std::vector<Attempt> attempts;  // every try: layouts, ALIGN results, ropes, spreading
};

// Resolves the knot: a table's name, a catalog name or a code, the cut applied.
// Errors carry ErrorSubject::Code (offsets into spec.text) or ErrorSubject::Cut.
Result<ResolvedKnot> resolveKnot(const KnotSpec& spec);

// Realizability (Lemma 6): whether the open code has a diagram with both ends in the
// exterior cell. Error::input("no planar diagram: …") with ErrorSubject::Code if not.
Result<void> checkRealizable(const GaussCode& code);

// What build() checks before any layout, from the spec alone: the knot resolves and is
// realizable; for ALIGN, the weaving sequence exists (Algorithm 4) and the lift is
// polygonal. Returns the knot; errors as build's. `knotbench check` uses it, so that a
// check raises what a run would from the script alone.
Result<ResolvedKnot> checkSpec(const BuildSpec& spec);

// Builds the diagram and its lifts. Errors: the knot's (as resolveKnot); the layout's
// and ALIGN's, with ErrorSubject::Layout (a layout that declines the code is
// ErrorKind::Refused); the lift's, with ErrorSubject::Lift.
Result<BuildResult> build(const BuildSpec& spec);

// ALIGN (Algorithm 5) of a built diagram that is not aligned itself: the weaving sequence
// spec.sequence of the better end (Algorithm 4) put on one straight line, with its
// certified lift. Errors carry ErrorSubject::Layout: Error::input("no weaving sequence to
// align (m = 0)"), a sequence that does not exist, or ALIGN's own.
Result<AlignedDiagram> alignBuilt(const BuildResult& built, const AlignSpec& spec);

// Plans and certifies a tying motion for the spec's diagram. Without a layout method in
// the spec it tries the layouts of LayoutSpec::motionOrder (the default one, then the
// paper's) until the motion certifies; an untangle that could only be pulled through is
// kept only where no later layout certifies §6's pulls. A fixed-finger fold without a
// method is planned on the minimal (k ≤ 10) and compact layouts and on those of
// motionOrder, and keeps the one with the fewest links (fixed fingers count links;
// Theorem 12), within 3S of its own target of S segments where it can: every layout's
// folds are planned first (cheap), the layouts certified in order of the links of the
// plan each certifies first, and on each the plans only while they could beat the best
// certified so far (a layout stopped so records the try "the next plan to certify has N
// links or more"). With a method, that
// layout alone. Each layout's motion tries are planMotion's. Errors: the build's, and
// the motion's (the first layout's when several fail alike).
Result<MotionBuild> planMotionFor(const BuildSpec& spec, const MotionSpec& motion);

// Names the knot the final frame of a certified motion ties (core/codes/identify.hpp):
// the frame's projection is certified as a diagram of the motion's target code, its
// crossing signs are read from it exactly (crossingSigns), and the closure of that signed
// code is identified, chirality included. An untangling ends at the unknot.
Result<Identification> identifyFinalFrame(const PlannedMotion& planned, const IdentifyOptions& options = {});

// The paper construction's steps for a code (Algorithms 1–3, Lemma 9), as far as it
// gets: also for a code it fails on (then trace.failure says why).
PaperLayoutTrace paperConstruction(const GaussCode& code, const PaperLayoutOptions& options = {});

}  // namespace knot::core
