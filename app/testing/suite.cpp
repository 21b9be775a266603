#include "app/testing/suite.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>

#include "app/lang/source.hpp"

namespace knot::app {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  const std::size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// `p` (absolute or relative to `base`) as a path relative to the current folder.
std::string fromCwd(const fs::path& base, const std::string& p) {
  const fs::path abs = (base / p).lexically_normal();
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (ec) return abs.string();
  const fs::path rel = abs.lexically_proximate(cwd);
  return rel.empty() ? "." : rel.string();
}

// The canonical form of a path that may not exist, for comparing paths.
fs::path comparable(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? fs::absolute(p).lexically_normal() : c;
}

// Whether `p` is `dir` or lies under it (both canonical).
bool within(const fs::path& p, const fs::path& dir) {
  auto d = dir.begin(), q = p.begin();
  for (; d != dir.end(); ++d, ++q) {
    if (d->empty()) continue;  // a trailing separator
    if (q == p.end() || *q != *d) return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> findSuiteConfig(const std::string& dir) {
  std::error_code ec;
  fs::path d = fs::absolute(dir, ec);
  if (ec) return std::nullopt;
  d = d.lexically_normal();
  for (;;) {
    const fs::path f = d / kSuiteConfigName;
    if (fs::is_regular_file(f, ec)) return fromCwd(fs::path(), f.string());
    if (!d.has_parent_path() || d.parent_path() == d) return std::nullopt;
    d = d.parent_path();
  }
}

core::Result<SuiteConfig> readSuiteConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) return core::Error::input("cannot read the suite config '" + path + "'");
  SuiteConfig c;
  c.path = path;
  const fs::path base = fs::absolute(path).parent_path();
  static const std::vector<std::string> keys = {"scripts", "exclude", "golden-dir", "out", "durations"};
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = path + ":" + std::to_string(n) + ": ";
    const std::size_t hash = line.find('#');
    const std::string text = trim(hash == std::string::npos ? line : line.substr(0, hash));
    if (text.empty()) continue;
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos)
      return core::Error::input(
          where + "expected 'key = value' (keys: scripts, exclude, golden-dir, out, durations)");
    const std::string key = trim(text.substr(0, eq));
    std::string value = trim(text.substr(eq + 1));
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
      value = value.substr(1, value.size() - 2);
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      return core::Error::input(where + "unknown key '" + key + "'" + didYouMean(key, keys));
    if (value.empty()) return core::Error::input(where + "'" + key + "' needs a value");
    const std::string p = fromCwd(base, value);
    if (key == "scripts")
      c.scripts.push_back(p);
    else if (key == "exclude")
      c.exclude.push_back(p);
    else if (key == "golden-dir")
      c.goldenDir = p;
    else if (key == "out")
      c.outDir = p;
    else
      c.durations = p;
  }
  return c;
}

core::Result<std::vector<SuiteScript>> discoverScripts(const std::vector<std::string>& paths,
                                                       const std::vector<std::string>& exclude) {
  std::vector<fs::path> excluded;
  for (const std::string& e : exclude) excluded.push_back(comparable(e));
  auto isExcluded = [&](const fs::path& p) {
    const fs::path c = comparable(p);
    return std::any_of(excluded.begin(), excluded.end(), [&](const fs::path& e) { return within(c, e); });
  };
  std::vector<SuiteScript> found;
  std::set<fs::path> seen;
  auto add = [&](const fs::path& file, const fs::path& outName) {
    if (!seen.insert(comparable(file)).second) return;
    found.push_back(
        {file.lexically_normal().string(), outName.lexically_normal().replace_extension().string()});
  };
  for (const std::string& given : paths) {
    std::error_code ec;
    const fs::path p(given);
    if (fs::is_regular_file(p, ec)) {
      if (p.extension() != ".kb") return core::Error::input("'" + given + "' is not a .kb script");
      add(p, p.filename());
      continue;
    }
    if (!fs::is_directory(p, ec)) return core::Error::input("no such script or folder: '" + given + "'");
    std::vector<fs::path> files;
    fs::recursive_directory_iterator it(p, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      if (isExcluded(it->path())) {
        if (it->is_directory(ec)) it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file(ec) && it->path().extension() == ".kb") files.push_back(it->path());
    }
    if (ec) return core::Error::input("cannot search '" + given + "': " + ec.message());
    if (files.empty()) return core::Error::input("no .kb scripts under '" + given + "'");
    for (const fs::path& f : files) add(f, f.lexically_relative(p));
  }
  std::sort(found.begin(), found.end(),
            [](const SuiteScript& a, const SuiteScript& b) { return a.path < b.path; });
  std::map<std::string, std::string> byOut;
  for (const SuiteScript& s : found) {
    auto [at, fresh] = byOut.emplace(s.outName, s.path);
    if (!fresh)
      return core::Error::input("scripts '" + at->second + "' and '" + s.path +
                                "' would share the output folder '" + s.outName +
                                "'; run them in separate runs or with separate --out folders");
  }
  return found;
}

std::optional<Shard> parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  auto number = [](const std::string& s) -> std::optional<int> {
    if (s.empty() || s.size() > 6 ||
        !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    return std::stoi(s);
  };
  const auto i = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (!i || !n || *n < 1 || *i < 1 || *i > *n) return std::nullopt;
  return Shard{*i, *n};
}

std::vector<std::size_t> shardScripts(const std::vector<SuiteScript>& scripts, const Shard& shard,
                                      const std::map<std::string, double>& durations) {
  const std::size_t n = scripts.size(), k = static_cast<std::size_t>(shard.count);
  const std::size_t me = static_cast<std::size_t>(shard.index - 1);
  std::vector<std::size_t> mine;
  double known = 0;
  std::size_t knownCount = 0;
  for (const SuiteScript& s : scripts) {
    auto it = durations.find(s.path);
    if (it != durations.end()) known += it->second, ++knownCount;
  }
  if (knownCount == 0) {
    for (std::size_t i = me * n / k; i < (me + 1) * n / k; ++i) mine.push_back(i);
    return mine;
  }
  const double mean = known / static_cast<double>(knownCount);
  std::vector<double> cost(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto it = durations.find(scripts[i].path);
    cost[i] = it != durations.end() ? it->second : mean;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  std::vector<double> load(k, 0.0);
  for (std::size_t i : order) {
    const std::size_t to =
        static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[to] += cost[i];
    if (to == me) mine.push_back(i);
  }
  std::sort(mine.begin(), mine.end());
  return mine;
}

}  // namespace knot::app
