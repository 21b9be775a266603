// knotbench test: run a suite of .kb scripts as golden-frame tests, in parallel, with
// JUnit and HTML reports and shards for CI matrices; --merge-reports combines the shards.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "app/cli/cli.hpp"
#include "app/cli/script_cli.hpp"
#include "app/testing/html_report.hpp"
#include "app/testing/junit.hpp"
#include "app/testing/runner.hpp"
#include "app/testing/subprocess.hpp"
#include "app/testing/suite.hpp"

namespace knot::app {

namespace fs = std::filesystem;

namespace {

// Where the reports go.
struct ReportOutputs {
  std::optional<std::string> junit;
  std::optional<std::string> html;
};

// Prints one line per failure, the goldens written and the summary; writes the reports.
// Returns the run's exit code.
int finish(const std::vector<ScriptResult>& scripts, const ReportOutputs& out, const ShardInfo& shard,
           const ReportContext& context) {
  for (const std::string& line : failureLines(scripts)) std::cout << line << '\n';
  for (const ScriptResult& s : scripts)
    for (const CheckResult& c : s.checks)
      if (!c.written.empty()) std::cout << "WROTE " << c.written << " (" << c.location << ")\n";
  if (out.junit)
    if (auto w = writeJUnit(*out.junit, scripts, shard); !w) return reportError(w.error());
  if (out.html) {
    if (auto w = writeHtmlReport(*out.html, scripts, context); !w) return reportError(w.error());
    std::cout << "HTML report: " << *out.html << '\n';
  }
  std::cout << summaryLine(totals(scripts)) << '\n';
  return runExitCode(scripts);
}

// The report files among `paths`: files as given, and the .xml files of folders, sorted.
core::Result<std::vector<std::string>> reportFiles(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (!fs::is_directory(p, ec)) {
      files.push_back(p);
      continue;
    }
    std::vector<std::string> here;
    for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".xml") here.push_back(it->path().string());
    if (here.empty()) return core::Error::input("no .xml reports in '" + p + "'");
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

int mergeReports(const std::vector<std::string>& paths, const ReportOutputs& out) {
  if (paths.empty())
    return reportUsage("--merge-reports takes the JUnit reports to merge (files or folders)");
  auto files = reportFiles(paths);
  if (!files) return reportError(files.error());
  std::vector<ScriptResult> scripts;
  std::map<std::string, std::string> from;  // script -> the report it came from
  std::set<int> shardCounts, shardsSeen;
  std::set<std::size_t> suiteSizes;
  for (const std::string& f : *files) {
    auto report = readJUnit(f);
    if (!report) return reportError(report.error());
    for (ReportedScript& r : *report) {
      auto [at, fresh] = from.emplace(r.result.script, f);
      if (!fresh)
        return reportUsage("script '" + r.result.script + "' is in both '" + at->second + "' and '" + f +
                           "'; each shard's report must be merged once");
      if (r.shard.sharded()) {
        shardCounts.insert(r.shard.count);
        shardsSeen.insert(r.shard.index);
        suiteSizes.insert(r.shard.suiteScripts);
      }
      scripts.push_back(std::move(r.result));
    }
  }
  if (shardCounts.size() > 1 || suiteSizes.size() > 1)
    return reportUsage("the reports come from different shardings (shard counts or suite sizes differ)");
  if (shardCounts.size() == 1 && scripts.size() < *suiteSizes.begin()) {
    std::string missing;
    for (int i = 1; i <= *shardCounts.begin(); ++i)
      if (!shardsSeen.count(i))
        missing +=
            (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(*shardCounts.begin());
    return reportUsage("the reports hold " + std::to_string(scripts.size()) + " of the suite's " +
                       std::to_string(*suiteSizes.begin()) + " scripts; missing: shard " + missing);
  }
  sortScripts(scripts);
  ReportContext context;
  context.origin =
      "merged from " + std::to_string(files->size()) + (files->size() == 1 ? " report" : " reports");
  context.command = "knotbench test --merge-reports";
  for (const std::string& p : paths) context.command += " " + shellWord(p);
  return finish(scripts, out, {}, context);
}

// Seconds by script path, from the testsuites of a JUnit report.
std::map<std::string, double> readDurations(const std::string& path) {
  std::map<std::string, double> d;
  auto report = readJUnit(path);
  if (!report) {
    std::cerr << "note: " << report.error().message << "; shards are balanced by script count\n";
    return d;
  }
  for (const ReportedScript& r : *report) d[r.result.script] = r.result.seconds;
  return d;
}

int jobsOption(ArgList& args, int& jobs) {
  jobs = static_cast<int>(std::thread::hardware_concurrency());
  if (jobs < 1) jobs = 1;
  std::optional<std::string> j = args.value("-j");
  if (!j) j = args.value("--jobs");
  if (!j) return 0;
  char* end = nullptr;
  const long v = std::strtol(j->c_str(), &end, 10);
  if (j->empty() || *end || v < 1 || v > 1024)
    return reportUsage("-j takes a number of scripts to run at a time, 1 to 1024 (got '" + *j + "')");
  jobs = static_cast<int>(v);
  return 0;
}

}  // namespace

int cmdTest(ArgList& args) {
  ReportOutputs out;
  out.junit = args.value("--junit");
  out.html = args.value("--report");
  if (args.flag("--merge-reports")) {
    auto paths = args.positionals();
    if (!args.error().empty())
      return reportUsage(args.error() +
                         " (--merge-reports takes only REPORT files or folders, --junit and --report)");
    return mergeReports(paths, out);
  }
  RunnerOptions opt;
  if (int rc = jobsOption(args, opt.jobs)) return rc;
  if (int rc = readUpdatePolicy(args, opt.update)) return rc;
  const std::optional<std::string> configArg = args.value("--config");
  const std::optional<std::string> goldenArg = args.value("--golden-dir");
  const std::optional<std::string> outArg = args.value("--out");
  const std::optional<std::string> shardArg = args.value("--shard");
  const std::optional<std::string> durationsArg = args.value("--durations");
  opt.sets = args.values("--set");
  for (const std::string& s : opt.sets) {
    std::string name, error;
    Value v;
    if (!parseSetOption(s, name, v, error)) return reportUsage(error);
  }
  const std::vector<std::string> given = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error() + " (see 'knotbench test --help')");

  SuiteConfig config;
  const std::optional<std::string> configPath = configArg ? configArg : findSuiteConfig(".");
  if (configPath) {
    auto c = readSuiteConfig(*configPath);
    if (!c) return reportError(c.error());
    config = *c;
  }
  const fs::path root = configPath ? fs::path(*configPath).parent_path() : fs::path();
  std::vector<std::string> paths = given;
  if (paths.empty()) paths = config.scripts;
  if (paths.empty()) paths = {(root / "tests/scripts").lexically_normal().string()};
  auto scripts = discoverScripts(paths, given.empty() ? config.exclude : std::vector<std::string>{});
  if (!scripts) return reportError(scripts.error());

  opt.executable = selfExecutable();
  opt.goldenDir = goldenArg ? goldenArg : config.goldenDir;
  opt.outDir = outArg          ? *outArg
               : config.outDir ? *config.outDir
                               : (root / "test-results").lexically_normal().string();

  std::map<std::string, double> durations;
  if (const auto d = durationsArg ? durationsArg : config.durations) durations = readDurations(*d);
  ShardInfo shardInfo;
  std::vector<SuiteScript> selected = *scripts;
  if (shardArg) {
    const auto shard = parseShard(*shardArg);
    if (!shard) return reportUsage("--shard takes i/n with 1 <= i <= n (got '" + *shardArg + "')");
    selected.clear();
    for (std::size_t i : shardScripts(*scripts, *shard, durations)) selected.push_back((*scripts)[i]);
    shardInfo = {shard->index, shard->count, scripts->size()};
  }

  auto results = runScripts(selected, opt, durations);
  if (!results) return reportError(results.error());

  // The options that run a script the same way: with its path, the command that accepts
  // its goldens.
  std::string options;
  if (configArg) options += " --config " + shellWord(*configArg);
  if (goldenArg) options += " --golden-dir " + shellWord(*goldenArg);
  if (outArg) options += " --out " + shellWord(*outArg);
  for (const std::string& s : opt.sets) options += " --set " + shellWord(s);
  for (ScriptResult& r : *results) setUpdateCommands(r, "knotbench test " + shellWord(r.script) + options);
  ReportContext context;
  context.command = "knotbench test";
  for (const std::string& p : given) context.command += " " + shellWord(p);
  context.command += options;
  if (shardArg) {
    context.command += " --shard " + *shardArg;
    context.origin = "shard " + *shardArg + ": " + std::to_string(selected.size()) + " of the suite's " +
                     std::to_string(scripts->size()) + " scripts";
  }
  return finish(*results, out, shardInfo, context);
}

}  // namespace knot::app
