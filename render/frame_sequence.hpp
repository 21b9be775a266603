#pragma once
// PNG frame sequences on disk (frames/%04d.png): finding their frames and encoding them
// into one video, the way the PNG parts of a split render become an MP4, GIF or WebM.

#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/motion/timeline.hpp"
#include "render/video_writer.hpp"

namespace knot::render {

// The frame numbers present for a template, ascending (files whose names are the
// template with a number in place of its %d; a %04d template also matches wider numbers).
core::Result<std::vector<int>> listSequenceFrames(const std::string& pattern);

// Encodes frames `range` of the PNG sequence `pattern` (every frame present when no range
// is given; the frames must be contiguous) into `output` at `fps`, through VideoWriter.
// The size is the first frame's; every frame must share it. Returns the frames encoded.
core::Result<int> encodeSequence(const std::string& pattern, const std::optional<core::FrameRange>& range,
                                 const std::string& output, VideoOptions options);

}  // namespace knot::render
