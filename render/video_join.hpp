#pragma once
// Joining the parts of a split render without re-encoding: MP4 (or WebM) segments are
// read one after another through libavformat's concat demuxer and their packets copied
// into one file, written atomically.

#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace knot::render {

// Joins `parts` (same codec, size and frame rate, each starting on a key frame, as
// VideoWriter makes them) into `output` by stream copy. Returns the number of frames
// (packets) written. The container follows the output's extension (.mp4 or .webm).
core::Result<int> joinVideos(const std::vector<std::string>& parts, const std::string& output);

}  // namespace knot::render
