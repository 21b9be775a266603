#pragma once
// Reading back encoded animations through libavformat/libavcodec: stream facts and decoded
// frames, for tests and for checking the parts of a split render.

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace knot::render {

// What a video file holds, as its demuxer and decoder see it.
struct VideoProbe {
  std::string container;  // demuxer name, e.g. "mov,mp4,m4a,3gp,3g2,mj2", "gif", "matroska,webm"
  std::string codec;      // "h264", "gif", "vp9"
  std::string pixelFormat;  // decoder pixel format, e.g. "yuv420p", "bgra"
  int width = 0;
  int height = 0;
  int frames = 0;         // frames decoded (every packet read and decoded)
  double fps = 0;         // the stream's average frame rate
  double duration = 0;    // seconds, from the last frame's end time
};

// Opens, demuxes and decodes every frame of `path`.
core::Result<VideoProbe> probeVideo(const std::string& path);

// Decodes up to `maxFrames` frames of `path` (all if < 0) as tightly packed RGBA; fills
// `probe` (frames = those decoded) when given.
core::Result<std::vector<std::vector<std::uint8_t>>> decodeVideoFrames(const std::string& path, int maxFrames = -1,
                                                                      VideoProbe* probe = nullptr);

}  // namespace knot::render
