#pragma once
// A suite of golden-frame scripts: its config file (knotbench.conf at the suite's root),
// the scripts found under files and folders, and their deterministic partition into
// shards for CI matrices (docs/cli.md, "knotbench test").

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace knot::app {

// The file name of a suite's config.
inline constexpr const char* kSuiteConfigName = "knotbench.conf";

// A suite's defaults, read from its knotbench.conf. Paths are resolved against the
// file's folder and given relative to the current folder.
struct SuiteConfig {
  std::string path;                      // the config file
  std::vector<std::string> scripts;      // files and folders of scripts (`scripts = …`, repeatable)
  std::vector<std::string> exclude;      // files and folders not searched (`exclude = …`, repeatable)
  std::optional<std::string> goldenDir;  // `golden-dir = …`
  std::optional<std::string> outDir;     // `out = …`
  std::optional<std::string> durations;  // `durations = …`: a JUnit report to balance shards by
};

// The knotbench.conf of `dir` or of the nearest folder above it; nullopt if none.
std::optional<std::string> findSuiteConfig(const std::string& dir);
// Reads a config: `key = value` lines, `#` comments. Error::input at FILE:LINE for an
// unknown key (with a suggestion), a line without `=` or a missing value.
core::Result<SuiteConfig> readSuiteConfig(const std::string& path);

// A script of the suite: its path (as run and reported) and the folder under --out that
// its outputs go to, so that scripts running in parallel never share a file.
struct SuiteScript {
  std::string path;     // "tests/scripts/overhand_views.kb"
  std::string outName;  // "overhand_views": its path below the folder it was found in, less .kb
};

// Every .kb script of `paths`: a file is taken as it is, a folder is searched recursively
// (skipping the files and folders of `exclude`). Sorted by path, each once. Error::input
// for a path that does not exist, a folder without scripts, or two scripts that would
// share an output folder.
core::Result<std::vector<SuiteScript>> discoverScripts(const std::vector<std::string>& paths,
                                                       const std::vector<std::string>& exclude = {});

// Shard `index` of `count` (1 <= index <= count).
struct Shard {
  int index = 1;
  int count = 1;
};
// The shard of "i/n" (--shard); nullopt if malformed or out of range.
std::optional<Shard> parseShard(const std::string& text);

// The positions in `scripts` (sorted by path) of shard i/n's scripts, in that order. Every
// script lands in exactly one shard, and the same inputs give the same partition on every
// machine. Without durations the shards are contiguous runs of equal count (differing by at
// most one); with durations (seconds by script path, e.g. from an earlier JUnit report)
// they are balanced by time: longest first, each onto the least loaded shard (ties to the
// lower shard), a script without a recorded duration counting as the mean of those with one.
std::vector<std::size_t> shardScripts(const std::vector<SuiteScript>& scripts, const Shard& shard,
                                      const std::map<std::string, double>& durations = {});

}  // namespace knot::app
