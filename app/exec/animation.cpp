#include "app/exec/animation.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <sstream>

#include "app/exec/interrupt.hpp"
#include "render/output_file.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace knot::app {

using core::Error;
using core::Result;

namespace {

std::string fpsText(double fps) {
  std::ostringstream s;
  s << fps;
  return s.str();
}

// The bytes of the files together, for the user: "850 B", "12 kB", "1.9 MB" (decimal).
std::string sizeText(const std::vector<std::string>& files) {
  std::uintmax_t bytes = 0;
  for (const std::string& f : files) {
    std::error_code ec;
    const std::uintmax_t n = std::filesystem::file_size(f, ec);
    if (!ec) bytes += n;
  }
  char buf[32];
  const double b = double(bytes);
  if (bytes < 1000) std::snprintf(buf, sizeof buf, "%ju B", bytes);
  else if (b < 1e6) std::snprintf(buf, sizeof buf, "%.0f kB", b / 1e3);
  else if (b < 1e9) std::snprintf(buf, sizeof buf, b < 1e7 ? "%.1f MB" : "%.0f MB", b / 1e6);
  else std::snprintf(buf, sizeof buf, "%.1f GB", b / 1e9);
  return buf;
}

// The frames between the rendering threads and the encoder thread. Rendering threads take
// frame numbers in order (take) and hand each frame back when drawn (put), which waits while
// the frame is `window` or more frames ahead of the encoder; the encoder gets them in frame
// order (pop). A failure (a frame's, the encoder's, an interrupt) stops every side.
class FrameQueue {
 public:
  FrameQueue(core::FrameRange range, int window) : nextTake_(range.first), nextPop_(range.first), last_(range.last), window_(window) {}
  // The next frame to render; nothing once every frame is taken or the job has stopped.
  std::optional<int> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_ || nextTake_ > last_) return std::nullopt;
    return nextTake_++;
  }
  // False when the job has stopped (the frame is dropped).
  bool put(int n, std::vector<std::uint8_t> px) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return n < nextPop_ + window_ || error_; });
    if (error_) return false;
    items_.emplace(n, std::move(px));
    changed_.notify_all();
    return true;
  }
  // The next frame in order; nothing once the last is popped or the job has stopped.
  std::optional<std::pair<int, std::vector<std::uint8_t>>> pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return error_ || nextPop_ > last_ || items_.count(nextPop_) > 0; });
    if (error_ || nextPop_ > last_) return std::nullopt;
    auto it = items_.find(nextPop_++);
    std::pair<int, std::vector<std::uint8_t>> item(it->first, std::move(it->second));
    items_.erase(it);
    changed_.notify_all();
    return item;
  }
  // Stops every side. The reason kept is that of the earliest frame (frame n's, for a
  // failure while rendering or writing frame n): the frames in flight when the job stopped
  // still end, so a frame failing in one thread after a later frame failed in another is
  // reported as with one thread.
  void stop(Error e, int frame, bool interrupt = false) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_ || frame < errorFrame_) {
      error_ = std::move(e);
      errorFrame_ = frame;
      interrupted_ = interrupt;
    }
    items_.clear();
    changed_.notify_all();
  }
  std::optional<Error> error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }
  bool interrupted() {
    std::lock_guard<std::mutex> lock(mutex_);
    return interrupted_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<int, std::vector<std::uint8_t>> items_;
  int nextTake_, nextPop_;
  const int last_, window_;
  std::optional<Error> error_;
  int errorFrame_ = 0;
  bool interrupted_ = false;
};

}  // namespace

Result<AnimationReport> runAnimation(const AnimationJob& job, const FrameSource& frames, std::ostream& progressOut,
                                     const FrameSourceMaker& more) {
  auto range = job.timeline.resolve(job.range);
  if (!range) return range.error();
  if (job.outputs.empty()) return Error::input("animate: no output given (e.g. -o orbit.mp4)");
  render::VideoOptions video = job.video;
  video.fps = job.timeline.fps;

  std::vector<std::unique_ptr<render::VideoWriter>> writers;
  auto abortAll = [&] {
    for (auto& w : writers) w->abort();
  };
  for (const std::string& out : job.outputs) {
    auto w = render::VideoWriter::open(out, video);
    if (!w) {
      abortAll();
      return w.error();
    }
    writers.push_back(std::move(w).value());
  }
  std::string what = job.outputs.front();
  for (std::size_t i = 1; i < job.outputs.size(); ++i) what += ", " + job.outputs[i];
  Progress progress(job.progress, progressOut, range->count(), what);

  // Writes frame n to every output; the first failure is returned.
  auto writeAll = [&](int n, const std::vector<std::uint8_t>& px) -> Result<void> {
    const render::FrameView view{px.data(), video.width, video.height};
    for (auto& w : writers)
      if (auto ok = w->write(n, view); !ok) return ok;
    progress.frameDone(n);
    return core::success();
  };
  // Renders frame n with `source` (in the thread that calls it) and checks its size.
  auto renderFrame = [&](const FrameSource& source, int n) -> Result<std::vector<std::uint8_t>> {
    auto px = source(job.timeline.at(n));
    if (!px) return px.error();
    if (px->size() != std::size_t(video.width) * video.height * 4)
      return Error::internal("runAnimation(): frame " + std::to_string(n) + " has the wrong size");
    return px;
  };
  auto interrupted = [](int n) {
    return Error::runtime("animate: interrupted at frame " + std::to_string(n) +
                          "; no partial video was left under its final name");
  };

  std::optional<Error> failed;
  bool wasInterrupted = false;
  int renderingThreads = 1;
  if (!job.overlapEncoding) {
    for (int n = range->first; n <= range->last && !failed; ++n) {
      if (interruptRequested()) {
        failed = interrupted(n);
        wasInterrupted = true;
        break;
      }
      auto px = renderFrame(frames, n);
      if (!px) failed = px.error();
      else if (auto ok = writeAll(n, *px); !ok) failed = ok.error();
    }
  } else {
    FrameQueue queue(*range, std::max(1, job.queueFrames) + std::max(0, job.renderThreads - 1));
    std::thread encoder([&] {
      while (auto item = queue.pop()) {
        if (auto ok = writeAll(item->first, item->second); !ok) {
          queue.stop(ok.error(), item->first);
          return;
        }
      }
    });
    // Each rendering thread takes the next frame until none is left or the job stops.
    std::atomic<int> threadsThatRendered{0};
    auto renderFrames = [&](const FrameSource& source) {
      bool rendered = false;
      while (auto n = queue.take()) {
        if (!rendered) ++threadsThatRendered;
        rendered = true;
        if (interruptRequested()) {
          queue.stop(interrupted(*n), *n, true);
          return;
        }
        auto px = renderFrame(source, *n);
        if (!px) {
          queue.stop(px.error(), *n);
          return;
        }
        if (!queue.put(*n, std::move(px).value())) return;
      }
    };
    std::vector<std::thread> renderers;
    if (more && range->count() >= std::max(2, job.framesForMoreThreads))
      for (int k = 1; k < job.renderThreads && k < range->count(); ++k)
        renderers.emplace_back([&] {
          // Made, used and destroyed in this thread (its renderer's context is current here).
          auto source = more();
          if (source) renderFrames(*source);
        });
    renderFrames(frames);
    for (std::thread& t : renderers) t.join();
    encoder.join();
    failed = queue.error();
    wasInterrupted = queue.interrupted();
    renderingThreads = std::max(1, threadsThatRendered.load());
  }
  if (failed) {
    abortAll();
    progress.stopped(wasInterrupted ? "interrupted" : "error");
    return *failed;
  }

  AnimationReport report;
  report.range = *range;
  report.renderingThreads = renderingThreads;
  const std::string dims = std::to_string(video.width) + "x" + std::to_string(video.height);
  const std::string frameWord = range->count() == 1 ? " frame, " : " frames, ";
  for (std::size_t i = 0; i < writers.size(); ++i) {
    auto files = writers[i]->finish();
    if (!files) {
      for (std::size_t j = i + 1; j < writers.size(); ++j) writers[j]->abort();
      progress.stopped("error");
      return files.error();
    }
    report.files.insert(report.files.end(), files->begin(), files->end());
    std::string line = "wrote ";
    if (writers[i]->kind() == render::VideoKind::PngSequence && files->size() > 1)
      line += files->front() + " .. " + files->back();
    else
      line += render::outputName(files->front());
    // Standard output has no size to read back.
    const std::string size = files->front() == "-" ? "" : ", " + sizeText(*files);
    line += " (" + std::to_string(range->count()) + frameWord + dims + ", " + fpsText(video.fps) + " fps" + size + ")";
    report.summary.push_back(line);
  }
  progress.finished(report.files);
  return report;
}

}  // namespace knot::app
