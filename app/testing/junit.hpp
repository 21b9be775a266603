#pragma once
// JUnit XML reports of golden-frame tests (docs/cli.md, "JUnit reports"): one <testsuite>
// per script, one <testcase> per check, in the structure CI systems read (Jenkins,
// GitLab, GitHub annotations). What the HTML report needs travels with each test case
// as "key: value" lines of its <system-out> and [[ATTACHMENT|path]] lines for its
// images, so a report read back (knotbench test --merge-reports) holds what was written.

#include <string>
#include <vector>

#include "app/exec/test_results.hpp"
#include "core/base/result.hpp"

namespace knot::app {

// Which part of a suite a report covers: shard i of n, of a suite of `suiteScripts`
// scripts (0 and 0 for an unsharded run).
struct ShardInfo {
  int index = 0;
  int count = 0;
  std::size_t suiteScripts = 0;
  bool sharded() const { return count > 0; }
};

// A script's results as read back, with the shard that ran it.
struct ReportedScript {
  ScriptResult result;
  ShardInfo shard;
};

// The report as XML text. Scripts in the order given; text is escaped, and bytes that
// XML cannot hold (control characters, invalid UTF-8) are replaced.
std::string junitXml(const std::vector<ScriptResult>& scripts, const ShardInfo& shard = {});
// Writes junitXml atomically, creating the folder.
core::Result<void> writeJUnit(const std::string& path, const std::vector<ScriptResult>& scripts,
                              const ShardInfo& shard = {});
// Reads a JUnit report: knotbench's own in full; test cases of other tools by their
// <failure>, <error> and <skipped> elements. Error::input, naming the file and line, if it
// is not well-formed XML or not a JUnit report.
core::Result<std::vector<ReportedScript>> readJUnit(const std::string& path);

}  // namespace knot::app
