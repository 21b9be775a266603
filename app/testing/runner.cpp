#include "app/testing/runner.hpp"

#include <stdlib.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <numeric>

#include "app/exec/interrupt.hpp"
#include "app/testing/junit.hpp"
#include "app/testing/subprocess.hpp"

namespace knot::app {

namespace fs = std::filesystem;

namespace {

// A private temporary folder for the runs' JUnit files, removed with everything in it.
class TempFolder {
 public:
  core::Result<void> create() {
    std::error_code ec;
    std::string tmpl = (fs::temp_directory_path(ec) / "knotbench-test-XXXXXX").string();
    if (ec || !::mkdtemp(tmpl.data()))
      return core::Error::runtime("cannot create a temporary folder for the reports");
    path_ = tmpl;
    return core::success();
  }
  ~TempFolder() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

const char* updateName(UpdateGoldens u) {
  switch (u) {
    case UpdateGoldens::None:
      return "none";
    case UpdateGoldens::Missing:
      return "missing";
    case UpdateGoldens::All:
      return "all";
  }
  return "none";
}

// The result of a run that left no report, or a report not about its script.
ScriptResult crashed(const SuiteScript& s, const ProcessResult& p, const std::string& why) {
  ScriptResult r;
  r.script = s.path;
  r.exitCode = 3;
  r.seconds = p.seconds;
  r.output = p.out;
  r.errors = p.err;
  CheckResult c;
  c.kind = CheckKind::Script;
  c.name = fs::path(s.path).filename().string();
  c.status = CheckStatus::Error;
  c.location = s.path;
  c.message = why;
  c.seconds = p.seconds;
  r.checks.push_back(c);
  return r;
}

}  // namespace

std::vector<std::string> runCommand(const SuiteScript& script, const RunnerOptions& o,
                                    const std::string& junitPath) {
  std::vector<std::string> argv = {
      o.executable, "run",    script.path, "--out", (fs::path(o.outDir) / script.outName).string(),
      "--junit",    junitPath, "--quiet"};  // each script's notes ("wrote FILE") would only repeat the report
  if (o.goldenDir) argv.insert(argv.end(), {"--golden-dir", *o.goldenDir});
  if (o.update != UpdateGoldens::None)
    argv.push_back(std::string("--update-goldens=") + updateName(o.update));
  for (const std::string& s : o.sets) argv.insert(argv.end(), {"--set", s});
  return argv;
}

core::Result<std::vector<ScriptResult>> runScripts(const std::vector<SuiteScript>& scripts,
                                                   const RunnerOptions& o,
                                                   const std::map<std::string, double>& durations) {
  TempFolder tmp;
  if (auto ok = tmp.create(); !ok) return ok.error();
  // Longest first, so that a long script does not start last and run alone.
  std::vector<std::size_t> order(scripts.size());
  std::iota(order.begin(), order.end(), 0);
  auto cost = [&](std::size_t i) {
    auto it = durations.find(scripts[i].path);
    return it == durations.end() ? 0.0 : it->second;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  std::vector<ProcessSpec> specs;
  std::vector<std::string> junits;
  for (std::size_t i : order) {
    junits.push_back(tmp.path() + "/" + std::to_string(i) + ".xml");
    specs.push_back({runCommand(scripts[i], o, junits.back())});
  }
  // Ctrl-C or SIGTERM: no further script starts, the running ones are ended, and the run
  // reports the interruption instead of partial results.
  InterruptGuard guard;
  const std::vector<ProcessResult> done = runProcesses(specs, o.jobs, {}, interruptRequested);
  if (interruptRequested())
    return core::Error::runtime("interrupted: the scripts were stopped, and no report was written");
  std::vector<ScriptResult> results;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const SuiteScript& s = scripts[order[k]];
    const ProcessResult& p = done[k];
    if (!p.startError.empty()) {
      results.push_back(crashed(s, p, p.startError));
      continue;
    }
    if (p.signal) {
      results.push_back(crashed(
          s, p,
          "its run was killed by signal " + std::to_string(p.signal) + " (" + strsignal(p.signal) + ")"));
      continue;
    }
    auto report = readJUnit(junits[k]);
    if (!report || report->size() != 1) {
      results.push_back(crashed(s, p,
                                "its run ended (exit " + std::to_string(p.exitCode) + ") without a report" +
                                    (report ? std::string() : ": " + report.error().message)));
      continue;
    }
    ScriptResult r = std::move((*report)[0].result);
    r.script = s.path;
    r.exitCode = p.exitCode;
    r.seconds = p.seconds;
    r.output = p.out;
    r.errors = p.err;
    results.push_back(std::move(r));
  }
  sortScripts(results);
  return results;
}

}  // namespace knot::app
