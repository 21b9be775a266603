#pragma once
// Progress of long renders on stderr: a bar when stderr is a terminal (frame n/N, fps, ETA),
// nothing otherwise, or JSON lines with --progress=json. The clock is for display only;
// frame times never depend on it.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace knot::app {

// How progress is reported.
enum class ProgressMode {
  Auto,  // a bar if stderr is a terminal, else nothing
  Bar,   // always a bar
  Json,  // one JSON object per line
  None,  // nothing
};

// Parses "auto", "bar", "json" or "none".
core::Result<ProgressMode> parseProgressMode(const std::string& text);

// Seconds from a monotonic clock (std::chrono::steady_clock by default).
using ProgressClock = std::function<double()>;

// Reports the frames of one render job; one instance per job.
class Progress {
 public:
  // `total` frames will be reported for `what` (e.g. "orbit.mp4"); Auto is resolved here
  // against whether `isTty` (the stream is a terminal; by default: is stderr one).
  // `unit` names what is counted when it is not frames ("crossings"): the bar then shows
  // "done/total unit" and the ETA, without frame numbers or a frame rate.
  Progress(ProgressMode mode, std::ostream& out, int total, std::string what, ProgressClock clock = {},
           int isTty = -1, std::string unit = {});
  // The mode in effect after resolving Auto.
  ProgressMode mode() const { return mode_; }
  // One more frame is done; `frame` is its number in the animation.
  void frameDone(int frame);
  // The render stopped early: ends the bar line and, in JSON mode, says why.
  void stopped(const std::string& reason);
  // The render is complete: ends the bar line; in JSON mode one line per file written.
  void finished(const std::vector<std::string>& files);

 private:
  void drawBar(int frame);
  ProgressMode mode_;
  std::ostream& out_;
  int total_;
  std::string what_;
  std::string unit_;
  ProgressClock clock_;
  double start_ = 0;
  double lastDraw_ = -1;
  int done_ = 0;
  bool barOpen_ = false;
};

// Formats seconds as "1:05" or "1:02:03" for the bar.
std::string formatDuration(double seconds);

}  // namespace knot::app
