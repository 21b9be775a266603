#pragma once
// Tying motions in animations (paper §4–§6): fold-sliding, fold-fixed, weave and untangle
// run as `animate` motions. The motion is planned and certified for the current knot
// before any frame is drawn (core/motion/motion_plan.hpp); each frame then draws the string,
// fingers and fixtures of the motion at that frame's time.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/exec/animate_render.hpp"
#include "app/exec/motions.hpp"
#include "core/diagram/diagram.hpp"
#include "core/pipeline/pipeline.hpp"
#include "render/motion_view.hpp"

namespace knot::app {

// The tying motions' names, in the order `animate --help` lists them.
const std::vector<std::string>& tyingMotionNames();
// Whether `name` is a tying motion (rather than a camera motion).
bool isTyingMotion(const std::string& name);

// The parameters a tying motion takes: `angle` (degrees the camera turns while it
// plays, default 0), `hold` (seconds the final state stays, default 1), `closing`
// (seconds of the closing shot after the hold: the tied knot beside its labelled
// diagram, default kClosingSeconds, 0 = none) and `framing` (Framing: work, the default,
// follow or stage).
std::vector<std::string> tyingMotionParams();

// The closing shot's default length in seconds, and the direction it shows the knot from
// (degrees): from the diagram's bottom edge (its x to the right) and from high up.
constexpr double kClosingSeconds = 2.5;
constexpr double kClosingAzimuth = -90;
constexpr double kClosingElevation = 50;

// The camera elevation (degrees) of a tying motion when the user gave none: lower than a
// still's (35), so that the flat work of a fold or a weave spreads across the wide picture
// while the fingers and the string rising over the work stay in it (framing=work keeps
// all of that in view); the shadows on the ground give the depth.
constexpr double kTyingElevation = 20;

// How captions name a knot of the catalog or a table: "the overhand knot", "the
// figure-eight knot", "the knot 6_3"; "the knot" for a code without a name.
std::string knotSubject(const std::string& name);
// The same for a resolved knot, by its everyday name (a catalog entry's first alias:
// "overhand" for 3_1) when it has one.
std::string knotSubject(const core::ResolvedKnot& knot);

// MotionInfo::plan for the tying motions: the motion (options.tying), its natural
// duration plus the hold, its phases as captions, an optional camera turn.
core::Result<void> planTyingMotion(const AnimateOptions& options, MotionPlan& plan);

// Options to check before the motion is planned (`knotbench check`, and the CLI before
// it lays out the knot): a tying motion gets a placeholder motion, a frame range is kept
// only when the frame count does not depend on the motion's length, and camera keys
// without a distance (fitted later) get a placeholder one.
AnimateOptions optionsForEarlyCheck(const AnimateOptions& options);

// The motion's own time (seconds) at timeline time `t`: it runs over the first
// plan.motionShare of the timeline up to its last frame, eased by plan.easing, then holds.
double motionTimeAt(const AnimationPlan& plan, double t);
// The timeline time at which the motion reaches its time `motionTime` (the inverse).
double timelineTimeOf(const AnimationPlan& plan, double motionTime);

// A tying motion ready to animate.
struct TyingSetup {
  core::PlannedMotion planned;                  // with its certificate's figures
  std::shared_ptr<const core::Motion> motion;   // the same motion, shared with the plan
  render::MotionStage stage;                    // fixed over the frames
  render::Scene bounds;                         // the whole motion, for fitting the camera
  std::string summary;                          // "fold-sliding: certified (… states checked, …)"
  std::optional<core::Diagram> diagram;         // the knotted state's diagram, for the closing shot
};

// A certified motion (core/pipeline: planMotionFor) made ready to animate: its stage,
// the bounds a fixed camera is fitted to, the summary line and the diagram the closing
// shot shows (core::PlannedMotion::knotted: the projection of the knotted state).
TyingSetup prepareTying(core::PlannedMotion planned, const render::ViewOptions& view);

// The camera azimuth (degrees) for a tying motion when the user gave none: across its
// straight string (the start's; untangling: the end's), so that the string runs over the
// picture rather than towards the eye; of the two such directions, the one nearer to
// `preferred`. `preferred` itself when the string is mostly vertical.
double tyingAzimuth(const core::Motion& motion, double preferred);

// Whether timeline time `t` lies in the closing shot (the last plan.closingShare of the
// timeline up to its last frame).
bool inClosingShot(const AnimationPlan& plan, double t);

// A frame source drawing the motion of `plan` (plan.motion) at each frame, framed as
// plan.framing says, between the bands of `look`; in the closing shot the tied knot
// (untangling: the knot it started from) beside its labelled diagram.
FrameSource tyingFrames(render::Renderer& renderer, const AnimationPlan& plan, const TyingSetup& setup,
                        const render::ViewOptions& view, const AnimationLook& look);

}  // namespace knot::app
