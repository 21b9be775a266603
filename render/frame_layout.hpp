#pragma once
// Text bands above and below a picture: a title in a band at the top, captions in a band
// at the bottom, so that no text ever lies over the rope (docs/animation.md, "Captions
// and titles"). The picture is drawn for the space between the bands, and the bands are
// plain text on a lightly tinted background. Stills (a title) and animations (a title
// and captions) are laid out alike.

#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace knot::render {

class Renderer;

// One line of a band: its text, glyph size (pixels) and colour.
struct BandLine {
  std::string text;
  float pixelSize = 18;
  Color color = Color::hex(0x1b1b1b);
  bool operator==(const BandLine& o) const {
    return text == o.text && pixelSize == o.pixelSize && color == o.color;
  }
};

// `text` broken at spaces into lines of at most `width` pixels in the renderer's font at
// `pixelSize`; if that takes more than `maxLines` lines, the size shrinks (by tenths, down
// to 8 px) until it fits. A word wider than `width` keeps a line of its own.
struct WrappedText {
  std::vector<std::string> lines;
  float pixelSize = 18;
};
core::Result<WrappedText> wrapText(const std::string& text, float pixelSize, int width, int maxLines = 3);

// The glyph size of captions in a frame `height` pixels tall: height / 20, at least 12.
float captionPixels(int height);
// The glyph size of a title: 1.3 times the captions'.
float titlePixels(int height);

// The height in pixels of a band holding `lines` lines of `pixelSize` glyphs (0 for none).
int bandHeight(int lines, float pixelSize);

// The colour of a band on a `background`: the background, a shade darker.
Color bandColor(const Color& background);

// A band image of width × height: its lines centred, one under the other, in the middle
// of the band, on bandColor(background).
core::Result<Image> renderBand(Renderer& renderer, int width, int height, const std::vector<BandLine>& lines,
                               const Color& background, int samples);

// The images one under the other (each as wide as the first), top first.
Image stackImages(const std::vector<const Image*>& parts);

}  // namespace knot::render
