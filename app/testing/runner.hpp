#pragma once
// The test runner of `knotbench test`: each script runs in a `knotbench run` of its own
// (the executor of every script, with one renderer per process; docs/cli.md), several at
// a time, and its JUnit report is read back into the shared results.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/exec/golden.hpp"
#include "app/exec/test_results.hpp"
#include "app/testing/suite.hpp"

namespace knot::app {

// How the scripts run.
struct RunnerOptions {
  std::string executable;                // knotbench (selfExecutable())
  std::string outDir = "knotbench-out";  // each script writes in OUT/<its outName>/
  std::optional<std::string> goldenDir;  // "": each script's own folder
  UpdateGoldens update = UpdateGoldens::None;
  std::vector<std::string> sets;  // --set NAME=VALUE for every script
  int jobs = 1;                   // scripts at a time
};

// The `knotbench run` command line of one script.
std::vector<std::string> runCommand(const SuiteScript& script, const RunnerOptions& options,
                                    const std::string& junitPath);

// Runs the scripts, `jobs` at a time, the longest first when `durations` (seconds by
// path) know them; returns their results sorted by path, each with what its run printed.
// A run that ends without a report (a crash) is a script error naming how it ended.
// Error::runtime if interrupted (Ctrl-C, SIGTERM): the running scripts are ended.
core::Result<std::vector<ScriptResult>> runScripts(const std::vector<SuiteScript>& scripts,
                                                   const RunnerOptions& options,
                                                   const std::map<std::string, double>& durations = {});

}  // namespace knot::app
