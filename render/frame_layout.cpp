#include "render/frame_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>

#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/text.hpp"

namespace knot::render {

using core::Result;

namespace {

// The atlas of one glyph size, built once per process (widths only depend on the size).
Result<const FontAtlas*> measuringAtlas(int pixelSize) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<FontAtlas>> atlases;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = atlases.find(pixelSize);
  if (it != atlases.end()) return it->second.get();
  auto atlas = FontAtlas::build(fontPath(), pixelSize);
  if (!atlas) return atlas.error();
  return atlases.emplace(pixelSize, std::make_unique<FontAtlas>(std::move(atlas).value())).first->second.get();
}

// The glyph size a label of `pixelSize` is drawn at (frame assembly rounds it so).
int drawnSize(float pixelSize) { return std::max(6, int(std::lround(pixelSize))); }

}  // namespace

Result<WrappedText> wrapText(const std::string& text, float pixelSize, int width, int maxLines) {
  std::vector<std::string> words;
  std::string word;
  for (char c : text) {
    if (c == ' ' || c == '\n') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(word);
  WrappedText out;
  out.pixelSize = pixelSize;
  if (words.empty()) return out;
  for (;;) {
    auto atlas = measuringAtlas(drawnSize(out.pixelSize));
    if (!atlas) return atlas.error();
    out.lines.clear();
    std::string line;
    for (const std::string& w : words) {
      const std::string longer = line.empty() ? w : line + " " + w;
      if (!line.empty() && (*atlas)->textWidth(longer) > width) {
        out.lines.push_back(line);
        line = w;
      } else {
        line = longer;
      }
    }
    out.lines.push_back(line);
    bool fits = int(out.lines.size()) <= std::max(1, maxLines);
    for (const std::string& l : out.lines) fits = fits && (*atlas)->textWidth(l) <= width;
    if (fits || out.pixelSize <= 8.0f) return out;
    out.pixelSize = std::max(8.0f, out.pixelSize * 0.9f);
  }
}

float captionPixels(int height) { return std::max(12.0f, height / 20.0f); }

float titlePixels(int height) { return 1.3f * captionPixels(height); }

int bandHeight(int lines, float pixelSize) {
  if (lines <= 0) return 0;
  return int(std::ceil(pixelSize * (1.3f * float(lines) + 0.9f)));
}

Color bandColor(const Color& background) {
  Color c = mixColor(background, Color::hex(0x1b1b1b), 0.05);
  c.a = background.a;
  return c;
}

Result<Image> renderBand(Renderer& renderer, int width, int height, const std::vector<BandLine>& lines,
                         const Color& background, int samples) {
  Scene scene;
  scene.root.name = "band";
  LabelsNode labels;
  labels.screen = true;
  float total = 0;
  for (const BandLine& l : lines) total += 1.3f * l.pixelSize;
  float y = 0.5f * (float(height) - total);
  for (const BandLine& l : lines) {
    Label label;
    label.text = l.text;
    label.pixelSize = l.pixelSize;
    label.color = l.color;
    label.position = Eigen::Vector3d(width / 2.0, y + 0.65 * l.pixelSize, 0);
    labels.labels.push_back(label);
    y += 1.3f * l.pixelSize;
  }
  scene.root.add(makeNode("band-text", labels));
  RenderSettings rs;
  rs.width = width;
  rs.height = height;
  rs.background = bandColor(background);
  rs.samples = samples;
  return renderer.render(scene, Camera{}, rs);
}

Image stackImages(const std::vector<const Image*>& parts) {
  int width = 0, height = 0;
  for (const Image* p : parts) {
    if (!p) continue;
    if (width == 0) width = p->width;
    height += p->height;
  }
  Image out(width, height);
  int y = 0;
  for (const Image* p : parts) {
    if (!p) continue;
    blitImage(out, *p, 0, y);
    y += p->height;
  }
  return out;
}

}  // namespace knot::render
