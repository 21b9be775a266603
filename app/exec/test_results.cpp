#include "app/exec/test_results.hpp"

#include <algorithm>
#include <cctype>

namespace knot::app {

const char* checkStatusName(CheckStatus s) {
  switch (s) {
    case CheckStatus::Passed:
      return "passed";
    case CheckStatus::Failed:
      return "failed";
    case CheckStatus::Error:
      return "error";
    case CheckStatus::Skipped:
      return "skipped";
  }
  return "?";
}

TestTotals totals(const std::vector<ScriptResult>& scripts) {
  TestTotals t;
  for (const ScriptResult& s : scripts) {
    for (const CheckResult& c : s.checks) {
      switch (c.status) {
        case CheckStatus::Passed:
          ++t.passed;
          break;
        case CheckStatus::Failed:
          ++t.failed;
          break;
        case CheckStatus::Error:
          ++t.errors;
          break;
        case CheckStatus::Skipped:
          ++t.skipped;
          break;
      }
      t.written += !c.written.empty();
    }
  }
  return t;
}

std::string summaryLine(const TestTotals& t) {
  std::string s = std::to_string(t.passed) + " passed, " + std::to_string(t.failed) + " failed";
  if (t.skipped) s += ", " + std::to_string(t.skipped) + " skipped";
  if (t.errors) s += ", " + std::to_string(t.errors) + (t.errors == 1 ? " error" : " errors");
  return s;
}

std::vector<std::string> failureLines(const std::vector<ScriptResult>& scripts) {
  std::vector<std::string> lines;
  for (const ScriptResult& s : scripts) {
    for (const CheckResult& c : s.checks) {
      if (c.status != CheckStatus::Failed && c.status != CheckStatus::Error) continue;
      const std::string where = c.location.empty() ? s.script : c.location;
      lines.push_back(std::string(c.status == CheckStatus::Failed ? "FAILED " : "ERROR ") + where + ": " +
                      c.message);
    }
  }
  return lines;
}

int runExitCode(const std::vector<ScriptResult>& scripts) {
  int code = 0;
  for (const ScriptResult& s : scripts) code = std::max(code, s.exitCode);
  return code;
}

void sortScripts(std::vector<ScriptResult>& scripts) {
  std::stable_sort(scripts.begin(), scripts.end(),
                   [](const ScriptResult& a, const ScriptResult& b) { return a.script < b.script; });
}

void appendSkipped(ScriptResult& script, const std::vector<CheckResult>& planned) {
  std::size_t ran = 0;
  const CheckResult* stop = nullptr;
  for (const CheckResult& c : script.checks) {
    if (c.kind != CheckKind::Script) ++ran;
    if (c.status == CheckStatus::Error) stop = &c;
  }
  if (!stop) return;
  const std::string why =
      "not run: the script stopped at " + (stop->location.empty() ? script.script : stop->location);
  std::vector<CheckResult> skipped;
  for (std::size_t i = ran; i < planned.size(); ++i) {
    CheckResult c = planned[i];
    c.status = CheckStatus::Skipped;
    c.message = why;
    skipped.push_back(c);
  }
  script.checks.insert(script.checks.end(), skipped.begin(), skipped.end());
}

void setUpdateCommands(ScriptResult& script, const std::string& prefix) {
  for (CheckResult& c : script.checks) {
    if (c.kind != CheckKind::Golden || c.status != CheckStatus::Failed) continue;
    c.update = prefix + (c.candidate.empty() ? " --update-goldens" : " --update-goldens=missing");
  }
}

std::string shellWord(const std::string& s) {
  const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) ||
           std::string("_./:=@%+-,").find(ch) != std::string::npos;
  });
  if (plain) return s;
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

}  // namespace knot::app
