#pragma once
// Golden images of the GL tests (tests/golden/DIR/NAME.png, each with a JSON sidecar
// naming the GL renderer, version, size and what drew it): exact, else within the layered
// tolerance of render/golden.hpp. KNOT_UPDATE_GOLDENS=missing|all writes goldens (and a
// missing sidecar); a missing golden fails with a candidate image to look at first.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/json.hpp"
#include "render/golden.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

namespace knot::test {

inline void checkGoldenImage(const std::string& dir, const std::string& name, const render::Image& actual,
                             const std::string& command) {
  namespace fs = std::filesystem;
  const std::string golden = std::string(KNOT_SOURCE_DIR) + "/tests/golden/" + dir + "/" + name + ".png";
  const char* env = std::getenv("KNOT_UPDATE_GOLDENS");
  const std::string mode = env ? env : "none";
  const fs::path out = fs::current_path() / "golden-out";
  fs::create_directories(out);
  auto writeSidecar = [&] {
    auto renderer = render::Renderer::create(render::GlBackend::OSMesa);
    ASSERT_TRUE(renderer.ok());
    core::Json j = core::Json::object();
    j.set("gl_renderer", (*renderer)->info().glRenderer);
    j.set("gl_version", (*renderer)->info().glVersion);
    j.set("width", actual.width);
    j.set("height", actual.height);
    j.set("msaa", 4);
    j.set("command", command);
    std::ofstream(fs::path(golden).replace_extension(".json")) << j.dump() << '\n';
  };
  auto writeGolden = [&] {
    fs::create_directories(fs::path(golden).parent_path());
    ASSERT_TRUE(render::writePng(actual, golden).ok());
    writeSidecar();
  };
  const bool sidecar = fs::exists(fs::path(golden).replace_extension(".json"));
  if (fs::exists(golden) && !sidecar && (mode == "missing" || mode == "all")) writeSidecar();
  if (!fs::exists(golden)) {
    if (mode == "missing" || mode == "all") return writeGolden();
    const std::string cand = (out / (name + ".candidate.png")).string();
    ASSERT_TRUE(render::writePng(actual, cand).ok());
    FAIL() << "no golden " << golden << "; candidate written to " << cand
           << " (look at it, then KNOT_UPDATE_GOLDENS=missing to accept)";
  }
  auto expected = render::readPng(golden);
  ASSERT_TRUE(expected.ok()) << expected.error().message;
  const render::GoldenComparison c = render::compareImages(actual, *expected);
  if (c.exact) return;
  if (mode == "all") return writeGolden();
  if (!c.withinTolerance) {
    render::writePng(actual, (out / (name + ".actual.png")).string()).ok();
    render::writePng(*expected, (out / (name + ".expected.png")).string()).ok();
    render::writePng(render::diffImage(actual, *expected), (out / (name + ".diff.png")).string()).ok();
    FAIL() << name << ": " << c.summary << "; actual, expected and diff images in " << out.string();
  }
}

// A keyframe of an animation test (tests/golden/animate/).
inline void checkAnimationGolden(const std::string& name, const render::Image& actual, const std::string& command) {
  checkGoldenImage("animate", name, actual, command);
}

}  // namespace knot::test
