#pragma once
// Frames of a tying motion (paper §4–§6): the string at one instant as a rope, the
// fingers that hold it (pressing on the rope) or wait released (lifted, grey), the posts
// and rods present at that instant, and a ground grid fixed for the whole motion so that
// nothing but the motion moves between frames.

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "core/motion/motion.hpp"
#include "render/scene.hpp"
#include "render/views.hpp"

namespace knot::render {

// Bounds of what a state shows: the string, its fingers with room for their markers
// above them, and its fixtures, grown by the rope radius `r`.
Eigen::AlignedBox3d stateBounds(const core::MotionState& state, double r);

// A framing that follows a motion: what to keep in view at each instant of the motion's
// own clock is what the motion shows from w seconds before to w seconds after it, with
// w = min(window, time left): the states at t − w, t and t + w (clipped to the motion)
// and at the sample instants (`perSecond` a second) strictly between them. A camera
// fitted to that glides without jumps: a sample leaves or enters the window exactly when
// the state at its edge is that sample's. At the end w = 0, so a held final state is
// framed on its own. Deterministic: it depends on the motion only.
class FollowFraming {
 public:
  FollowFraming() = default;
  FollowFraming(const core::Motion& motion, double window = 1.0, double perSecond = 8);
  bool empty() const { return !motion_; }
  // The instants whose states are kept in view at motion time `t` (clamped to the motion).
  std::vector<double> times(double t) const;
  // The union of their stateBounds.
  Eigen::AlignedBox3d box(double t) const;
  // The scene of their states (motionScene with `view`, without grid or axes), for
  // fitting a camera.
  Scene scene(double t, const struct MotionStage& stage, const ViewOptions& view) const;
  // The camera of framing=follow: `direction` fitted to scene(t, stage, view), from the
  // bounding balls of each instant's state (kept for the instants of the grid, which
  // the windows of many frames share), without building the scene.
  Camera followCamera(double t, const struct MotionStage& stage, const ViewOptions& view, const Camera& direction,
                      double aspect) const;
  // The camera of framing=work at motion time `t`: `direction` (its azimuth, elevation,
  // projection and field of view) fitted to where the work is (workFocus) at each instant
  // of the grid (perSecond a second) within 1.5 s either side of t. Each fit comes no
  // closer than 0.6 of the distance that shows the work so far (workPoints of that
  // instant), nor than 0.25 of the distance that shows the whole work (stage.work), and
  // is aimed no further from the centre of the work so far than its zoom allows (at
  // s = 1 − distance / the distance that shows all of it, within s times its half size on
  // each axis, so that it does not look past its edge). The fits are averaged with weights
  // falling linearly from 1 at t to 0 at the window's edges. The part being tied stays
  // large while the free straight string runs out of the picture, and the camera glides:
  // the weights are continuous in t, so a finger that grips, or a post that appears,
  // moves the camera over a second or more, never at once. Last, the camera moves back
  // (never closer) until what the work shows (workInView) at the grid instants within
  // one step of t is inside the picture, and in part that of instants further off (the
  // distance it needs times a weight falling linearly to 0 at the window's edges), so
  // that a string rising high over the work, or a finger gripping there, is never cut off
  // and the camera still glides. That fit's distance is then raised to a slope-limited
  // envelope of the fits around it (3 s either side, changing by at most 0.6 of itself a
  // second, about 2 % a frame at 30 fps): the camera backs off ahead of a link swinging
  // wide rather than racing it, and never comes closer than the fit of the instant.
  // What it computes of an instant is kept (for the instants of the grid, which the
  // windows of many frames share), so a frame computes only the instants new to it.
  Camera workCamera(double t, const struct MotionStage& stage, const Camera& direction, double aspect,
                    double margin = 1.04) const;
  // Forgets the instants kept (the benchmark's way to time a framing that keeps none).
  void forget() const;

 private:
  // What the framings need of one instant, computed once: pure functions of the motion,
  // the stage and the instant, so keeping them changes no camera.
  struct Instant {
    std::optional<std::vector<BoundingBall>> balls[2];  // scene balls without and with fingers
    std::optional<std::vector<Eigen::Vector3d>> focus;  // workFocus
    std::optional<Eigen::AlignedBox3d> sofar;           // the box of workPoints
    std::optional<std::vector<Eigen::Vector3d>> inView;  // workInView
    // workFit of the instant, for the direction, aspect and margin it was fitted with.
    struct Fit {
      Camera direction;
      double aspect = 1, margin = 1;
      Camera camera;
    };
    std::optional<Fit> fit;
  };
  struct Memo {
    std::mutex mutex;
    std::map<double, Instant> instants;
  };
  // workCamera's fit of instant t alone, before its zoom is limited (the memo's lock held).
  Camera workFit(double t, const struct MotionStage& stage, const Camera& direction, double aspect,
                 double margin) const;
  // The entry of instant u (the memo is bounded: it is cleared when it grows large).
  Instant& instant(double u) const;
  std::shared_ptr<const core::Motion> motion_;
  double window_ = 1, step_ = 1;
  std::shared_ptr<Memo> memo_ = std::make_shared<Memo>();
};

// A scene whose bounds are `box` (a rope of radius `r` along its edges), for fitting a
// camera to the box.
Scene boxScene(const Eigen::AlignedBox3d& box, double r);
// A scene whose bounding balls are `points` grown by `r`, for fitting a camera to them.
Scene pointsScene(std::vector<Eigen::Vector3d> points, double r);

// What stays fixed over a whole motion: the region shown and its rope radius.
struct MotionStage {
  // The knotted string (the final one; untangling: the first), every finger and fixture,
  // and the parts of the string that come near them; the long straight string of the
  // start (untangling: of the end) runs out of the picture.
  Eigen::AlignedBox3d bounds;
  // The lowest point the motion reaches (the string, finger centres, fixture axes), all
  // of it, also what runs out of the picture: the ground grid lies 3 rope radii under it,
  // as under the bounds, so nothing passes through the ground.
  double floorZ = 0;
  double ropeRadius = 0.05;    // the motion's own (certified) rope radius
  // Where the tying happens: the knotted string and the posts, grown by an eighth of
  // their size and four rope radii on each side (what framing=work keeps in view).
  Eigen::AlignedBox3d work;
  FollowFraming follow;        // the framings framing=follow and framing=work
};

// What a state shows of the work (framing=work): the string clipped to stage.work (the
// held links and the link moving in, not the free straight string), the fingers holding
// it there with room for their markers above them, and the fixtures, as pairs of points
// (the ends of a piece of string, a finger and its marker's top, a fixture's ends).
std::vector<Eigen::Vector3d> workPoints(const core::MotionState& state, const MotionStage& stage);

// What framing=work keeps inside the picture of `state`: workPoints with the fixtures
// clipped to stage.work too (a rod reaching past the knot may leave the picture, the
// string over the work and the fingers holding it may not).
std::vector<Eigen::Vector3d> workInView(const core::MotionState& state, const MotionStage& stage);

// Where the work is at motion time `u` (framing=work): what moves around then (the
// string where it changes shape within 0.3 s either side, by more than a rope radius, and
// the fingers that move or grip or let go), as the corners of their box; workPoints when
// nothing moves.
std::vector<Eigen::Vector3d> workFocus(const core::Motion& motion, double u, const MotionStage& stage);

// The stage of `motion`, from `samples` evenly spaced instants plus every phase boundary.
MotionStage motionStage(const core::Motion& motion, int samples = 96);


// The scene of `state`: the rope at the motion's true radius (the radius its certificate
// used), fingers as `view.fingerShape` (holding: tip on the rope; released: lifted three
// radii, grey), fixtures, and the grid under the stage (below MotionStage::floorZ). `view.ropeGradient`, `fingers`,
// `grid` and `axes` apply; no height scale is applied (the motion's geometry is shown as
// it was certified).
Scene motionScene(const core::MotionState& state, const MotionStage& stage, const ViewOptions& view);

// A scene whose bounds are the stage's (with the grid), for fitting one camera to every
// frame of the motion.
Scene motionBoundsScene(const core::Motion& motion, const MotionStage& stage, const ViewOptions& view);

}  // namespace knot::render
