// The recording back end: no GL context, a record of what each frame would draw, and
// images of the background alone.
#include "render/recording_backend.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "render/renderer.hpp"
#include "render/views.hpp"
#include "test_scenes.hpp"
#include "support/scoped_env.hpp"
#include "test_support.hpp"

namespace knot::render {
namespace {

TEST(RecordingBackend, RecordsWhatAFrameWouldDraw) {
  auto recorder = std::make_shared<FrameRecorder>();
  auto r = Renderer::recording(recorder);
  EXPECT_EQ(r->info().backend, "recording");
  EXPECT_TRUE(r->programNames().empty());
  const core::Diagram d = test::overhandDiagram();
  ViewOptions o;
  const Scene s = liftScene(test::simpleLift(d, 0.5), o);
  RenderSettings rs;
  rs.width = 64;
  rs.height = 40;
  rs.background = Color::hex(0x102030);
  auto img = r->render(s, liftCamera(s, o, 64.0 / 40), rs);
  ASSERT_TRUE(img.ok()) << img.error().message;
  ASSERT_EQ(img->width, 64);
  for (int y : {0, 39})
    for (int x : {0, 63}) {
      EXPECT_EQ(img->at(x, y)[0], 0x10);
      EXPECT_EQ(img->at(x, y)[1], 0x20);
      EXPECT_EQ(img->at(x, y)[2], 0x30);
    }
  const auto frames = recorder->frames();
  ASSERT_EQ(frames.size(), 1u);
  const FrameRecord& f = frames[0];
  EXPECT_EQ(f.width, 64);
  EXPECT_EQ(f.samples, 4);
  ASSERT_EQ(f.meshesOf("rope").size(), 1u);
  EXPECT_GT(f.meshesOf("rope")[0].triangles, 100u);
  ASSERT_EQ(f.meshesOf("fingers").size(), 1u);
  EXPECT_GT(f.lineSegments, 0u);  // the grid
  EXPECT_DOUBLE_EQ(f.camera.azimuthDeg, -60);
  const std::string json = frameRecordJson(f).dump(-1);
  EXPECT_NE(json.find("\"node\":\"rope\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"camera\":{\"projection\":\"perspective\",\"azimuth\":-60"), std::string::npos) << json;
}

TEST(RecordingBackend, TheEnvironmentSelectsItAndItWritesJsonLines) {
  const std::string file = test::tempDir("recording") + "/frames.jsonl";
  auto r = [&] {
    const test::ScopedEnv backend("KNOT_GL_BACKEND", "recording"), record("KNOT_RECORD", file.c_str());
    return Renderer::fromEnvironment();
  }();
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ((*r)->info().backend, "recording");
  RenderSettings rs;
  rs.width = rs.height = 8;
  ASSERT_TRUE((*r)->render(Scene{}, Camera{}, rs).ok());
  ASSERT_TRUE((*r)->render(Scene{}, Camera{}, rs).ok());
  const std::string text = test::readFile(file);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2) << text;
  EXPECT_EQ(text.rfind("{\"width\":8,", 0), 0u) << text;
}

TEST(RecordingBackend, HasNoParallelTwin) {
  // Its records would interleave: an animation draws all its frames with it alone.
  auto r = Renderer::recording(std::make_shared<FrameRecorder>(""));
  auto twin = r->parallelTwin();
  ASSERT_FALSE(twin.ok());
  EXPECT_EQ(twin.error().message, "Renderer::parallelTwin(): a recording renderer has no twin");
}

}  // namespace
}  // namespace knot::render
