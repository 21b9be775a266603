#pragma once
// A ScriptTarget for tests that records each command with every argument it got, and
// can be told to reject one command.

#include <string>
#include <vector>

#include "app/lang/evaluator.hpp"
#include "app/lang/script_target.hpp"

namespace knot::test {

class RecordingTarget : public app::ScriptTarget {
 public:
  // "name a b key=value", one line per command.
  std::vector<std::string> calls;
  // A command that throws a ScriptError of this kind (for error paths).
  std::string failOn;
  app::DiagnosticKind failKind = app::DiagnosticKind::Script;

  void knot(app::ParamDict& p) override { record(p); }
  void layout(app::ParamDict& p) override { record(p); }
  void lift(app::ParamDict& p) override { record(p); }
  void view(app::ParamDict& p) override { record(p); }
  void show(app::ParamDict& p) override { record(p); }
  void hide(app::ParamDict& p) override { record(p); }
  void camera(app::ParamDict& p) override { record(p); }
  void style(app::ParamDict& p) override { record(p); }
  void size(app::ParamDict& p) override { record(p); }
  void title(app::ParamDict& p) override { record(p); }
  void msaa(app::ParamDict& p) override { record(p); }
  void render(app::ParamDict& p) override { record(p); }
  void exportScene(app::ParamDict& p) override { record(p); }
  void print(app::ParamDict& p) override { record(p); }
  void expect(app::ParamDict& p) override { record(p); }
  void animate(app::ParamDict& p) override { record(p); }
  void camkey(app::ParamDict& p) override { record(p); }
  void keyframe(app::ParamDict& p) override { record(p); }

 private:
  void record(app::ParamDict& p) {
    std::string line = p.command();
    for (const app::Value& v : p.takeAllPositionals()) line += " " + show(v);
    for (const std::string& n : p.optionNames()) line += " " + n + "=" + show(*p.find(n));
    p.finish();
    if (p.command() == failOn) throw app::ScriptError(p.loc(), "rejected", failKind);
    calls.push_back(line);
  }
  static std::string show(const app::Value& v) {
    if (v.type == app::Value::Type::String) return "\"" + v.text + "\"";
    return v.toString();
  }
};

// Runs `text` as a script called "t.kb" and returns the diagnostics' first lines
// ("t.kb:1:2: error: …"), one per diagnostic.
inline std::vector<std::string> runText(app::Evaluator& ev, const std::string& text, const std::string& dir = ".") {
  ev.runSource(app::makeSource("t.kb", text, dir));
  std::vector<std::string> out;
  for (const app::Diagnostic& d : ev.diagnostics()) {
    std::string f = app::formatDiagnostic(d);
    out.push_back(f.substr(0, f.find('\n')));
  }
  return out;
}

}  // namespace knot::test
