// The executor both front ends share, drawn with the recording back end (no GL): what a
// session's images show, and that a CLI subcommand and the script doing the same thing
// draw the same frames.
#include "app/exec/session.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "render/video_probe.hpp"
#include "support/scoped_env.hpp"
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

TEST(Session, KnotRenderThreadsChoosesTheAnimationsRenderingThreads) {
  Recorded r(test::tempDir("session"));
  ASSERT_TRUE(r.session.setKnot(knot("overhand")).ok());
  AnimateArgs a;
  a.options.motion = "orbit";
  a.outputs = {"o.mp4"};
  auto threadsWith = [&](const char* value) -> core::Result<int> {
    auto p = [&] {
      const test::ScopedEnv set("KNOT_RENDER_THREADS", value);
      return r.session.prepareAnimation(a);
    }();
    if (!p) return p.error();
    EXPECT_EQ(bool(p->moreFrames), p->job.renderThreads == 2) << value;
    return p->job.renderThreads;
  };
  EXPECT_EQ(threadsWith("1").value(), 1);
  EXPECT_EQ(threadsWith("2").value(), 2);
  for (const char* bad : {"3", "0", "two"}) {
    auto n = threadsWith(bad);
    ASSERT_FALSE(n.ok()) << bad;
    EXPECT_EQ(n.error().kind, core::ErrorKind::Input);
    EXPECT_EQ(n.error().message,
              std::string("KNOT_RENDER_THREADS: '") + bad + "' is not 1 or 2 (the threads that render an animation)");
  }
  // Asked for in the arguments, the variable is not read.
  a.renderThreads = 1;
  EXPECT_EQ(threadsWith("two").value(), 1);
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

// The labels' texts of a record.
std::vector<std::string> texts(const render::FrameRecord& f) {
  std::vector<std::string> out;
  for (const auto& l : f.labels) out.push_back(l.text);
  return out;
}

TEST(Session, AStillsTitleHasABandOfItsOwnAboveThePicture) {
  Recorded r(test::tempDir("session"));
  ASSERT_TRUE(r.session.setKnot(knot("overhand")).ok());
  r.session.scene().title = "The overhand knot";
  ASSERT_TRUE(r.session.writeImage("t.png").ok());
  const auto frames = r.recorder->frames();
  ASSERT_EQ(frames.size(), 2u);
  // The picture, shorter by the band, then the band with the title and nothing else.
  EXPECT_EQ(frames[0].width, 1280);
  EXPECT_LT(frames[0].height, 720);
  EXPECT_EQ(frames[0].meshesOf("rope").size(), 1u);
  EXPECT_TRUE(frames[0].labels.empty());
  EXPECT_EQ(frames[1].height, 720 - frames[0].height);
  EXPECT_TRUE(frames[1].meshes.empty());
  EXPECT_EQ(texts(frames[1]), std::vector<std::string>{"The overhand knot"});
  // The lift's camera is fitted to the picture, not to the whole image.
  EXPECT_EQ(r.session.liftCamera()->distance, frames[0].camera.distance);
}

TEST(Session, ATyingAnimationShowsTheTitleAndTheUsersCaptionWithItsOwnSteps) {
  const std::string dir = test::tempDir("session-tying");
  Recorded r(dir);
  ASSERT_TRUE(r.session.setKnot(knot("overhand")).ok());
  r.session.scene().title = "Sliding fingers";
  r.session.scene().width = 640;
  r.session.scene().height = 360;
  AnimateArgs a;
  a.options.motion = "fold-sliding";
  a.options.range = core::FrameRange{40, 40};
  a.options.keyframes.push_back({"Watch the fingers", 0, "", 0});
  a.outputs = {dir + "/%04d.png"};
  a.progress = ProgressMode::None;
  std::ostringstream progress;
  auto w = r.session.animate(a, progress);
  ASSERT_TRUE(w.ok()) << w.error().message;
  const auto frames = r.recorder->frames();
  // The picture between the bands, then the title band, then the caption band.
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].meshesOf("rope").size(), 1u);
  EXPECT_TRUE(frames[0].shadows);  // on by default while tying
  EXPECT_EQ(texts(frames[1]), std::vector<std::string>{"Sliding fingers"});
  const std::vector<std::string> caption = texts(frames[2]);
  ASSERT_EQ(caption.size(), 2u);
  EXPECT_EQ(caption[0], "Watch the fingers");
  EXPECT_NE(caption[1].find(" finger grips the string as it slides through"), std::string::npos) << caption[1];
  EXPECT_EQ(frames[0].height + frames[1].height + frames[2].height, 360);
  // Without captions, the picture is taller by the caption band.
  r.recorder->clear();
  a.captions = false;
  ASSERT_TRUE(r.session.animate(a, progress).ok());
  const auto plain = r.recorder->frames();
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_EQ(plain[0].height, 360 - frames[1].height);
}

TEST(Session, AGifAloneIsWrittenAtWebSizeUnlessASizeOrARateIsGiven) {
  const std::string dir = test::tempDir("session-gif");
  Recorded r(dir);
  ASSERT_TRUE(r.session.setKnot(knot("overhand")).ok());
  AnimateArgs a;
  a.options.motion = "orbit";
  a.options.duration = 1;
  a.outputs = {dir + "/a.gif"};
  a.progress = ProgressMode::None;
  std::ostringstream progress;
  auto w = r.session.animate(a, progress);
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_FALSE(w->empty());
  EXPECT_EQ(w->front(),
            "note: a GIF alone is written at web size (640x360, 15 fps); --size and --fps (size, fps= in scripts) "
            "choose others");
  auto probe = render::probeVideo(dir + "/a.gif");
  ASSERT_TRUE(probe.ok()) << probe.error().message;
  EXPECT_EQ(probe->width, 640);
  EXPECT_EQ(probe->height, 360);
  EXPECT_EQ(probe->frames, 15);
  // The session's own size is untouched.
  EXPECT_EQ(r.session.scene().width, 1280);
  // A size given keeps it (the rate still goes to 15 fps); with an MP4 beside it, nothing
  // changes.
  r.session.scene().width = 320;
  r.session.scene().height = 240;
  r.session.scene().sizeGiven = true;
  auto sized = r.session.animate(a, progress);
  ASSERT_TRUE(sized.ok());
  EXPECT_EQ(sized->front(), "note: a GIF alone is written at web size (15 fps); --size and --fps (size, fps= in scripts) "
                            "choose others");
  EXPECT_EQ(render::probeVideo(dir + "/a.gif")->width, 320);
  a.options.fpsGiven = true;
  auto both = r.session.animate(a, progress);
  ASSERT_TRUE(both.ok());
  EXPECT_EQ(both->front().rfind("note:", 0), std::string::npos);
  EXPECT_EQ(render::probeVideo(dir + "/a.gif")->frames, 30);
  AnimateArgs mixed = a;
  mixed.options.fpsGiven = false;
  r.session.scene().sizeGiven = false;
  mixed.outputs = {dir + "/b.gif", dir + "/b.mp4"};
  auto m = r.session.animate(mixed, progress);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->front().rfind("note:", 0), std::string::npos);
  EXPECT_EQ(render::probeVideo(dir + "/b.gif")->width, 320);
}

// The slide controls (label size, stroke width, title, background) are the same options
// on the command line and in a script, and draw the same frames.
TEST(OnePath, TheSlideControlsAreTheSameOptionsOnTheCommandLineAndInAScript) {
  const std::string dir = test::tempDir("one-path-slides");
  const std::string env = "KNOT_GL_BACKEND=recording KNOT_RECORD=";
  auto cli = runKnotbench("render figure-eight --view both --size 320x200 --label-size 24 --stroke-width 0.05 "
                          "--title 'The figure-eight' --background cream --outline -o " +
                              test::quoted(dir + "/cli.png"),
                          {}, env + test::quoted(dir + "/cli.jsonl"));
  ASSERT_EQ(cli.exitCode, 0) << cli.err;
  auto script = runKnotbench("run - --out " + test::quoted(dir),
                             "knot figure-eight\nview both\nsize 320x200\nstyle label_size=24 stroke=0.05 "
                             "background=cream outline=on\ntitle \"The figure-eight\"\nrender \"script.png\"\n",
                             env + test::quoted(dir + "/script.jsonl"));
  ASSERT_EQ(script.exitCode, 0) << script.err;
  const std::string a = test::readFile(dir + "/cli.jsonl"), b = test::readFile(dir + "/script.jsonl");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 3);  // diagram, lift, title band
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("\"size\":24"), std::string::npos);
  EXPECT_NE(a.find("\"text\":\"The figure-eight\""), std::string::npos);
  EXPECT_NE(a.find("\"outline\":true"), std::string::npos);
  // The same checks, the same words.
  auto badCli = runKnotbench("render overhand --stroke-width nan -o " + test::quoted(dir + "/x.png"));
  EXPECT_EQ(badCli.exitCode, 2);
  EXPECT_NE(badCli.err.find("--stroke-width"), std::string::npos) << badCli.err;
  auto badLabel = runKnotbench("run -", "knot overhand\nstyle label_size=500\n");
  auto badLabelCli = runKnotbench("render overhand --label-size 500 -o " + test::quoted(dir + "/y.png"));
  EXPECT_EQ(badLabel.exitCode, 2);
  EXPECT_EQ(badLabelCli.exitCode, 2);
  auto longTitle = runKnotbench("render overhand --title " + std::string(600, 'a') + " -o " + test::quoted(dir + "/z.png"));
  EXPECT_EQ(longTitle.exitCode, 2);
  EXPECT_NE(longTitle.err.find("the title is 600 bytes long; at most 512 fit"), std::string::npos) << longTitle.err;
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
  EXPECT_NE(cli.err.find("fold-sliding: certified"), std::string::npos) << cli.err;  // a note, on stderr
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
