#pragma once
// The executing target: keeps the knot, its certified diagram and lift and the scene
// settings, and renders, exports, prints and checks golden frames as the script says.

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/lang/animate_command.hpp"
#include "app/lang/commands.hpp"
#include "app/exec/golden.hpp"
#include "app/lang/script_target.hpp"
#include "core/weave/align.hpp"
#include "core/codes/catalog.hpp"
#include "core/diagram/diagram.hpp"
#include "core/diagram/layout_paper.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"
#include "render/views.hpp"

namespace knot::app {

// Where outputs go and how goldens are treated.
struct InterpreterOptions {
  std::string outDir = ".";       // relative output paths resolve here
  std::string goldenDir;          // relative golden paths resolve here; "" = the script's folder
  UpdateGoldens update = UpdateGoldens::None;
  std::ostream* out = nullptr;    // print and golden lines; nullptr = std::cout
};

// The knot being worked on, with everything computed from it. Replaced as a whole, so a
// failing command leaves the previous state intact.
struct KnotState {
  core::ResolvedKnot knot;
  core::Diagram diagram;  // certified
  core::Lift lift;        // certified, by the lift method
  core::Lift grasp;       // certified Theorem 11 lift: where the fingers are
  std::optional<core::PaperLayoutTrace> trace;  // the paper layout's steps (Figs. 3, 5, 6)
  std::optional<core::AlignedDiagram> aligned;  // layout aligned: ALIGN's result (Algorithm 5)
};

// Runs commands for real. The knot's code and realizability are checked when it is
// chosen; its layout and lift are computed when first needed (render, print, export,
// expect, animate), so that `knot X` then `layout paper` lays out once.
class Interpreter : public ScriptTarget {
 public:
  explicit Interpreter(InterpreterOptions options = {});
  ~Interpreter() override;

  void knot(ParamDict& p) override;
  void layout(ParamDict& p) override;
  void lift(ParamDict& p) override;
  void view(ParamDict& p) override;
  void show(ParamDict& p) override;
  void hide(ParamDict& p) override;
  void camera(ParamDict& p) override;
  void style(ParamDict& p) override;
  void size(ParamDict& p) override;
  void msaa(ParamDict& p) override;
  void render(ParamDict& p) override;
  void exportScene(ParamDict& p) override;
  void print(ParamDict& p) override;
  void expect(ParamDict& p) override;
  void animate(ParamDict& p) override;
  void camkey(ParamDict& p) override;
  void keyframe(ParamDict& p) override;

  // True once a knot is loaded (the REPL previews only then).
  bool hasKnot() const { return knot_.has_value(); }
  const SceneSettings& settings() const { return settings_; }
  // The current knot with its layout and lift, computed on first use after the knot or
  // a method changed. Requires hasKnot(); throws ScriptError at `loc` (with notes naming
  // where the knot and the methods were chosen) if the layout or the lift fails.
  const KnotState& state(const SourceLoc& loc);

  // Renders the current scene as the next `render` would; throws ScriptError at `loc`.
  render::Image renderImage(const SourceLoc& loc);
  // The same, with the lift camera replaced by `camera` (animation frames).
  render::Image renderImage(const SourceLoc& loc, const render::Camera& camera);
  // The lift camera the current settings give (fitted to the scene).
  render::Camera liftCamera(const SourceLoc& loc);
  // Renders the current scene to `path` (the REPL preview); throws ScriptError.
  void renderTo(const std::string& path, const SourceLoc& loc);
  // What renders run on; creates the renderer if needed. Throws ScriptError (exit 3).
  const render::RendererInfo& rendererInfo(const SourceLoc& loc);
  // Every file written so far, in order.
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::ostream& out() const;
  std::string outputPath(const std::string& path) const;
  std::string goldenPath(const std::string& path, const SourceLoc& loc) const;
  void needKnot(const ParamDict& p) const;
  // Lays out, lifts and certifies `knot` with the current methods; throws at `loc`.
  KnotState compute(const core::ResolvedKnot& knot, const SourceLoc& loc) const;
  render::Renderer& renderer(const SourceLoc& loc);
  render::ViewOptions viewOptions() const;
  render::Scene sceneFor(render::View view, const render::ViewOptions& o) const;
  render::Camera cameraFor(const render::Scene& scene, const render::ViewOptions& o, double aspect) const;
  render::Image renderView(render::View view, const SourceLoc& loc, const render::Camera* camera);
  void written(const std::string& path);
  std::string query(const std::string& name, const SourceLoc& loc);

  InterpreterOptions opt_;
  std::optional<core::ResolvedKnot> knot_;
  SourceLoc knotLoc_;
  std::optional<KnotState> state_;  // of knot_ with the current methods; reset when they change
  LayoutArgs layout_;
  LiftArgs lift_;
  SceneSettings settings_;
  std::unique_ptr<render::Renderer> renderer_;
  std::vector<std::string> written_;
  std::vector<CamkeyArgs> camkeys_;        // gathered by camkey for the next animate
  std::vector<core::Keyframe> keyframes_;  // gathered by keyframe for the next animate
};

}  // namespace knot::app
