#pragma once
// Text rasterised with FreeType into a glyph atlas (no GL here). The font is DejaVu Sans
// from the Debian package fonts-dejavu-core (path fixed at build time: KNOT_FONT_PATH).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace knot::render {

// The font file the renderer and the SVG export use.
std::string fontPath();
// The family name written into SVG files.
const char* fontFamily();

// A single-channel atlas of the printable ASCII and Latin-1 glyphs at one pixel size.
class FontAtlas {
 public:
  // Placement of one glyph in the atlas, in pixels.
  struct Glyph {
    int x = 0, y = 0, w = 0, h = 0;  // rectangle in the atlas (padding included)
    int left = 0, top = 0;           // bitmap offset from the pen (FreeType bearing minus padding)
    int advance = 0;                 // pen advance
  };
  // One textured quad of laid-out text, in pixels (y down) and atlas texels.
  struct Quad {
    float x0, y0, x1, y1, u0, v0, u1, v1;
  };

  // Rasterises the font at `pixelSize` (glyph em height in pixels).
  static core::Result<FontAtlas> build(const std::string& path, int pixelSize);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& alpha() const { return alpha_; }
  int pixelSize() const { return pixelSize_; }
  int capHeight() const { return capHeight_; }  // height of "H" in pixels
  // Width in pixels of a string (UTF-8).
  int textWidth(const std::string& text) const;
  // Quads for a string whose pen starts at (x, baseline).
  std::vector<Quad> layout(const std::string& text, int x, int baseline) const;

  static constexpr int kPadding = 4;  // free texels around each glyph (room for halos)

 private:
  int width_ = 0, height_ = 0, pixelSize_ = 0, capHeight_ = 0;
  std::vector<std::uint8_t> alpha_;
  std::map<char32_t, Glyph> glyphs_;
};

// Decodes UTF-8 into code points (invalid bytes become '?').
std::u32string decodeUtf8(const std::string& s);

}  // namespace knot::render
