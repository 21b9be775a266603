#include "test_support.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace knot::test {

std::string sharedDataDir() {
  std::string d = KNOT_SHARED_DATA;
  if (std::filesystem::exists(d + "/knots_upto10.tsv")) return d;
  return {};
}

std::vector<std::map<std::string, std::string>> sharedKnotTable() {
  std::vector<std::map<std::string, std::string>> rows;
  std::string d = sharedDataDir();
  if (d.empty()) return rows;
  std::ifstream in(d + "/knots_upto10.tsv");
  std::string line;
  std::vector<std::string> header;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
      if (c == '\t') { out.push_back(cur); cur.clear(); }
      else if (c != '\r') cur += c;
    }
    out.push_back(cur);
    return out;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

std::string sharedOpenCode(const std::string& name) {
  for (const auto& row : sharedKnotTable())
    if (row.count("name") && row.at("name") == name && row.count("open_string_gauss")) return row.at("open_string_gauss");
  return "";
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string frameName(int n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d.png", n);
  return buf;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string tempDir(const std::string& tag) {
  std::string base = std::filesystem::temp_directory_path().string() + "/knotbench-test-" + tag + "-XXXXXX";
  std::vector<char> buf(base.begin(), base.end());
  buf.push_back('\0');
  char* d = mkdtemp(buf.data());
  return d ? std::string(d) : std::string();
}

RunResult runKnotbench(const std::string& args, const std::string& stdinText, const std::string& env) {
  static const std::string dir = tempDir("run");
  static int counter = 0;
  const std::string base = dir + "/" + std::to_string(counter++);
  std::string cmd = (env.empty() ? std::string() : "env " + env + " ") + "'" + KNOT_BINARY + "' " + args + " >" + base + ".out 2>" + base + ".err";
  if (!stdinText.empty()) {
    std::ofstream(base + ".in") << stdinText;
    cmd += " <" + base + ".in";
  } else {
    cmd += " </dev/null";
  }
  int status = std::system(cmd.c_str());
  RunResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(base + ".out");
  r.err = readFile(base + ".err");
  return r;
}

}  // namespace knot::test
