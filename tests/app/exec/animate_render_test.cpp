// Frames put together around the picture: the title band, the picture and the caption band.
#include "app/exec/animate_render.hpp"

#include <gtest/gtest.h>

#include "render/recording_backend.hpp"

namespace knot::app {
namespace {

TEST(AnimateRender, TheTitleStaysWhenMoreCaptionsComeThanTheBandsKept) {
  // A title and six captions one after another: the composer keeps the last few bands it
  // drew, and a new caption must not push out the title band of the same frame.
  auto renderer = render::Renderer::recording(std::make_shared<render::FrameRecorder>());
  core::Timeline timeline;
  timeline.fps = 10;
  timeline.frameCount = 60;
  for (int i = 0; i < 6; ++i) {
    core::Keyframe k;
    k.name = "step " + std::to_string(i);
    k.time = i;
    k.track = core::kUserTrack;
    timeline.keyframes.push_back(k);
  }
  AnimationLook look;
  look.settings.width = 160;
  look.settings.height = 90;
  look.title = "A title";
  auto bands = frameBands(timeline, look);
  ASSERT_TRUE(bands.ok()) << bands.error().message;
  ASSERT_GT(bands->title.height, 0);
  ASSERT_GT(bands->captionHeight, 0);
  ASSERT_NE(bands->title.height, bands->captionHeight);  // a band mistaken for the other shows
  FrameComposer composer(*renderer, timeline, look, *bands);
  const render::Image picture(look.settings.width, bands->pictureHeight, 0x336699ff);
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE("caption " + std::to_string(i));
    auto frame = composer.compose(picture, i + 0.5);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->size(), std::size_t(look.settings.width) * look.settings.height * 4);
  }
}

}  // namespace
}  // namespace knot::app
