#include "render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>

namespace knot::render {

std::string fontPath() { return KNOT_FONT_PATH; }
const char* fontFamily() { return "DejaVu Sans"; }

std::u32string decodeUtf8(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) {
      out.push_back(U'?');
      ++i;
      continue;
    }
    char32_t cp = n == 1 ? c : c & (0x7f >> n);
    bool ok = true;
    for (int k = 1; k < n; ++k) {
      const unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc >> 6) != 2) ok = false;
      cp = (cp << 6) | (cc & 0x3f);
    }
    out.push_back(ok ? cp : U'?');
    i += ok ? n : 1;
  }
  return out;
}

core::Result<FontAtlas> FontAtlas::build(const std::string& path, int pixelSize) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib)) return core::Error::runtime("font: FreeType could not start");
  FT_Face face = nullptr;
  if (FT_New_Face(lib, path.c_str(), 0, &face)) {
    FT_Done_FreeType(lib);
    return core::Error::runtime("font: cannot open '" + path + "' (install the Debian package fonts-dejavu-core)");
  }
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixelSize));
  FontAtlas atlas;
  atlas.pixelSize_ = pixelSize;
  std::vector<char32_t> codes;
  for (char32_t c = 32; c < 127; ++c) codes.push_back(c);
  for (char32_t c = 160; c < 256; ++c) codes.push_back(c);
  // Shelf packing into a fixed-width atlas.
  const int pad = kPadding;
  atlas.width_ = 512;
  struct Bitmap {
    char32_t code;
    Glyph g;
    std::vector<std::uint8_t> pixels;
  };
  std::vector<Bitmap> bitmaps;
  int x = 0, y = 0, shelf = 0;
  for (char32_t c : codes) {
    if (FT_Load_Char(face, c, FT_LOAD_RENDER)) continue;
    const FT_GlyphSlot s = face->glyph;
    Bitmap b;
    b.code = c;
    b.g.w = static_cast<int>(s->bitmap.width) + 2 * pad;
    b.g.h = static_cast<int>(s->bitmap.rows) + 2 * pad;
    b.g.left = s->bitmap_left - pad;
    b.g.top = s->bitmap_top + pad;
    b.g.advance = static_cast<int>(s->advance.x >> 6);
    b.pixels.assign(std::size_t(b.g.w) * b.g.h, 0);
    for (unsigned r = 0; r < s->bitmap.rows; ++r)
      for (unsigned q = 0; q < s->bitmap.width; ++q)
        b.pixels[std::size_t(r + pad) * b.g.w + q + pad] = s->bitmap.buffer[r * s->bitmap.pitch + q];
    if (x + b.g.w > atlas.width_) {
      x = 0;
      y += shelf;
      shelf = 0;
    }
    b.g.x = x;
    b.g.y = y;
    x += b.g.w;
    shelf = std::max(shelf, b.g.h);
    if (c == U'H') atlas.capHeight_ = static_cast<int>(s->bitmap.rows);
    bitmaps.push_back(std::move(b));
  }
  FT_Done_Face(face);
  FT_Done_FreeType(lib);
  int h = 1;
  while (h < y + shelf) h *= 2;
  atlas.height_ = h;
  atlas.alpha_.assign(std::size_t(atlas.width_) * h, 0);
  for (const Bitmap& b : bitmaps) {
    for (int r = 0; r < b.g.h; ++r)
      std::copy_n(b.pixels.begin() + std::ptrdiff_t(r) * b.g.w, b.g.w,
                  atlas.alpha_.begin() + std::ptrdiff_t(b.g.y + r) * atlas.width_ + b.g.x);
    atlas.glyphs_[b.code] = b.g;
  }
  if (atlas.capHeight_ == 0) atlas.capHeight_ = pixelSize * 7 / 10;
  return atlas;
}

int FontAtlas::textWidth(const std::string& text) const {
  int w = 0;
  for (char32_t c : decodeUtf8(text)) {
    auto it = glyphs_.find(c);
    if (it == glyphs_.end()) it = glyphs_.find(U'?');
    if (it != glyphs_.end()) w += it->second.advance;
  }
  return w;
}

std::vector<FontAtlas::Quad> FontAtlas::layout(const std::string& text, int x, int baseline) const {
  std::vector<Quad> quads;
  int pen = x;
  for (char32_t c : decodeUtf8(text)) {
    auto it = glyphs_.find(c);
    if (it == glyphs_.end()) it = glyphs_.find(U'?');
    if (it == glyphs_.end()) continue;
    const Glyph& g = it->second;
    const float x0 = float(pen + g.left), y0 = float(baseline - g.top);
    quads.push_back({x0, y0, x0 + g.w, y0 + g.h, float(g.x) / width_, float(g.y) / height_,
                     float(g.x + g.w) / width_, float(g.y + g.h) / height_});
    pen += g.advance;
  }
  return quads;
}

}  // namespace knot::render
