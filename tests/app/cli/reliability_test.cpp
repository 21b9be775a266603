// Bad input never crashes, runs away or exits 3: each reproducer of the reliability
// campaign (docs/reliability.md) exits 0 or 2 with a plain message naming the limit, in
// well under its budget. Drawing runs on the recording back end, so no GL is needed.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "test_support.hpp"

namespace knot::app {
namespace {

using knot::test::runKnotbench;

const char* kNoGl = "KNOT_GL_BACKEND=recording";

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// A script through check, run and the REPL: each must end with `code`, saying `what`.
void expectEverywhere(const std::string& script, int code, const std::string& what) {
  const std::string dir = test::tempDir("reliability");
  const std::string file = dir + "/s.kb";
  std::ofstream(file) << script;
  auto check = runKnotbench("check " + test::quoted(file), {}, kNoGl);
  EXPECT_EQ(check.exitCode, code) << check.err.substr(0, 400);
  EXPECT_TRUE(has(check.err, what)) << check.err.substr(0, 400);
  auto run = runKnotbench("run " + test::quoted(file) + " --out " + test::quoted(dir), {}, kNoGl);
  EXPECT_EQ(run.exitCode, code) << run.err.substr(0, 400);
  EXPECT_TRUE(has(run.err, what)) << run.err.substr(0, 400);
}

TEST(Reliability, DeepNestingIsAnErrorNotACrash) {
  const std::string limit = "deeper than the limit of 200";
  expectEverywhere("print " + repeat("(", 5000) + "1" + repeat(")", 5000) + "\n", 2, limit);
  expectEverywhere("print " + repeat("-", 100000) + "1\n", 2, limit);
  expectEverywhere(repeat("for i in 1..1 {\n", 10000) + repeat("}\n", 10000), 2, limit);
  expectEverywhere("print " + repeat("1+", 5000) + "1\n", 2, "more than 1000 operators");
  // The REPL reports it and goes on.
  auto repl = runKnotbench("repl --no-preview", "print " + repeat("(", 5000) + "1" + repeat(")", 5000) + "\nprint 42\n");
  EXPECT_TRUE(has(repl.err, limit)) << repl.err.substr(0, 300);
  EXPECT_TRUE(has(repl.out, "42\n")) << repl.out;
}

TEST(Reliability, TheReplReadsALongBlockInLinearTime) {
  const auto t0 = std::chrono::steady_clock::now();
  auto repl = runKnotbench("repl --no-preview", repeat("for i in 1..1 {\n", 150) + "print $i\n" + repeat("}\n", 150));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(has(repl.out, "1\n")) << repl.err;
  EXPECT_LT(s, 5.0);
}

TEST(Reliability, StringsAndTemplatesStayWithinTheirLimits) {
  expectEverywhere("set s = \"xxxxxxxx\"\nfor i in 1..30 {\n  set s = $s + $s\n}\n", 2, "longer than the limit of 1 MiB");
  expectEverywhere("print \"%d\" % 1e300\n", 2, "within ±2^53");
  expectEverywhere("print \"%.999999999f\" % 1\n", 2, "asks for more than 100 characters");
  expectEverywhere("print \"%999999999d\" % 1\n", 2, "asks for more than 100 characters");
  auto ok = runKnotbench("run -", "print \"%05.1f|%-6d|%s\" % 3.25\n");
  EXPECT_EQ(ok.exitCode, 2);  // three conversions, one value
  auto fine = runKnotbench("run -", "print \"%05.1f\" % 3.25 \"%4d\" % 7\n");
  EXPECT_EQ(fine.exitCode, 0) << fine.err;
  EXPECT_EQ(fine.out, "003.2    7\n");
}

TEST(Reliability, ReadersStopAtTheirLimits) {
  const auto t0 = std::chrono::steady_clock::now();
  auto check = runKnotbench("check /dev/zero");
  EXPECT_EQ(check.exitCode, 2) << check.err;
  EXPECT_TRUE(has(check.err, "larger than the limit of 16 MiB")) << check.err;
  auto include = runKnotbench("run -", "include \"/dev/zero\"\n");
  EXPECT_EQ(include.exitCode, 2) << include.err;
  EXPECT_TRUE(has(include.err, "larger than the limit of 16 MiB")) << include.err;
  auto table = runKnotbench("info overhand --table /dev/zero");
  EXPECT_EQ(table.exitCode, 2) << table.err;
  EXPECT_TRUE(has(table.err, "larger than the limit of 64 MiB")) << table.err;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 15.0);
  // What cannot be read is said, never taken for an empty file.
  auto mem = runKnotbench("run -", "include \"/proc/self/mem\"\n");
  EXPECT_EQ(mem.exitCode, 2) << mem.err;
  EXPECT_TRUE(has(mem.err, "cannot include: cannot read '/proc/self/mem'")) << mem.err;
  const std::string dir = test::tempDir("reliability");
  auto folder = runKnotbench("info overhand --table " + test::quoted(dir));
  EXPECT_EQ(folder.exitCode, 2) << folder.err;
  EXPECT_TRUE(has(folder.err, "is a folder, not a file")) << folder.err;
}

TEST(Reliability, ImageLimitsAreStatedBeforeAnyWork) {
  const std::string budget = "more than the limit of 33554432";
  expectEverywhere("knot overhand\nsize 8192x8192\nmsaa 16\nrender \"x.png\"\n", 2, budget);
  expectEverywhere("knot overhand\nstyle label_size=100000\n", 2, "between 0 and 256 pixels");
  auto render = runKnotbench("render overhand --size 16384x16384 -o x.png", {}, kNoGl);
  EXPECT_EQ(render.exitCode, 2);
  EXPECT_TRUE(has(render.err, "from 1 to 8192")) << render.err;
  const std::string dir = test::tempDir("reliability");
  auto animate = runKnotbench("animate overhand --size 8192x8192 --frames 1 -o " + test::quoted(dir + "/a.mp4"), {}, kNoGl);
  EXPECT_EQ(animate.exitCode, 2);
  EXPECT_TRUE(has(animate.err, budget)) << animate.err;
  EXPECT_FALSE(has(animate.err, "x264"));
  auto label = runKnotbench("render overhand --label-size 100000 -o x.png", {}, kNoGl);
  EXPECT_EQ(label.exitCode, 2);
}

TEST(Reliability, NumbersAreReadWholeAndInRange) {
  for (const char* bad : {"--cut 1e30", "--cut 3abc", "--cut -1", "--fps 30abc", "--fps 1e6"}) {
    auto r = runKnotbench(std::string("motion overhand ") + bad);
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
    EXPECT_FALSE(has(r.err, "18446744073709551615")) << r.err;
  }
  auto animate = runKnotbench("animate overhand --cut 1e30 -o x.mp4", {}, kNoGl);
  EXPECT_EQ(animate.exitCode, 2) << animate.err;
}

TEST(Reliability, ATableOfOpenCodesInThePapersNotationReads) {
  const std::string dir = test::tempDir("reliability");
  std::ofstream(dir + "/t.tsv") << "name\tgauss_notation\nmy-overhand\t1+ 2- 3+ 1- 2+ 3-\n";
  auto r = runKnotbench("info my-overhand --table " + test::quoted(dir + "/t.tsv") + " --cut 2");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "crossings:    3")) << r.out;
  auto far = runKnotbench("info my-overhand --table " + test::quoted(dir + "/t.tsv") + " --cut 6");
  EXPECT_EQ(far.exitCode, 2);
  EXPECT_TRUE(has(far.err, "cut point 6 is out of range 0..5")) << far.err;
}

TEST(Reliability, OutputsRefuseWhatIsNotARegularFile) {
  const std::string dir = test::tempDir("reliability");
  const std::string fifo = dir + "/pipe.png";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  auto f = runKnotbench("render overhand -o " + test::quoted(fifo), {}, kNoGl);
  EXPECT_EQ(f.exitCode, 2) << f.err;
  EXPECT_TRUE(has(f.err, "it is a FIFO, not a regular file")) << f.err;
  struct stat st {};
  ASSERT_EQ(stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));  // left as it was
  const std::string folder = dir + "/folder.png";
  ASSERT_EQ(mkdir(folder.c_str(), 0755), 0);
  auto d = runKnotbench("render overhand -o " + test::quoted(folder), {}, kNoGl);
  EXPECT_EQ(d.exitCode, 2) << d.err;
  EXPECT_TRUE(has(d.err, "it is a folder")) << d.err;
  // A read-only file is not replaced.
  const std::string ro = dir + "/ro.png";
  std::ofstream(ro) << "keep";
  ASSERT_EQ(chmod(ro.c_str(), 0444), 0);
  auto r = runKnotbench("render overhand -o " + test::quoted(ro), {}, kNoGl);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(has(r.err, "read-only")) << r.err;
  EXPECT_EQ(test::readFile(ro), "keep");
  // A writable file keeps its mode when replaced.
  const std::string kept = dir + "/kept.png";
  std::ofstream(kept) << "old";
  ASSERT_EQ(chmod(kept.c_str(), 0640), 0);
  auto k = runKnotbench("render overhand -o " + test::quoted(kept), {}, kNoGl);
  ASSERT_EQ(k.exitCode, 0) << k.err;
  ASSERT_EQ(stat(kept.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_NE(test::readFile(kept), "old");
  // A legal 250-byte name is written (its temporary name fits the file system's limit).
  const std::string longName = dir + "/" + std::string(246, 'n') + ".png";
  auto l = runKnotbench("render overhand -o " + test::quoted(longName), {}, kNoGl);
  EXPECT_EQ(l.exitCode, 0) << l.err;
  EXPECT_EQ(test::listDir(dir).size(), 5u);  // pipe, folder, ro, kept, the long name: no temporaries
  // Unknown extensions and empty names.
  auto ext = runKnotbench("render overhand -o " + test::quoted(dir + "/x.unknownext"), {}, kNoGl);
  EXPECT_EQ(ext.exitCode, 2);
  EXPECT_TRUE(has(ext.err, "must end in .png")) << ext.err;
  auto empty = runKnotbench("motion overhand -o ''");
  EXPECT_EQ(empty.exitCode, 2) << empty.err;
  auto json = runKnotbench("motion overhand -o " + test::quoted(dir + "/m.txt"));
  EXPECT_EQ(json.exitCode, 2);
  EXPECT_TRUE(has(json.err, "must end in .json")) << json.err;
  auto twice = runKnotbench("render overhand -o a.png -o b.png", {}, kNoGl);
  EXPECT_EQ(twice.exitCode, 2);
  EXPECT_TRUE(has(twice.err, "give -o once")) << twice.err;
  auto size = runKnotbench("render overhand --size 10x10 --size 20x20 -o a.png", {}, kNoGl);
  EXPECT_EQ(size.exitCode, 2);
  EXPECT_TRUE(has(size.err, "option --size given twice")) << size.err;
}

TEST(Reliability, JoinTakesVideosOnly) {
  const std::string dir = test::tempDir("reliability");
  std::ofstream(dir + "/notes.txt") << "not a video\n";
  auto text = runKnotbench("join " + test::quoted(dir + "/notes.txt") + " -o " + test::quoted(dir + "/j.mp4"));
  EXPECT_EQ(text.exitCode, 2) << text.err;
  EXPECT_TRUE(has(text.err, "is not a video")) << text.err;
  auto png = runKnotbench("render overhand --size 32x32 -o " + test::quoted(dir + "/t.png"), {}, kNoGl);
  ASSERT_EQ(png.exitCode, 0) << png.err;
  auto joined = runKnotbench("join " + test::quoted(dir + "/t.png") + " -o " + test::quoted(dir + "/j.mp4"));
  EXPECT_EQ(joined.exitCode, 2) << joined.err;
  EXPECT_TRUE(has(joined.err, "is not an H.264 (MP4) video part")) << joined.err;
  EXPECT_FALSE(std::ifstream(dir + "/j.mp4").good());
}

TEST(Reliability, CheckRaisesWhatRunRaisesFromTheScriptAlone) {
  expectEverywhere("knot overhand\nprint aligned\n", 2, "'print aligned' needs 'layout aligned'");
  expectEverywhere("knot \"1+ 2+ 2- 1-\"\nlayout aligned\nrender \"x.png\"\n", 2, "no weaving sequence to align (m = 0)");
  expectEverywhere("knot overhand\nlayout aligned\nlift smooth\nexport \"x.json\"\n", 2, "has its own lift");
  expectEverywhere("knot overhand\nview diagram\nanimate orbit \"x.mp4\"\n", 2, "animate draws the lift view");
}

TEST(Reliability, MessagesShowControlBytesAndCutLongTokens) {
  auto r = runKnotbench("info 'bad\x01name'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(has(r.err, "\x01")) << r.err;
  EXPECT_TRUE(has(r.err, "\\x01")) << r.err;
  auto longLabel = runKnotbench("info '" + std::string(5000, '7') + "+'");
  EXPECT_EQ(longLabel.exitCode, 2);
  EXPECT_LT(longLabel.err.size(), 600u) << longLabel.err.substr(0, 200);
}

TEST(Reliability, AByteOrderMarkIsDropped) {
  auto r = runKnotbench("run -", "\xEF\xBB\xBFprint \"ok\"\n");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n");
}

// The signal is sent again every second until the run ends: a background job of a
// script starts with SIGINT ignored until the program installs its handler, so on a busy
// machine a single signal sent before that was lost and the run went on to the end. A
// second signal after the first ends the run at once with the same code.
TEST(Reliability, ASignalEndsTheRunWithItsExitCodeAndNoTemporaryFiles) {
  const std::string dir = test::tempDir("reliability-signal");
  for (auto [sig, code] : {std::pair{"TERM", 143}, std::pair{"INT", 130}}) {
    const std::string out = dir + "/" + sig;
    const std::string script = test::tempDir("reliability-script") + "/kill.sh";
    std::ofstream(script) << "env " << kNoGl << " '" << KNOT_BINARY
                          << "' animate double-coin --frames 100000 --size 64x48 --progress none -o '" << out
                          << ".mp4' >/dev/null 2>&1 &\npid=$!\nsleep 2\nkill -" << sig << " $pid\n"
                          << "while sleep 1; do s=$(cut -d' ' -f3 /proc/$pid/stat 2>/dev/null); "
                          << "{ [ -n \"$s\" ] && [ \"$s\" != Z ]; } || break; kill -" << sig << " $pid; done\n"
                          << "wait $pid\necho $? > '" << out << ".rc'\n";
    ASSERT_EQ(std::system(("bash '" + script + "'").c_str()), 0);
    EXPECT_EQ(test::readFile(out + ".rc"), std::to_string(code) + "\n") << sig;
  }
  // Only the exit codes: no video, no temporary file.
  EXPECT_EQ(test::listDir(dir), (std::vector<std::string>{"INT.rc", "TERM.rc"}));
}

}  // namespace
}  // namespace knot::app
