#pragma once
// Helpers shared by the test executables.

#include <map>
#include <string>
#include <vector>

namespace knot::test {

// The shared reference-data folder, or "" when it is absent (tests then skip).
std::string sharedDataDir();

// Rows of the shared knot table as column-name → value maps; empty if absent.
std::vector<std::map<std::string, std::string>> sharedKnotTable();

// The open-string Gauss code (cut 0) of the shared table's row `name`; "" if the table or
// the row is absent.
std::string sharedOpenCode(const std::string& name);

// Result of running the knotbench binary.
struct RunResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

// Runs the built knotbench with the given shell-quoted argument string.
// `env` holds NAME=value words set for the run only (empty: the test's own environment).
RunResult runKnotbench(const std::string& args, const std::string& stdinText = {}, const std::string& env = {});

// `s` in single quotes, for an argument string of runKnotbench (paths here have no quotes).
std::string quoted(const std::string& s);

// The name of frame n of a "%04d.png" sequence: 0007.png.
std::string frameName(int n);

// The bytes of a file ("" if it cannot be read).
std::string readFile(const std::string& path);

// The names in a folder, sorted.
std::vector<std::string> listDir(const std::string& dir);

// A fresh empty temporary directory, removed at exit of the test binary.
std::string tempDir(const std::string& tag);

}  // namespace knot::test
