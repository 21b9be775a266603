#include "app/exec/values.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace knot::app {

using core::Error;
using core::Result;

namespace {

struct NamedColour {
  const char* name;
  unsigned rgb;
};

const NamedColour kColours[] = {
    {"black", 0x000000},  {"white", 0xffffff},  {"grey", 0x808080},     {"gray", 0x808080},
    {"lightgrey", 0xd3d3d3}, {"darkgrey", 0x404040}, {"red", 0xd62728}, {"green", 0x2ca02c},
    {"blue", 0x1f77b4},   {"orange", 0xff7f0e}, {"purple", 0x9467bd},   {"brown", 0x8c564b},
    {"pink", 0xe377c2},   {"olive", 0xbcbd22},  {"cyan", 0x17becf},     {"yellow", 0xffd700},
    {"magenta", 0xff00ff}, {"navy", 0x1b2a49},  {"cream", 0xfaf6ec},    {"rope", 0xc8553d},
};

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The colour of hex digits h (3, 4, 6 or 8 of them).
std::optional<render::Color> hexColour(std::string_view h) {
  for (char c : h)
    if (hexDigit(c) < 0) return std::nullopt;
  std::vector<int> comps;
  if (h.size() == 3 || h.size() == 4) {
    for (char c : h) comps.push_back(hexDigit(c) * 17);
  } else if (h.size() == 6 || h.size() == 8) {
    for (std::size_t i = 0; i < h.size(); i += 2) comps.push_back(hexDigit(h[i]) * 16 + hexDigit(h[i + 1]));
  } else {
    return std::nullopt;
  }
  if (comps.size() == 3) comps.push_back(255);
  return render::Color{comps[0] / 255.0f, comps[1] / 255.0f, comps[2] / 255.0f, comps[3] / 255.0f};
}

}  // namespace

const std::vector<std::string>& colourNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& c : kColours) n.push_back(c.name);
    return n;
  }();
  return names;
}

std::optional<render::Color> parseColour(std::string_view text) {
  if (!text.empty() && text[0] == '#') return hexColour(text.substr(1));
  for (const auto& c : kColours)
    if (text == c.name) return render::Color::hex(c.rgb);
  // Bare digits: only the long forms, so that a short word is never read as a colour.
  if (text.size() == 6 || text.size() == 8) return hexColour(text);
  return std::nullopt;
}

std::optional<double> parseNumber(std::string_view text) {
  if (text.empty() || text.size() > 64 || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  // strtod also reads hexadecimal floats, infinities and NaN: numbers are decimal here.
  for (char c : s)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E'))
      return std::nullopt;
  return v;
}

std::optional<long> parseInteger(std::string_view text, long lo, long hi) {
  const auto v = parseNumber(text);
  if (!v || *v != std::floor(*v) || *v < static_cast<double>(lo) || *v > static_cast<double>(hi)) return std::nullopt;
  return static_cast<long>(*v);
}

Result<int> checkImageSide(double side, const std::string& what) {
  if (!(side >= 1 && side <= kMaxImageSide) || side != std::floor(side))
    return Error::input(what + " must be a whole number of pixels from 1 to " + std::to_string(kMaxImageSide));
  return static_cast<int>(side);
}

Result<ImageSize> parseImageSize(std::string_view text) {
  const auto x = text.find_first_of("xX");
  const std::string shown(text.substr(0, 40));
  if (x == std::string_view::npos)
    return Error::input("the size must be WIDTHxHEIGHT, e.g. 1280x720, not '" + shown + "'");
  const auto w = parseNumber(text.substr(0, x)), h = parseNumber(text.substr(x + 1));
  if (!w || !h) return Error::input("the size must be WIDTHxHEIGHT, e.g. 1280x720, not '" + shown + "'");
  auto width = checkImageSide(*w, "the width");
  if (!width) return width.error();
  auto height = checkImageSide(*h, "the height");
  if (!height) return height.error();
  return ImageSize{*width, *height};
}

Result<int> checkSamples(long n) {
  if (n == 0) n = 1;
  if (n != 1 && n != 2 && n != 4 && n != 8 && n != 16)
    return Error::input("MSAA takes 0 or 1 (off), 2, 4, 8 or 16 samples, not " + std::to_string(n));
  return static_cast<int>(n);
}

Result<void> checkImageBudget(int width, int height, int samples) {
  const long long need = static_cast<long long>(width) * height * std::max(1, samples);
  if (need > kMaxImageSamples)
    return Error::input("an image of " + std::to_string(width) + "x" + std::to_string(height) + " with " +
                        std::to_string(std::max(1, samples)) + " samples per pixel needs " + std::to_string(need) +
                        " samples, more than the limit of " + std::to_string(kMaxImageSamples) +
                        " (4096x2048 with 4x MSAA); make it smaller or lower msaa");
  return core::success();
}

Result<double> checkLabelSize(double pixels) {
  if (!(pixels > 0) || pixels > kMaxLabelPixels)
    return Error::input("the label size must be between 0 and " + std::to_string(int(kMaxLabelPixels)) +
                        " pixels, not " + shown(std::to_string(pixels)));
  return pixels;
}

Result<double> checkStrokeWidth(double width) {
  if (!(width > 0) || !std::isfinite(width))
    return Error::input("the stroke width must be a positive width in diagram units, not " +
                        shown(std::to_string(width)));
  return width;
}

Result<void> checkTitle(const std::string& title) {
  if (title.size() > kMaxTitleBytes)
    return Error::input("the title is " + std::to_string(title.size()) + " bytes long; at most " +
                        std::to_string(kMaxTitleBytes) + " fit");
  return core::success();
}

Result<double> checkFps(double fps) {
  if (!(fps > 0) || fps > kMaxFps || !std::isfinite(fps))
    return Error::input("fps must be between 0 and " + std::to_string(static_cast<int>(kMaxFps)));
  return fps;
}

}  // namespace knot::app
