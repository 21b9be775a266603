// `check` equals `run` minus the drawing: over a seeded corpus of mutated scripts, every
// error `run` raises from the script alone, `check` raises first, at the same place with
// the same words; and a script `run` accepts, `check` accepts. Drawing uses the recording
// back end, so no GL context is needed.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "app/lang/check_target.hpp"
#include "app/lang/evaluator.hpp"
#include "app/lang/interpreter.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

std::vector<std::string> seedScripts() {
  std::vector<std::string> out;
  for (const char* name : {"language.kb", "overhand_views.kb", "figure_eight_style.kb", "double_coin_construction.kb"}) {
    std::string text = test::readFile(std::string(KNOT_SOURCE_DIR) + "/tests/scripts/" + name);
    // Includes are resolved against the script's folder; the corpus runs from text.
    std::string kept;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("include", 0) != 0) kept += line + "\n";
    out.push_back("size 160x120\n" + kept);
  }
  out.push_back(
      "knot double-coin-paper\nlayout aligned sequence=1\nshow dragline\nprint aligned segments\n"
      "style rope=#2a6fdb radius=0.04 label_size=14\ncamera orbit=20 elevation=50\nsize 120x90\nrender \"a.png\"\n"
      "export svg \"a.svg\"\nexpect segments=15\n");
  out.push_back("knot overhand\nlift smooth samples=6\nview both\nmsaa 2\nsize 200x100\nrender \"b.png\"\nprint lift\n");
  return out;
}

// One random edit of a script.
std::string mutate(const std::string& script, std::mt19937& rng) {
  std::vector<std::string> lines;
  std::istringstream in(script);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  if (lines.empty()) return script;
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  static const std::vector<std::string> words = {
      "knot", "layout", "lift", "view", "show", "hide", "camera", "style", "size", "msaa", "render", "export",
      "print", "expect", "aligned", "paper", "balanced", "smooth", "sequence=2", "cut=99", "-3", "1e9", "0",
      "\"x.png\"", "\"y.svg\"", "dragline", "orbit=", "{", "}", "(", "$k", "gauss", "\"1+ 2- 1- 2+\"", "8192x8192",
      "msaa 16", "label_size=1000", "step=interior", "rerouting=loose", "top", "radius=-1", "#12"};
  std::string& line = lines[pick(lines.size())];
  switch (pick(6)) {
    case 0: lines.erase(lines.begin() + static_cast<long>(pick(lines.size()))); break;  // drop a line
    case 1: lines.insert(lines.begin() + static_cast<long>(pick(lines.size())), lines[pick(lines.size())]); break;
    case 2: std::swap(lines[pick(lines.size())], lines[pick(lines.size())]); break;
    case 3: line += " " + words[pick(words.size())]; break;  // a word too many
    case 4: {  // a word replaced
      std::vector<std::size_t> spaces;
      for (std::size_t i = 0; i < line.size(); ++i)
        if (line[i] == ' ') spaces.push_back(i);
      if (spaces.empty()) {
        line = words[pick(words.size())];
      } else {
        const std::size_t at = spaces[pick(spaces.size())] + 1;
        const std::size_t end = line.find(' ', at);
        line.replace(at, end == std::string::npos ? std::string::npos : end - at, words[pick(words.size())]);
      }
      break;
    }
    default: lines.insert(lines.begin() + static_cast<long>(pick(lines.size())), words[pick(words.size())]); break;
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

struct Outcome {
  int exitCode = 0;
  std::vector<Diagnostic> errors;  // script and runtime errors, in order
};

Outcome runIt(const std::string& script, const std::string& outDir) {
  InterpreterOptions o;
  o.outDir = outDir;
  o.goldenDir = std::string(KNOT_SOURCE_DIR) + "/tests/golden";
  std::ostringstream sink;
  o.out = &sink;
  auto recorder = std::make_shared<render::FrameRecorder>();
  o.renderer = [recorder]() -> core::Result<std::unique_ptr<render::Renderer>> {
    return render::Renderer::recording(recorder);
  };
  Interpreter target(o);
  Evaluator ev(target);
  ev.runSource(makeSource("m.kb", script, "."));
  Outcome r;
  r.exitCode = ev.exitCode();
  for (const Diagnostic& d : ev.diagnostics())
    if (d.kind != DiagnosticKind::Mismatch) r.errors.push_back(d);
  return r;
}

Outcome checkIt(const std::string& script) {
  CheckTarget target;
  EvalOptions eo;
  eo.keepGoing = true;
  Evaluator ev(target, eo);
  ev.runSource(makeSource("m.kb", script, "."));
  Outcome r;
  r.exitCode = ev.exitCode();
  r.errors = ev.diagnostics();
  return r;
}

// Errors of a run that need the geometry, which check does not compute.
bool needsGeometry(const Diagnostic& d) {
  return d.kind == DiagnosticKind::Runtime || d.message.rfind("paper layout:", 0) == 0;
}

TEST(CheckRunParity, MutatedScriptsRaiseTheSameErrorsInCheckAndRun) {
  const std::string out = test::tempDir("parity");
  std::mt19937 rng(20261223);
  const auto seeds = seedScripts();
  int scripts = 0, failing = 0, compared = 0;
  for (int i = 0; i < 400; ++i) {
    std::string script = seeds[static_cast<std::size_t>(i) % seeds.size()];
    const int edits = 1 + i % 3;
    for (int e = 0; e < edits; ++e) script = mutate(script, rng);
    ++scripts;
    const Outcome run = runIt(script, out);
    const Outcome check = checkIt(script);
    if (run.errors.empty()) {
      EXPECT_TRUE(check.errors.empty()) << "check rejects what run accepts:\n"
                                        << script << "\ncheck: " << formatDiagnostic(check.errors.front());
      continue;
    }
    ++failing;
    const Diagnostic& first = run.errors.front();
    if (needsGeometry(first)) continue;
    ++compared;
    ASSERT_FALSE(check.errors.empty()) << "check accepts what run rejects:\n" << script << "\nrun: " << formatDiagnostic(first);
    EXPECT_EQ(formatDiagnostic(check.errors.front()), formatDiagnostic(first)) << script;
  }
  std::cout << "[ info ] " << scripts << " mutated scripts, " << failing << " rejected by run, " << compared
            << " compared with check\n";
  EXPECT_GT(compared, 200);
}

}  // namespace
}  // namespace knot::app
