#include "app/exec/progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "core/base/json.hpp"

namespace knot::app {

namespace {
// One JSON object from key/value pairs, in order, on one line.
std::string jsonLine(std::initializer_list<std::pair<const char*, core::Json>> fields) {
  core::Json j = core::Json::object();
  for (const auto& f : fields) j.set(f.first, f.second);
  return j.dump(-1);
}
}  // namespace

core::Result<ProgressMode> parseProgressMode(const std::string& text) {
  if (text == "auto") return ProgressMode::Auto;
  if (text == "bar") return ProgressMode::Bar;
  if (text == "json") return ProgressMode::Json;
  if (text == "none") return ProgressMode::None;
  return core::Error::input("unknown progress mode '" + text + "' (expected auto, bar, json or none)");
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

Progress::Progress(ProgressMode mode, std::ostream& out, int total, std::string what, ProgressClock clock, int isTty,
                   std::string unit)
    : mode_(mode), out_(out), total_(total), what_(std::move(what)), unit_(std::move(unit)), clock_(std::move(clock)) {
  if (!clock_) {
    clock_ = [] {
      using namespace std::chrono;
      return duration<double>(steady_clock::now().time_since_epoch()).count();
    };
  }
  if (mode_ == ProgressMode::Auto) {
    const bool tty = isTty >= 0 ? isTty != 0 : ::isatty(STDERR_FILENO) != 0;
    mode_ = tty ? ProgressMode::Bar : ProgressMode::None;
  }
  start_ = clock_();
  if (mode_ == ProgressMode::Json) {
    out_ << jsonLine({{"event", "start"}, {"output", what_}, {"total", total_}}) << '\n' << std::flush;
  }
}

void Progress::frameDone(int frame) {
  ++done_;
  if (mode_ == ProgressMode::None) return;
  const double elapsed = clock_() - start_;
  const double fps = elapsed > 0 ? done_ / elapsed : 0;
  const double eta = fps > 0 ? (total_ - done_) / fps : -1;
  if (mode_ == ProgressMode::Json) {
    out_ << jsonLine({{"event", "frame"},
                      {"output", what_},
                      {"frame", frame},
                      {"done", done_},
                      {"total", total_},
                      {"fps", std::round(fps * 100) / 100},
                      {"eta_s", eta < 0 ? core::Json() : core::Json(std::round(eta * 10) / 10)}})
         << '\n'
         << std::flush;
    return;
  }
  // The bar is redrawn at most 10 times a second, and always for the last frame.
  const double now = clock_();
  if (done_ < total_ && lastDraw_ >= 0 && now - lastDraw_ < 0.1) return;
  lastDraw_ = now;
  drawBar(frame);
}

void Progress::drawBar(int frame) {
  const double elapsed = clock_() - start_;
  const double fps = elapsed > 0 ? done_ / elapsed : 0;
  const double eta = fps > 0 ? (total_ - done_) / fps : -1;
  constexpr int kWidth = 28;
  const int filled = total_ > 0 ? static_cast<int>(std::floor(kWidth * double(done_) / total_)) : kWidth;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  char buf[256];
  if (unit_.empty())
    std::snprintf(buf, sizeof buf, "\r%s [%s] %d/%d (frame %d) %.1f fps ETA %s\x1b[K", what_.c_str(), bar.c_str(),
                  done_, total_, frame, fps, formatDuration(eta).c_str());
  else
    std::snprintf(buf, sizeof buf, "\r%s [%s] %d/%d %s ETA %s\x1b[K", what_.c_str(), bar.c_str(), done_, total_,
                  unit_.c_str(), formatDuration(eta).c_str());
  out_ << buf << std::flush;
  barOpen_ = true;
}

void Progress::stopped(const std::string& reason) {
  if (barOpen_) out_ << '\n';
  barOpen_ = false;
  if (mode_ == ProgressMode::Json) {
    out_ << jsonLine({{"event", "stopped"}, {"output", what_}, {"done", done_}, {"total", total_}, {"reason", reason}})
         << '\n'
         << std::flush;
  }
}

void Progress::finished(const std::vector<std::string>& files) {
  if (barOpen_) out_ << '\n';
  barOpen_ = false;
  if (mode_ == ProgressMode::Json) {
    for (const std::string& f : files) out_ << jsonLine({{"event", "written"}, {"file", f}}) << '\n';
    out_ << jsonLine({{"event", "done"},
                      {"output", what_},
                      {"frames", done_},
                      {"seconds", std::round((clock_() - start_) * 100) / 100}})
         << '\n'
         << std::flush;
  }
}

}  // namespace knot::app
