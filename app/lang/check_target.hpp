#pragma once
// The checking target: validates every command of a script (names, options, types,
// knot codes, order) without computing layouts or rendering (`knotbench check`).

#include <string>

#include "app/exec/test_results.hpp"
#include "app/lang/commands.hpp"
#include "core/motion/timeline.hpp"
#include "app/lang/script_target.hpp"

namespace knot::app {

// Decodes each command as the Interpreter would and tracks just enough state to catch
// commands that cannot run (a render before any knot). Writes nothing.
class CheckTarget : public ScriptTarget {
 public:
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

  // How many commands were checked.
  std::size_t commandCount() const { return commands_; }
  // Every `expect` a run would perform, in order: the test cases of the script (a run
  // that stops at an error skips the rest). Location and name only.
  const std::vector<CheckResult>& plannedChecks() const { return planned_; }

 private:
  void needKnot(const ParamDict& p) const;
  bool haveKnot_ = false;
  std::size_t commands_ = 0;
  std::vector<CheckResult> planned_;
  render::SceneSpec scene_;
  std::vector<core::CameraKey> cameraKeys_;  // gathered by camkey for the next animate
  std::vector<core::Keyframe> keyframes_;    // gathered by keyframe for the next animate
};

}  // namespace knot::app
