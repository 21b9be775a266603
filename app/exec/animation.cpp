#include "app/exec/animation.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <sstream>

#include "app/exec/interrupt.hpp"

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

  for (int n = range->first; n <= range->last; ++n) {
    if (interruptRequested()) {
      abortAll();
      progress.stopped("interrupted");
      return Error::runtime("animate: interrupted at frame " + std::to_string(n) +
                            "; no partial video was left under its final name");
    }
    auto px = frames(job.timeline.at(n));
    if (!px) {
      abortAll();
      progress.stopped("error");
      return px.error();
    }
    if (px->size() != std::size_t(video.width) * video.height * 4) {
      abortAll();
      progress.stopped("error");
      return Error::internal("runAnimation(): frame " + std::to_string(n) + " has the wrong size");
    }
    const render::FrameView view{px->data(), video.width, video.height};
    for (auto& w : writers) {
      auto ok = w->write(n, view);
      if (!ok) {
        abortAll();
        progress.stopped("error");
        return ok.error();
      }
    }
    progress.frameDone(n);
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
      line += files->front();
    line += " (" + std::to_string(range->count()) + frameWord + dims + ", " + fpsText(video.fps) + " fps, " +
            sizeText(*files) + ")";
    report.summary.push_back(line);
  }
  progress.finished(report.files);
  return report;
}

}  // namespace knot::app
