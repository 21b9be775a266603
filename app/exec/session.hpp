#pragma once
// The executor both front ends share. A Session holds what a script accumulates (the
// knot, layout, lift and scene spec) and runs the commands: it builds through the core
// pipeline, draws through render's scene spec and writes every output atomically, with
// parent folders created. `knotbench render KNOT -o x.png` and the script
// `knot KNOT` / `render "x.png"` make the same calls. Errors are core::Error values whose
// ErrorSubject says which setting they are about; each front end locates them its way.

#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/exec/animation.hpp"
#include "app/exec/args.hpp"
#include "app/exec/golden.hpp"
#include "app/exec/tying.hpp"
#include "core/base/result.hpp"
#include "core/pipeline/pipeline.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/scene_spec.hpp"

namespace knot::app {

// Makes the renderer a session draws with (tests pass a recording one).
using RendererFactory = std::function<core::Result<std::unique_ptr<render::Renderer>>()>;

// The renderer of the environment's back end (KNOTBENCH_GL, docs/rendering.md).
core::Result<std::unique_ptr<render::Renderer>> environmentRenderer();

// Where a session writes.
struct SessionOptions {
  std::string outDir = ".";  // relative output paths resolve here
  RendererFactory renderer = environmentRenderer;
};

// A loaded knot table, shared by the knot specs that name it.
core::Result<std::shared_ptr<const core::KnotTable>> loadTable(const std::string& path,
                                                               const std::optional<std::string>& column);

// `args` with its table (if any) loaded into spec.table, and table/column cleared.
core::Result<KnotArgs> withTableLoaded(const KnotArgs& args);

// The knot of `args` (its table loaded), resolved; with `realizable`, also checked to have
// a diagram with both ends outside (Lemma 6).
core::Result<core::ResolvedKnot> resolveKnotArgs(const KnotArgs& args, bool realizable);

// A file a command wrote, and the line that tells the user.
struct Written {
  std::string path;
  std::string summary;  // "wrote x.png (1280x720, view lift, balanced layout, 3 crossings)"
};

// What a tying motion or animation reports besides its files.
struct MotionReport {
  core::MotionBuild built;
  std::string layoutNote;  // why the layout differs from the default one, if it does
  // A fixed-finger fold kept another layout than the default one for its fewer links
  // (the default layout was planned, so it may carry a thicker rope).
  bool fewerLinksKept = false;
};

class Session {
 public:
  explicit Session(SessionOptions options = {});
  ~Session();

  // The knot: resolved and checked for realizability now; layouts are computed when
  // first needed, so `knot X` then `layout paper` lays out once.
  core::Result<void> setKnot(const KnotArgs& args);
  bool hasKnot() const { return knot_.has_value(); }
  const core::ResolvedKnot& knot() const { return *knot_; }
  const KnotArgs& knotArgs() const { return knotArgs_; }

  void setLayout(const LayoutArgs& layout);
  const LayoutArgs& layout() const { return layout_; }
  void setLift(const core::LiftSpec& lift);
  const core::LiftSpec& lift() const { return lift_; }

  // What the next image shows; edited in place by view/show/hide/camera/style/size/msaa.
  render::SceneSpec& scene() { return scene_; }
  const render::SceneSpec& scene() const { return scene_; }

  // The pipeline's spec of the current knot, layout and lift.
  core::BuildSpec buildSpec() const;

  // What a command would fail on from the settings alone, before any work (the script
  // checker runs these; every command runs them first too):
  // a build (the knot, realizability, ALIGN's sequence, the lift: core::checkSpec);
  core::Result<void> checkBuild() const;
  // an image of the current size and samples (the limit of values.hpp);
  core::Result<void> checkImage() const;
  // a query (a knot, `layout aligned` for `aligned`);
  core::Result<void> checkQuery(Query q) const;
  // an animation (its outputs, its motion and parameters, the view, the image).
  core::Result<void> checkAnimate(const AnimateArgs& args) const;
  // The certified diagram and lifts, built on first use after a change.
  core::Result<const core::BuildResult*> build();

  // The renderer, created on first use.
  core::Result<render::Renderer*> renderer();
  // The image the next `render` writes; `liftCamera` replaces the lift camera.
  core::Result<render::Image> image(const render::Camera* liftCamera = nullptr);
  // The lift camera of the current spec, fitted to the scene.
  core::Result<render::Camera> liftCamera();

  // `path` resolved against the output folder.
  std::string outputPath(const std::string& path) const;
  // Renders to a PNG at outputPath(path).
  core::Result<Written> writeImage(const std::string& path);
  // Writes an SVG, mesh, analysis JSON or certified motion JSON.
  core::Result<Written> exportFile(const ExportArgs& args);

  // A value of `print`/`expect`, as text.
  core::Result<std::string> query(Query q);

  // Plans and certifies a tying motion for the current knot and layout.
  core::Result<MotionReport> planMotion(const core::MotionSpec& spec);
  // Writes a planned motion as JSON (docs/json.md).
  core::Result<Written> writeMotion(const std::string& path, const MotionReport& report);

  // The camera an animation starts from: the spec's direction and field of view, and its
  // distance (0: fitted).
  core::CameraPose startPose() const;
  // An animation ready to render: its motion planned and certified, its camera fitted, its
  // outputs resolved, and the frame source that draws it with this session's renderer.
  struct PreparedAnimation {
    AnimationJob job;
    FrameSource frames;                      // valid while the session lives
    FrameSourceMaker moreFrames;             // the same frames for another rendering thread
    std::vector<std::string> lines;          // printed before the files (the web-size note)
    std::shared_ptr<const TyingSetup> setup;  // a tying motion's
    std::optional<std::string> motionJson;   // where its certified motion goes
    // With a second rendering thread: its twin's screen without rasterizer threads of its
    // own, while this lives (render::TwinRasterizerThreads; keep it past runAnimation).
    std::shared_ptr<const render::TwinRasterizerThreads> twinThreads;
  };
  // Everything `animate` does before the first frame (tests/bench/animate_bench.cpp times
  // the parts apart).
  core::Result<PreparedAnimation> prepareAnimation(AnimateArgs args);
  // Renders an animation; returns the lines to print (the motion's certificate, one line
  // per file written). Progress goes to `progress`.
  core::Result<std::vector<std::string>> animate(AnimateArgs args, std::ostream& progress);

  // Compares the next image with a golden frame (docs/cli.md).
  core::Result<GoldenResult> checkGolden(GoldenRequest request);

  // Every file written so far, in order.
  const std::vector<std::string>& written() const { return written_; }

 private:
  core::Result<std::string> prepareOutput(const std::string& path) const;
  core::Result<std::string> analysisJson();

  SessionOptions options_;
  KnotArgs knotArgs_;
  std::optional<core::ResolvedKnot> knot_;
  LayoutArgs layout_;
  core::LiftSpec lift_;
  render::SceneSpec scene_;
  std::optional<core::BuildResult> built_;  // of the current knot, layout and lift
  std::unique_ptr<render::Renderer> renderer_;
  std::vector<std::string> written_;
};

}  // namespace knot::app
