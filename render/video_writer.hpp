#pragma once
// Animation output, encoded in process: PNG frame sequences from printf templates, MP4
// (H.264 yuv420p via libx264), GIF (two-pass palette) and WebM (VP9), through libavcodec,
// libavformat and libswscale. Every output is written atomically: a temporary file in the
// same folder, renamed at the end; an aborted writer leaves nothing under the final name.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace knot::render {

// What an output path holds.
enum class VideoKind {
  PngSequence,  // a printf template such as "frames/%04d.png", one file per frame
  Mp4,          // .mp4: H.264 (libx264), yuv420p
  Gif,          // .gif: 256 colours from a palette built over every frame
  WebM,         // .webm: VP9 (libvpx-vp9), yuv420p
};

// The kind an output path asks for: a template with one %d conversion and a .png
// extension, or a .mp4, .gif or .webm file. Anything else is an input error.
core::Result<VideoKind> videoKindForPath(const std::string& path);

// "png", "mp4", "gif" or "webm".
const char* videoKindName(VideoKind kind);

// Expands a frame template with exactly one integer conversion (%d, %04d, %5d; "%%" is a
// literal percent) for frame n, e.g. ("frames/%04d.png", 7) -> "frames/0007.png".
core::Result<std::string> expandFrameTemplate(const std::string& pattern, int n);

// The x264 presets, fastest first ("ultrafast" … "placebo"); VideoOptions::h264Preset is
// one of them.
const std::vector<std::string>& h264Presets();

// How GIF colours are matched to the palette.
enum class GifDither {
  None,   // nearest palette colour (the default: the smallest file at the best quality,
          // measured against FFmpeg's palettegen/paletteuse in docs/animation.md)
  Bayer,  // 8x8 ordered dither: stable from frame to frame (no crawling noise)
};

// Settings of one output; the defaults are the documented ones (docs/animation.md).
struct VideoOptions {
  int width = 0;    // every frame must have this size
  int height = 0;
  double fps = 30;  // frames per second (the time base is 1/fps, rational approximation)
  int h264Crf = 18;                    // x264 constant rate factor (0 = lossless .. 51)
  std::string h264Preset = "superfast"; // x264 preset (docs/animation.md: the size, quality and speed of each)
  int vp9Crf = 32;                     // libvpx-vp9 constant quality (0..63)
  int gifColors = 256;                 // palette entries (one is kept for transparency)
  GifDither gifDither = GifDither::None;
  // The kind written to the output "-" (standard output), which has no suffix to tell it:
  // MP4 is then fragmented (streamable, no index at the end to seek back to).
  VideoKind standardOutputKind = VideoKind::Mp4;
};

// One frame of pixels: tightly packed 8-bit RGBA, rows top to bottom (alpha is ignored by
// the video encoders).
struct FrameView {
  const std::uint8_t* rgba = nullptr;
  int width = 0;
  int height = 0;
};

// Writes the frames of one animation output. Encoders run with one thread and fixed
// options, so the same frames give the same bytes. Destroying a writer that was not
// finished aborts it.
class VideoWriter {
 public:
  // Opens an output at `path` (see videoKindForPath). Checks the size (even for MP4 and
  // WebM), that the encoder exists and that the folder is writable.
  static core::Result<std::unique_ptr<VideoWriter>> open(const std::string& path,
                                                         const VideoOptions& options);
  virtual ~VideoWriter() = default;

  // Adds a frame. `frameNumber` names PNG files (frame 100 of "%04d.png" is "0100.png");
  // the video kinds take frames in the order given and number them from 0.
  virtual core::Result<void> write(int frameNumber, const FrameView& frame) = 0;
  // Flushes the encoder, writes the trailer and renames the temporary file into place.
  // Returns the files written (every frame file for PNG sequences).
  virtual core::Result<std::vector<std::string>> finish() = 0;
  // Stops and removes the temporary file; nothing appears under the final name. For PNG
  // sequences the frames already written stay (each one was written atomically).
  virtual void abort() = 0;

  VideoKind kind() const { return kind_; }
  const std::string& path() const { return path_; }
  // Frames accepted so far.
  int framesWritten() const { return frames_; }

 protected:
  VideoWriter(VideoKind kind, std::string path) : kind_(kind), path_(std::move(path)) {}
  VideoKind kind_;
  std::string path_;
  int frames_ = 0;
};


}  // namespace knot::render
