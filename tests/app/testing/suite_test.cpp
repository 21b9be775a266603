// A suite's config file, the scripts found under files and folders, and shards: every
// script in exactly one shard, by count or balanced by recorded durations.

#include "app/testing/suite.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>

#include "test_support.hpp"

namespace knot::app {
namespace {

namespace fs = std::filesystem;

void touch(const std::string& path) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << "print 1\n";
}

// Runs in a fresh folder as the current folder, as `knotbench test` is run from a suite root.
class SuiteFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    old_ = fs::current_path();
    dir_ = test::tempDir("suite");
    fs::current_path(dir_);
  }
  void TearDown() override { fs::current_path(old_); }
  fs::path old_;
  std::string dir_;
};

TEST_F(SuiteFolder, ScriptsAreFoundRecursivelySortedAndOnce) {
  touch("tests/scripts/b.kb");
  touch("tests/scripts/a.kb");
  touch("tests/scripts/deeper/c.kb");
  touch("tests/scripts/notes.txt");
  touch("tests/scripts/include/frame.kb");
  auto s = discoverScripts({"tests/scripts/", "tests/scripts/a.kb"}, {"tests/scripts/include"});
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->size(), 3u);
  EXPECT_EQ((*s)[0].path, "tests/scripts/a.kb");
  EXPECT_EQ((*s)[0].outName, "a");
  EXPECT_EQ((*s)[1].path, "tests/scripts/b.kb");
  EXPECT_EQ((*s)[2].path, "tests/scripts/deeper/c.kb");
  EXPECT_EQ((*s)[2].outName, "deeper/c");
  // A file named on its own is taken as it is, even in an excluded folder.
  auto one = discoverScripts({"tests/scripts/include/frame.kb"}, {"tests/scripts/include"});
  ASSERT_TRUE(one.ok());
  ASSERT_EQ(one->size(), 1u);
  EXPECT_EQ((*one)[0].outName, "frame");
}

TEST_F(SuiteFolder, BadPathsAndSharedOutputFoldersAreErrors) {
  touch("a/x.kb");
  touch("b/x.kb");
  touch("empty/readme.txt");
  auto clash = discoverScripts({"a", "b"});
  ASSERT_FALSE(clash.ok());
  EXPECT_EQ(
      clash.error().message,
      "scripts 'a/x.kb' and 'b/x.kb' would share the output folder 'x'; run them in separate runs or with "
      "separate --out folders");
  EXPECT_EQ(discoverScripts({"nowhere"}).error().message, "no such script or folder: 'nowhere'");
  EXPECT_EQ(discoverScripts({"empty"}).error().message, "no .kb scripts under 'empty'");
  EXPECT_EQ(discoverScripts({"empty/readme.txt"}).error().message, "'empty/readme.txt' is not a .kb script");
}

TEST_F(SuiteFolder, TheConfigIsFoundAboveAndItsPathsAreRelativeToIt) {
  std::ofstream("knotbench.conf")
      << "# the suite\nscripts = tests/scripts\nscripts = more  # a second folder\n"
         "exclude = tests/scripts/include\ngolden-dir = \"tests/golden\"\nout = build/out\n"
         "durations = ci/durations.xml\n";
  fs::create_directories("tests/scripts/sub");
  fs::current_path("tests/scripts/sub");
  auto found = findSuiteConfig(".");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(*found, "../../../knotbench.conf");
  auto c = readSuiteConfig(*found);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->scripts, (std::vector<std::string>{"..", "../../../more"}));
  EXPECT_EQ(c->exclude, (std::vector<std::string>{"../include"}));
  EXPECT_EQ(c->goldenDir, "../../golden");
  EXPECT_EQ(c->outDir, "../../../build/out");
  EXPECT_EQ(c->durations, "../../../ci/durations.xml");
}

TEST_F(SuiteFolder, ConfigErrorsNameTheLine) {
  std::ofstream("a.conf") << "scripts = x\n\ngolden_dir = g\n";
  auto typo = readSuiteConfig("a.conf");
  ASSERT_FALSE(typo.ok());
  EXPECT_EQ(typo.error().message, "a.conf:3: unknown key 'golden_dir' (did you mean 'golden-dir'?)");
  std::ofstream("b.conf") << "scripts\n";
  EXPECT_EQ(readSuiteConfig("b.conf").error().message,
            "b.conf:1: expected 'key = value' (keys: scripts, exclude, golden-dir, out, durations)");
  std::ofstream("c.conf") << "out =\n";
  EXPECT_EQ(readSuiteConfig("c.conf").error().message, "c.conf:1: 'out' needs a value");
  EXPECT_FALSE(findSuiteConfig(".").has_value());
}

TEST(Shards, ParseIOfN) {
  EXPECT_EQ(parseShard("1/2")->index, 1);
  EXPECT_EQ(parseShard("2/2")->count, 2);
  for (const char* bad : {"0/2", "3/2", "1/0", "1", "a/b", "1/2/3", "-1/2", "", "/2"})
    EXPECT_FALSE(parseShard(bad).has_value()) << bad;
}

std::vector<SuiteScript> names(std::size_t n) {
  std::vector<SuiteScript> s;
  for (std::size_t i = 0; i < n; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "s%03zu.kb", i);
    s.push_back({buf, buf});
  }
  return s;
}

// Every script in exactly one of the n shards.
void expectPartition(const std::vector<SuiteScript>& scripts, int n, const std::map<std::string, double>& d) {
  std::vector<int> owner(scripts.size(), 0);
  for (int i = 1; i <= n; ++i)
    for (std::size_t k : shardScripts(scripts, Shard{i, n}, d)) ++owner[k];
  for (std::size_t k = 0; k < scripts.size(); ++k)
    EXPECT_EQ(owner[k], 1) << scripts[k].path << " with " << n << " shards";
}

TEST(Shards, EveryScriptIsInExactlyOneShard) {
  for (std::size_t count : {0u, 1u, 2u, 5u, 13u, 40u}) {
    const auto scripts = names(count);
    std::map<std::string, double> d;
    for (std::size_t i = 0; i < count; i += 2) d[scripts[i].path] = 0.1 * static_cast<double>(i % 7 + 1);
    for (int n = 1; n <= 6; ++n) {
      expectPartition(scripts, n, {});
      expectPartition(scripts, n, d);
    }
  }
}

TEST(Shards, ByCountTheShardsDifferByAtMostOneScript) {
  const auto scripts = names(13);
  std::vector<std::size_t> sizes;
  for (int i = 1; i <= 4; ++i) sizes.push_back(shardScripts(scripts, Shard{i, 4}).size());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{3, 3, 3, 4}));
  // Contiguous runs in path order.
  EXPECT_EQ(shardScripts(scripts, Shard{1, 4}), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(shardScripts(scripts, Shard{4, 4}), (std::vector<std::size_t>{9, 10, 11, 12}));
}

TEST(Shards, DurationsBalanceTheTime) {
  // One long script and many short ones: by count, one shard would take them all.
  const auto scripts = names(6);
  const std::map<std::string, double> d = {{"s000.kb", 10}, {"s001.kb", 9}, {"s002.kb", 1},
                                           {"s003.kb", 1},  {"s004.kb", 1}, {"s005.kb", 8}};
  auto time = [&](int i) {
    double t = 0;
    for (std::size_t k : shardScripts(scripts, Shard{i, 2}, d)) t += d.at(scripts[k].path);
    return t;
  };
  EXPECT_EQ(shardScripts(scripts, Shard{1, 2}, d), (std::vector<std::size_t>{0, 2, 3, 4}));  // 10 + 3
  EXPECT_EQ(shardScripts(scripts, Shard{2, 2}, d), (std::vector<std::size_t>{1, 5}));        // 9 + 8
  EXPECT_DOUBLE_EQ(time(1), 13);
  EXPECT_DOUBLE_EQ(time(2), 17);
  // A script without a duration counts as the mean of those with one.
  auto more = names(7);
  const auto with = shardScripts(more, Shard{1, 2}, d), other = shardScripts(more, Shard{2, 2}, d);
  EXPECT_EQ(with.size() + other.size(), 7u);
}

}  // namespace
}  // namespace knot::app
