#pragma once
// The executing target: keeps the knot, its diagram and lift and the scene settings,
// and renders, exports, prints and checks golden frames as the script says.

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "app/animate_command.hpp"
#include "app/commands.hpp"
#include "app/script_target.hpp"
#include "core/catalog.hpp"
#include "core/diagram.hpp"

namespace knot::app {

// When `expect golden` may write golden files (docs/cli.md). CI uses None.
enum class UpdateGoldens { None, Missing, All };

// Where outputs go and how goldens are treated.
struct InterpreterOptions {
  std::string outDir = ".";       // relative output paths resolve here
  std::string goldenDir;          // relative golden paths resolve here; "" = the script's folder
  UpdateGoldens update = UpdateGoldens::None;
  std::ostream* out = nullptr;    // print and progress lines; nullptr = std::cout
};

class RenderBackend;

// Runs commands for real. Layouts and lifts are computed when the knot or the method
// changes, so an error points at the command that caused it.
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
  // Renders the current scene to `path` (the REPL preview); throws ScriptError.
  void renderTo(const std::string& path, const SourceLoc& loc);
  // Every file written so far, in order.
  const std::vector<std::string>& written() const { return written_; }

 private:
  std::ostream& out() const;
  std::string outputPath(const std::string& path) const;
  std::string goldenPath(const std::string& path, const SourceLoc& loc) const;
  void needKnot(const ParamDict& p) const;
  void recompute(const SourceLoc& loc);
  std::string query(const std::string& name, const SourceLoc& loc);

  InterpreterOptions opt_;
  std::optional<core::ResolvedKnot> knot_;
  LayoutArgs layout_;
  LiftArgs lift_;
  SceneSettings settings_;
  std::vector<std::string> written_;
  std::vector<CamkeyArgs> camkeys_;        // gathered by camkey for the next animate
  std::vector<core::Keyframe> keyframes_;  // gathered by keyframe for the next animate
};

}  // namespace knot::app
