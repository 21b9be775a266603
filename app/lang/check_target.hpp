#pragma once
// The checking target: validates every command of a script (names, options, types,
// knot codes, order, limits) without computing layouts or rendering (`knotbench check`).

#include <string>
#include <vector>

#include "app/exec/session.hpp"
#include "app/lang/animate_command.hpp"
#include "app/exec/test_results.hpp"
#include "app/lang/commands.hpp"
#include "app/lang/script_target.hpp"
#include "core/motion/timeline.hpp"

namespace knot::app {

// Decodes each command as the Interpreter does, into the same Session, and runs the
// Session's checks of what the command would fail on from the settings alone (the knot,
// ALIGN's sequence, the lift, the image limit, the animation's options): a check raises
// what a run raises from the script alone. Computes no layout, draws and writes nothing.
class CheckTarget : public ScriptTarget {
 public:
  CheckTarget();

  void knot(ParamDict& p) override;
  void layout(ParamDict& p) override;
  void lift(ParamDict& p) override;
  void view(ParamDict& p) override;
  void show(ParamDict& p) override;
  void hide(ParamDict& p) override;
  void camera(ParamDict& p) override;
  void style(ParamDict& p) override;
  void size(ParamDict& p) override;
  void title(ParamDict& p) override;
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
  // Throws a Session check's error at `loc`, located as a run locates it.
  void check(core::Result<void> r, const SourceLoc& loc) const;
  std::size_t commands_ = 0;
  std::vector<CheckResult> planned_;
  Session session_;
  SourceLoc knotLoc_, layoutLoc_, liftLoc_;
  std::vector<CamkeyArgs> camkeys_;        // gathered by camkey for the next animate
  std::vector<core::Keyframe> keyframes_;  // gathered by keyframe for the next animate
};

}  // namespace knot::app
