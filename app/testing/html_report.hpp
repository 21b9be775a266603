#pragma once
// The HTML report of golden-frame tests (knotbench test --report): one self-contained
// page (images embedded, no network, no files beside it) that shows each failure with its
// expected, actual and diff images, a slider and a blink toggle between expected and
// actual, the measured difference beside the tolerance, and the command that accepts the
// new image; script errors with their diagnostics; skipped and passing checks folded.

#include <string>
#include <vector>

#include "app/exec/test_results.hpp"
#include "core/base/result.hpp"

namespace knot::app {

// What the page says about where the results came from.
struct ReportContext {
  std::string command;  // the command that produced them, shown in the header
  std::string origin;   // e.g. "shard 1/2" or "merged from 2 reports"; "" for a plain run
};

// The page. Scripts and checks in the order given (sorted by path, checks as run); the
// images are read from their paths now and embedded, a missing one is said to be missing.
std::string htmlReport(const std::vector<ScriptResult>& scripts, const ReportContext& context);
// Writes htmlReport atomically, creating the folder.
core::Result<void> writeHtmlReport(const std::string& path, const std::vector<ScriptResult>& scripts,
                                   const ReportContext& context);

}  // namespace knot::app
