// The HTML report in a browser: headless Chromium (Debian's chromium) opens the report of
// a run with failures, runs its script, and its screenshot shows the failures (their red
// badges and the red diff); the report of a passing run shows none. Skips when chromium is
// not installed (`make test` installs it). No GL needed: the recording back end draws.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "render/image.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

// The chromium on PATH, or "".
std::string findChromium() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / "chromium";
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate.string();
    start = end + 1;
  }
  return {};
}

// Runs headless chromium on `page` with `what` (--dump-dom or --screenshot=FILE); its
// stdout goes to `out`. Started as this platform needs: no sandbox, GPU, QUIC, first-run
// or background networking, and a fresh profile.
int chromium(const std::string& exe, const std::string& page, const std::string& what,
             const std::string& out) {
  const std::string profile = knot::test::tempDir("chromium-profile");
  const std::string cmd =
      "timeout 120 '" + exe +
      "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --user-data-dir='" +
      profile + "' --window-size=1280,1400 " + what + " 'file://" + page + "' >'" + out + "' 2>/dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// Pixels of the screenshot within 24 levels of (r, g, b).
std::size_t pixelsNear(const knot::render::Image& img, int r, int g, int b) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      n += std::abs(p[0] - r) <= 24 && std::abs(p[1] - g) <= 24 && std::abs(p[2] - b) <= 24;
    }
  return n;
}

class ReportInChromium : public ::testing::Test {
 protected:
  void SetUp() override {
    exe_ = findChromium();
    if (exe_.empty())
      GTEST_SKIP()
          << "chromium is not installed (Debian's chromium; 'make test' installs it): the HTML report is not "
             "checked in a browser";
    dir_ = knot::test::tempDir("report-chromium");
    write("make.kb", "size 80x60\nknot overhand\nexpect golden \"a.png\"\nexpect golden \"b.png\"\n");
    write("scripts/pass.kb", "size 80x60\nknot overhand\nexpect golden \"a.png\"\nexpect crossings=3\n");
    write("scripts/fail.kb",
          "size 80x60\nknot overhand\nstyle background=red\nexpect golden \"a.png\"\n"
          "expect golden \"b.png\"\n");
    ASSERT_EQ(
        knotbench("run '" + dir_ + "/make.kb' --golden-dir '" + dir_ + "/golden' --update-goldens").exitCode,
        0);
  }
  void write(const std::string& rel, const std::string& text) {
    fs::create_directories(fs::path(dir_ + "/" + rel).parent_path());
    std::ofstream(dir_ + "/" + rel) << text;
  }
  knot::test::RunResult knotbench(const std::string& args) {
    return knot::test::runKnotbench(args, {}, "KNOT_GL_BACKEND=recording");
  }
  // The report of the given scripts.
  std::string report(const std::string& scripts, const std::string& name) {
    const std::string page = dir_ + "/" + name + ".html";
    knotbench("test " + scripts + " --golden-dir '" + dir_ + "/golden' --out '" + dir_ + "/out' --report '" +
              page + "'");
    return page;
  }
  std::string exe_, dir_;
};

TEST_F(ReportInChromium, TheReportOfAFailingRunShowsItsFailures) {
  const std::string page = report("'" + dir_ + "/scripts'", "failing");
  ASSERT_TRUE(fs::exists(page));
  // The page as the browser built it, after its script ran.
  const std::string dom = dir_ + "/dom.html";
  ASSERT_EQ(chromium(exe_, page, "--dump-dom", dom), 0);
  const std::string html = knot::test::readFile(dom);
  EXPECT_NE(html.find("<html lang=\"en\" class=\"js\">"), std::string::npos)
      << "the report's script did not run";
  EXPECT_EQ(count(html, "<article class=\"check failed\""), 2u);
  EXPECT_NE(html.find("<title>knotbench test: 2 passed, 2 failed</title>"), std::string::npos);
  // The slider drew its images from the figures: expected beneath, actual above.
  EXPECT_EQ(count(html, "class=\"under\" alt=\"expected\" src=\"data:image/png;base64,"), 2u);
  EXPECT_EQ(count(html, "class=\"over\" alt=\"actual\""), 2u);
  EXPECT_EQ(html.find("image not found"), std::string::npos);
  // What a person sees: the failures' red badges and border, and the red of the diff and
  // of the actual frames.
  const std::string shot = dir_ + "/failing.png";
  ASSERT_EQ(chromium(exe_, page, "--screenshot='" + shot + "'", dir_ + "/shot.log"), 0);
  auto img = knot::render::readPng(shot);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 1280);
  EXPECT_GT(pixelsNear(*img, 0xc6, 0x28, 0x28), 2000u) << "no failure badges or borders in view";
  EXPECT_GT(pixelsNear(*img, 255, 0, 0), 4000u) << "no diff or actual image in view";
}

TEST_F(ReportInChromium, TheReportOfAPassingRunShowsNoFailure) {
  const std::string page = report("'" + dir_ + "/scripts/pass.kb'", "passing");
  const std::string shot = dir_ + "/passing.png";
  ASSERT_EQ(chromium(exe_, page, "--screenshot='" + shot + "'", dir_ + "/shot.log"), 0);
  auto img = knot::render::readPng(shot);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(pixelsNear(*img, 0xc6, 0x28, 0x28), 0u);
  EXPECT_EQ(pixelsNear(*img, 255, 0, 0), 0u);
  EXPECT_GT(pixelsNear(*img, 0x2e, 0x7d, 0x32), 200u) << "no green 'passed' chip in view";
}

}  // namespace
