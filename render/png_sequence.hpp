#pragma once
// PNG frame sequences for VideoWriter: one file per frame, named by a printf template.

#include <memory>
#include <string>

#include "render/video_writer.hpp"

namespace knot::render {

// Opens a PNG sequence writer for a template such as "frames/%04d.png" (the folder must
// exist). Each frame file is written atomically as it arrives.
core::Result<std::unique_ptr<VideoWriter>> openPngSequence(const std::string& pattern, const VideoOptions& options);

}  // namespace knot::render
