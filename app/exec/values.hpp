#pragma once
// The values both front ends read, parsed by one set of functions with one set of limits:
// colours, image sizes, sample counts, frame rates and numbers (docs/cli.md lists them).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.hpp"
#include "render/scene.hpp"

namespace knot::app {

// The limits of knotbench, one place for all (docs/reliability.md tabulates them). Each
// is checked before work starts and is an input error (exit 2) naming the limit.

// The longest side an image may have, in pixels (scripts and the command line).
constexpr int kMaxImageSide = 8192;
// Pixels × MSAA samples of one image: 4096x2048 with 4x MSAA, or 8192x4096 without.
constexpr long long kMaxImageSamples = 1LL << 25;
// The frame rates an animation or motion may have: 0 < fps <= kMaxFps.
constexpr double kMaxFps = 1000;
// Frames of one animation: core::kMaxFrames (core/motion/timeline.hpp).
// The glyph height of labels and captions, in pixels.
constexpr double kMaxLabelPixels = 256;
// Nesting of blocks and parentheses in a script.
constexpr int kMaxNesting = 200;
// Bytes of one string value of a script.
constexpr std::size_t kMaxStringBytes = 1 << 20;
// Bytes of a script, an included file or a knot code file read.
constexpr std::size_t kMaxScriptBytes = 16 << 20;
// Bytes of a knot table read (core/codes/knot_table.hpp: kMaxTableBytes).

// The defaults a GIF written alone gets when neither its size nor its frame rate was
// given (app/exec/session.cpp): a web size, 640 pixels wide at 15 frames a second.
constexpr int kWebGifWidth = 640;
constexpr double kWebGifFps = 15;
// The longest title, in bytes (title "TEXT", --title).
constexpr std::size_t kMaxTitleBytes = 512;
// Checks a title: at most kMaxTitleBytes.
core::Result<void> checkTitle(const std::string& title);

// Parses #rgb, #rrggbb, #rrggbbaa, bare rrggbb or rrggbbaa, or a colour name (black,
// white, red, …).
std::optional<render::Color> parseColour(std::string_view text);
// The colour names parseColour knows.
const std::vector<std::string>& colourNames();

// A whole token read as a finite number ("3", "-0.5", "1e3"); nothing else.
std::optional<double> parseNumber(std::string_view text);
// A whole token read as an integer in [lo, hi].
std::optional<long> parseInteger(std::string_view text, long lo, long hi);

// An image size.
struct ImageSize {
  int width = 0;
  int height = 0;
};
// Parses "WxH" (each side 1 … kMaxImageSide); an input error saying what is wrong.
core::Result<ImageSize> parseImageSize(std::string_view text);
// Checks one side of an image (1 … kMaxImageSide); `what` names it in the message.
core::Result<int> checkImageSide(double side, const std::string& what);

// Checks an MSAA sample count: 0 or 1 (none), 2, 4, 8 or 16; returns 1 for 0.
core::Result<int> checkSamples(long samples);

// Checks a frame rate: 0 < fps <= kMaxFps.
core::Result<double> checkFps(double fps);

// Checks an image's size with its samples against kMaxImageSamples.
core::Result<void> checkImageBudget(int width, int height, int samples);

// Checks a label size: 0 < pixels <= kMaxLabelPixels.
core::Result<double> checkLabelSize(double pixels);
// Checks a diagram stroke width (style stroke=W, --stroke-width W): positive, finite.
core::Result<double> checkStrokeWidth(double width);

// Quoting user text in messages: core::shown (core/base/result.hpp).
using core::shown;

}  // namespace knot::app
