#include "app/exec/animation.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <sstream>

#include "app/exec/interrupt.hpp"
#include "render/output_file.hpp"

#include <condition_variable>
#include <deque>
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

// The bounded queue between the rendering thread and the encoder thread: push waits while
// it is full, pop while it is empty; close ends the frames, fail stops both sides.
class EncoderQueue {
 public:
  explicit EncoderQueue(int capacity) : capacity_(std::size_t(capacity)) {}
  // False when the encoder has failed (the frame is dropped).
  bool push(int n, std::vector<std::uint8_t> px) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return items_.size() < capacity_ || error_; });
    if (error_) return false;
    items_.emplace_back(n, std::move(px));
    changed_.notify_all();
    return true;
  }
  // The next frame, or nothing once the queue is closed and empty.
  std::optional<std::pair<int, std::vector<std::uint8_t>>> pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    auto item = std::move(items_.front());
    items_.pop_front();
    changed_.notify_all();
    return item;
  }
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    changed_.notify_all();
  }
  void fail(Error e) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = std::move(e);
    items_.clear();
    changed_.notify_all();
  }
  bool failed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_.has_value();
  }
  std::optional<Error> error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<int, std::vector<std::uint8_t>>> items_;
  std::size_t capacity_;
  bool closed_ = false;
  std::optional<Error> error_;
};

}  // namespace

Result<AnimationReport> runAnimation(const AnimationJob& job, const FrameSource& frames, std::ostream& progressOut) {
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
  // Renders frame n (in the calling thread) and checks its size.
  auto renderFrame = [&](int n) -> Result<std::vector<std::uint8_t>> {
    auto px = frames(job.timeline.at(n));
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
  if (!job.overlapEncoding) {
    for (int n = range->first; n <= range->last && !failed; ++n) {
      if (interruptRequested()) {
        failed = interrupted(n);
        wasInterrupted = true;
        break;
      }
      auto px = renderFrame(n);
      if (!px) failed = px.error();
      else if (auto ok = writeAll(n, *px); !ok) failed = ok.error();
    }
  } else {
    EncoderQueue queue(std::max(1, job.queueFrames));
    std::thread encoder([&] {
      while (auto item = queue.pop()) {
        if (auto ok = writeAll(item->first, item->second); !ok) {
          queue.fail(ok.error());
          return;
        }
      }
    });
    for (int n = range->first; n <= range->last; ++n) {
      if (queue.failed()) break;
      if (interruptRequested()) {
        failed = interrupted(n);
        wasInterrupted = true;
        break;
      }
      auto px = renderFrame(n);
      if (!px) {
        failed = px.error();
        break;
      }
      if (!queue.push(n, std::move(px).value())) break;  // the encoder failed
    }
    queue.close();
    encoder.join();
    // A writer's failure comes first: it happened to an earlier frame.
    if (auto e = queue.error()) {
      failed = *e;
      wasInterrupted = false;
    }
  }
  if (failed) {
    abortAll();
    progress.stopped(wasInterrupted ? "interrupted" : "error");
    return *failed;
  }

  AnimationReport report;
  report.range = *range;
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
