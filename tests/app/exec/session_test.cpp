// The executor both front ends share, drawn with the recording back end (no GL): what a
// session's images show, and that a CLI subcommand and the script doing the same thing
// draw the same frames.
#include "app/exec/session.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "test_support.hpp"

namespace knot::app {
namespace {


using knot::test::runKnotbench;

struct Recorded {
  std::shared_ptr<render::FrameRecorder> recorder = std::make_shared<render::FrameRecorder>();
  Session session;
  explicit Recorded(const std::string& outDir)
      : session([&] {
          SessionOptions o;
          o.outDir = outDir;
          auto rec = recorder;
          o.renderer = [rec]() -> core::Result<std::unique_ptr<render::Renderer>> {
            return render::Renderer::recording(rec);
          };
          return o;
        }()) {}
};

KnotArgs knot(const std::string& text) {
  KnotArgs k;
  k.spec.text = text;
  return k;
}

TEST(Session, AnImageOfTheDefaultsShowsTheLiftWithFingers) {
  Recorded r(test::tempDir("session"));
  ASSERT_TRUE(r.session.setKnot(knot("overhand")).ok());
  auto w = r.session.writeImage("a.png");
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_NE(w->summary.find("(1280x720, view lift, balanced layout, 3 crossings)"), std::string::npos) << w->summary;
  const auto frames = r.recorder->frames();
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].width, 1280);
  EXPECT_EQ(frames[0].height, 720);
  EXPECT_EQ(frames[0].meshesOf("rope").size(), 1u);
  EXPECT_EQ(frames[0].meshesOf("fingers").size(), 1u);
  EXPECT_TRUE(frames[0].labels.empty());
}

TEST(Session, TheBothViewIsTheDiagramBesideTheLift) {
  Recorded r(test::tempDir("session"));
  ASSERT_TRUE(r.session.setKnot(knot("figure-eight")).ok());
  r.session.scene().view = render::View::Both;
  r.session.scene().parts[render::ScenePart::Cells] = true;
  ASSERT_TRUE(r.session.writeImage("b.png").ok());
  const auto frames = r.recorder->frames();
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].width, 640);  // the diagram, left
  EXPECT_EQ(frames[0].meshesOf("diagram").size(), 1u);
  EXPECT_EQ(frames[0].camera.projection, render::Projection::Orthographic);
  std::vector<std::string> texts;
  for (const auto& l : frames[0].labels) texts.push_back(l.text);
  for (const char* t : {"1", "2", "3", "4", "A", "B", "C", "D"})
    EXPECT_NE(std::find(texts.begin(), texts.end(), t), texts.end()) << t;
  EXPECT_EQ(frames[1].width, 640);  // the lift, right
  EXPECT_EQ(frames[1].meshesOf("rope").size(), 1u);
}

TEST(Session, ErrorsSayWhatTheyAreAbout) {
  Recorded r(test::tempDir("session"));
  KnotArgs bad = knot("overhand");
  bad.spec.cut = 99;
  auto e = r.session.setKnot(bad);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().subject, core::ErrorSubject::Cut);
  EXPECT_FALSE(r.session.hasKnot());
  ASSERT_TRUE(r.session.setKnot(knot("granny")).ok());
  LayoutArgs paper;
  paper.layout.method = core::LayoutMethod::Paper;
  r.session.setLayout(paper);
  auto img = r.session.writeImage("c.png");
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().kind, core::ErrorKind::Refused);
  EXPECT_EQ(img.error().subject, core::ErrorSubject::Layout);
  EXPECT_TRUE(r.recorder->frames().empty());
}

// The same request through the CLI and through a script draws the same frames.
TEST(OnePath, RenderFromTheCommandLineAndFromAScriptDrawTheSameFrames) {
  const std::string dir = test::tempDir("one-path");
  const std::string env = "KNOT_GL_BACKEND=recording KNOT_RECORD=";
  auto cli = runKnotbench("render figure-eight --view both --size 320x200 --cells --background cream -o " +
                              test::quoted(dir + "/cli.png"),
                          {}, env + test::quoted(dir + "/cli.jsonl"));
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  auto script = runKnotbench("run - --out " + test::quoted(dir),
                             "knot figure-eight\nview both\nsize 320x200\nshow cells\nstyle background=cream\n"
                             "render \"script.png\"\n",
                             env + test::quoted(dir + "/script.jsonl"));
  ASSERT_EQ(script.exitCode, 0) << script.err;
  const std::string a = test::readFile(dir + "/cli.jsonl"), b = test::readFile(dir + "/script.jsonl");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 2);
  EXPECT_EQ(a, b);
  EXPECT_EQ(test::readFile(dir + "/cli.png"), test::readFile(dir + "/script.png"));
}

TEST(OnePath, ATyingAnimationFromTheCommandLineAndFromAScriptDrawTheSameFrames) {
  const std::string dir = test::tempDir("one-path-animate");
  const std::string env = "KNOT_GL_BACKEND=recording KNOT_RECORD=";
  auto cli = runKnotbench("animate overhand --motion fold-sliding --frames 0-2 --size 160x90 --progress none -o " +
                              test::quoted(dir + "/cli/%04d.png"),
                          {}, env + test::quoted(dir + "/cli.jsonl"));
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  EXPECT_NE(cli.out.find("fold-sliding: certified"), std::string::npos) << cli.out;
  auto script = runKnotbench("run - --out " + test::quoted(dir),
                             "size 160x90\nknot overhand\nanimate fold-sliding \"script/%04d.png\" frames=0-2 progress=none\n",
                             env + test::quoted(dir + "/script.jsonl"));
  ASSERT_EQ(script.exitCode, 0) << script.err;
  const std::string a = test::readFile(dir + "/cli.jsonl"), b = test::readFile(dir + "/script.jsonl");
  // Three pictures and the caption band of the first step (drawn once, then kept).
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 4);
  EXPECT_EQ(a, b);
  // Each picture draws the string and its fingers; the band says the first step.
  std::size_t ropes = 0;
  for (std::size_t at = a.find("\"node\":\"rope\""); at != std::string::npos; at = a.find("\"node\":\"rope\"", at + 1))
    ++ropes;
  EXPECT_EQ(ropes, 3u);
  EXPECT_NE(a.find("\"node\":\"fingers\""), std::string::npos);
  EXPECT_NE(a.find("\"text\":\"The second finger grips the\""), std::string::npos) << a;
}

}  // namespace
}  // namespace knot::app
