#pragma once
// The executing target: decodes each command into the executor's typed arguments, runs
// it on a Session (app/exec/session.hpp) and reports the Session's errors at the script
// locations they are about.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "app/exec/golden.hpp"
#include "app/exec/session.hpp"
#include "app/exec/test_results.hpp"
#include "app/lang/animate_command.hpp"
#include "app/lang/commands.hpp"
#include "app/lang/script_target.hpp"

namespace knot::app {

// Where outputs go and how goldens are treated.
struct InterpreterOptions {
  std::string outDir = ".";       // relative output paths resolve here
  std::string goldenDir;          // relative golden paths resolve here; "" = the script's folder
  UpdateGoldens update = UpdateGoldens::None;
  std::ostream* out = nullptr;    // print and golden lines; nullptr = std::cout
  RendererFactory renderer = environmentRenderer;  // what images are drawn with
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
  void title(ParamDict& p) override;
  void msaa(ParamDict& p) override;
  void render(ParamDict& p) override;
  void exportScene(ParamDict& p) override;
  void print(ParamDict& p) override;
  void expect(ParamDict& p) override;
  void animate(ParamDict& p) override;
  void camkey(ParamDict& p) override;
  void keyframe(ParamDict& p) override;

  // True once a knot is loaded (the REPL previews only then).
  bool hasKnot() const { return session_.hasKnot(); }
  // What commands have set: the knot, layout, lift and scene spec.
  const Session& session() const { return session_; }
  // Renders the current scene to `path` (the REPL preview); throws ScriptError.
  void renderTo(const std::string& path, const SourceLoc& loc);
  // Every file written so far, in order.
  const std::vector<std::string>& written() const { return session_.written(); }

  // Every `expect` run so far, in order, as test cases (app/exec/test_results.hpp).
  const std::vector<CheckResult>& checks() const { return checks_; }
  // Tells the interpreter about a diagnostic the evaluator recorded: the full text of the
  // check that just failed, or, for an error outside any check, a test case of its own.
  void noteDiagnostic(const Diagnostic& d);
  // Whether a golden the update policy accepted is waiting for finishGoldens.
  bool hasPendingGoldens() const { return !pending_.empty(); }
  // Ends a run under --update-goldens: with `commit` (the script completed), writes the
  // goldens accepted so far; otherwise writes none of them and checks their images again
  // as if no update had been asked, leaving candidates and diffs. One line per golden.
  core::Result<std::vector<std::string>> finishGoldens(bool commit);

 private:
  std::ostream& out() const;
  std::string goldenPath(const std::string& path, const SourceLoc& loc) const;
  void needKnot(const ParamDict& p) const;
  // Throws `e` at the location it is about: the layout or lift command for an input
  // error about them, else `loc`, with notes naming where the knot and methods were chosen.
  [[noreturn]] void fail(const core::Error& e, const SourceLoc& loc) const;
  template <class T>
  T take(core::Result<T> r, const SourceLoc& loc) const {
    if (!r) fail(r.error(), loc);
    return std::move(r).value();
  }
  void take(core::Result<void> r, const SourceLoc& loc) const {
    if (!r) fail(r.error(), loc);
  }
  std::string query(Query q, const SourceLoc& loc);
  void expectGolden(const ExpectArgs& e, CheckResult& check);

  // A golden accepted by the update policy, written when the script completes.
  struct PendingGolden {
    GoldenWrite write;
    GoldenRequest request;  // to check again without updating if the script fails
    std::size_t check;      // index into checks_
  };

  InterpreterOptions opt_;
  Session session_;
  SourceLoc knotLoc_;
  SourceLoc layoutLoc_;  // where the layout was chosen (invalid: the default)
  SourceLoc liftLoc_;    // where the lift was chosen (invalid: the default)
  std::vector<CamkeyArgs> camkeys_;        // gathered by camkey for the next animate
  std::vector<core::Keyframe> keyframes_;  // gathered by keyframe for the next animate
  std::vector<CheckResult> checks_;
  std::optional<std::size_t> awaitingDiagnostic_;  // the check whose failure is being reported
  std::vector<PendingGolden> pending_;
};

}  // namespace knot::app
