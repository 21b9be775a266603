#pragma once
// Running an animation job: frames sampled from a timeline (t = n / fps), rendered by a
// frame source, written to every output (PNG template, MP4, GIF, WebM) with progress, and
// stopped cleanly on Ctrl-C. Shared by `knotbench animate` and the `animate` command.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "app/exec/progress.hpp"
#include "core/base/result.hpp"
#include "core/motion/timeline.hpp"
#include "render/video_writer.hpp"

namespace knot::app {

// What to render and where.
struct AnimationJob {
  core::Timeline timeline;                // fps, frame count, loop, keyframes
  std::optional<core::FrameRange> range;  // only these frames (a part of a split render)
  std::vector<std::string> outputs;       // .mp4, .gif, .webm or frames/%04d.png, one or more
  render::VideoOptions video;             // size and encoder settings (fps is the timeline's)
  ProgressMode progress = ProgressMode::Auto;
  // Encoding overlaps rendering: the frame source runs in the calling thread (the GL
  // thread) and the writers in one encoder thread, fed through a queue of at most
  // `queueFrames` frames. The writers see the same frames in the same order as without
  // it, so the files are byte-identical (tested); false encodes each frame in the calling
  // thread before the next is rendered.
  bool overlapEncoding = true;
  int queueFrames = 3;
  // With overlapEncoding, frames may also be rendered by up to renderThreads - 1 more
  // threads, each with a frame source of its own (FrameSourceMaker below), while the
  // calling thread renders too: each thread takes the next frame not yet taken, and the
  // encoder gets them in frame order. The files are byte-identical to one thread's
  // (tested); this only fills the cores that one renderer leaves idle between its passes.
  int renderThreads = 1;
  // The further threads start only for a job of at least this many frames: over fewer, a
  // renderer's start (its context, shaders and first frame) costs about what it saves
  // (docs/performance.md, "Two rendering threads").
  int framesForMoreThreads = 32;
};

// The pixels of one frame at a sample: tightly packed RGBA of the job's size.
using FrameSource = std::function<core::Result<std::vector<std::uint8_t>>(const core::FrameTime&)>;

// Makes another frame source that draws the same frames with resources of its own (its
// own renderer), for another rendering thread: it is called in that thread, and the source
// is used and destroyed there. A thread whose maker fails renders nothing, and the others
// render its share.
using FrameSourceMaker = std::function<core::Result<FrameSource>()>;

// What a finished job wrote.
struct AnimationReport {
  core::FrameRange range;          // the frames rendered
  std::vector<std::string> files;  // every file written, in output order
  // One line per output for the user: "wrote orbit.mp4 (120 frames, 1280x720, 30 fps)".
  std::vector<std::string> summary;
  int renderingThreads = 1;  // the threads that rendered frames (AnimationJob::renderThreads)
};

// Runs a job: opens every output first (so a bad path fails before any rendering), then
// renders frames range.first..range.last in order. On any error, and when an interrupt
// is requested (app/exec/interrupt.hpp) between frames, every output is aborted: nothing
// appears under a video's final name, and PNG sequences keep only whole frames.
// Progress goes to `progressOut` (stderr in the CLI); with overlapEncoding it is
// reported from the encoder thread as each frame is written.
// `more` makes the sources of the job's further rendering threads (empty: the calling
// thread renders every frame).
core::Result<AnimationReport> runAnimation(const AnimationJob& job, const FrameSource& frames,
                                           std::ostream& progressOut, const FrameSourceMaker& more = {});

}  // namespace knot::app
