// Renderer tests that need a GL context (ctest label "gl").
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <string>
#include <thread>

#include "render/camera.hpp"
#include "render/diagram_geometry.hpp"
#include "render/frame_assembly.hpp"
#include "render/gl_context.hpp"
#include "render/gl_functions.hpp"
#include "render/render_backend.hpp"
#include "render/scene_spec.hpp"
#include "render/views.hpp"
#include "gl_support.hpp"
#include "support/scoped_env.hpp"
#include "test_scenes.hpp"

namespace knot::render {
namespace {

bool near(const std::uint8_t* p, const Color& c, int tol) {
  auto ch = [](float v) { return int(std::lround(v * 255)); };
  return std::abs(p[0] - ch(c.r)) <= tol && std::abs(p[1] - ch(c.g)) <= tol && std::abs(p[2] - ch(c.b)) <= tol;
}

TEST(RendererGLTest, EveryShaderProgramCompilesAndLinks) {
  Renderer& r = test::sharedRenderer();
  EXPECT_NE(r.info().glVersion.find("Core Profile"), std::string::npos) << r.info().glVersion;
  EXPECT_GE(r.info().maxSamples, 4);
  auto ctx = createGlContext(GlBackend::OSMesa);
  ASSERT_TRUE(ctx.ok()) << ctx.error().message;
  ASSERT_TRUE(ctx.value()->prepare(8, 8).ok());
  for (const std::string& name : shaderProgramNames()) {
    auto prog = buildProgram(*ctx.value(), name);
    EXPECT_TRUE(prog.ok()) << name << ": " << (prog.ok() ? "" : prog.error().message);
  }
  EXPECT_EQ(r.programNames().size(), shaderProgramNames().size());
  auto missing = buildProgram(*ctx.value(), "no-such-program");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no-such-program.vert"), std::string::npos);
}

// The shadow lookup is compiled out of the plain mesh program, not switched off by a
// uniform: llvmpipe runs both sides of a branch, so a switched-off lookup was still paid
// by every frame without shadows (which were slower than frames with them).
TEST(RendererGLTest, ThePlainMeshProgramHasNoShadowLookupAndItsShadowedVariantHasOne) {
  auto ctx = createGlContext(GlBackend::OSMesa);
  ASSERT_TRUE(ctx.ok()) << ctx.error().message;
  ASSERT_TRUE(ctx.value()->prepare(8, 8).ok());
  const GlFunctions& gl = ctx.value()->gl();
  auto plain = buildProgram(*ctx.value(), "mesh");
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  auto shadowed = buildProgram(*ctx.value(), "mesh", "#define KB_SHADOWS 1\n");
  ASSERT_TRUE(shadowed.ok()) << shadowed.error().message;
  // The variant that looks the shadow up at each vertex (DrawMesh::vertexShadows).
  auto atVertices = buildProgram(*ctx.value(), "mesh", "#define KB_SHADOWS 2\n");
  ASSERT_TRUE(atVertices.ok()) << atVertices.error().message;
  for (const char* uniform : {"u_shadowMap", "u_lightViewProjection"}) {
    EXPECT_EQ(gl.GetUniformLocation(plain.value(), uniform), -1) << uniform;
    EXPECT_NE(gl.GetUniformLocation(shadowed.value(), uniform), -1) << uniform;
    EXPECT_NE(gl.GetUniformLocation(atVertices.value(), uniform), -1) << uniform;
  }
  gl.DeleteProgram(atVertices.value());
  EXPECT_EQ(gl.GetUniformLocation(plain.value(), "u_shadows"), -1);  // no switch left
  EXPECT_NE(gl.GetUniformLocation(plain.value(), "u_keyDirection"), -1);
  gl.DeleteProgram(plain.value());
  gl.DeleteProgram(shadowed.value());
}

TEST(RendererGLTest, LiftViewHasBackgroundCornersRopeColoursAndTheRequestedSize) {
  SceneSpec o;
  o.width = 320;
  o.height = 200;
  o.style.background = Color::hex(0xe8f0ff);
  o.parts[ScenePart::Grid] = false;
  o.parts[ScenePart::Fingers] = false;
  const core::Diagram d = test::overhandDiagram();
  const core::Lift l = test::simpleLift(d, 0.5);
  const core::BuildResult b = test::built(d, l);
  auto img = renderScene(test::sharedRenderer(), {b, std::nullopt}, o);
  ASSERT_TRUE(img.ok()) << img.error().message;
  ASSERT_EQ(img->width, 320);
  ASSERT_EQ(img->height, 200);
  ASSERT_EQ(img->rgba.size(), 320u * 200 * 4);
  for (auto [x, y] : {std::pair{0, 0}, {319, 0}, {0, 199}, {319, 199}})
    EXPECT_TRUE(near(img->at(x, y), *o.style.background, 0)) << x << "," << y;
  // The rope runs from blue to red: both ends of the gradient are on screen, shaded (more
  // than one brightness level of each).
  int blue = 0, red = 0, lightBlue = 0, darkBlue = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 320; ++x) {
      const std::uint8_t* p = img->at(x, y);
      if (p[2] > p[0] + 60 && p[2] > p[1] + 20) {
        ++blue;
        (p[2] > 200 ? lightBlue : darkBlue) += p[2] > 200 || p[2] < 150;
      }
      if (p[0] > p[2] + 60 && p[0] > p[1] + 60) ++red;
    }
  EXPECT_GT(blue, 100);
  EXPECT_GT(red, 100);
  EXPECT_GT(lightBlue, 5);
  EXPECT_GT(darkBlue, 5);
}

TEST(RendererGLTest, FixturesAreDrawn) {
  // A post and a rod (the weaving and untangling fixtures) in a colour nothing else has.
  Scene s;
  FixturesNode fx;
  fx.posts.push_back(Post{Eigen::Vector3d(-0.5, 0, 0), 1.0, 0.08});
  fx.rods.push_back(Rod{Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(1, 0, 0.5), 0.05});
  Material m;
  m.color = Color::hex(0x20c020);
  s.root.add(makeNode("fixtures", fx, m));
  Camera c;
  c.azimuthDeg = -90;
  c.elevationDeg = 10;
  c = fitToScene(c, s, 160.0 / 120);
  RenderSettings rs;
  rs.width = 160;
  rs.height = 120;
  auto img = test::sharedRenderer().render(s, c, rs);
  ASSERT_TRUE(img.ok()) << img.error().message;
  // Green in the left half (the post stands at x = -0.5) and in the right half (the rod).
  int left = 0, right = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) {
      const std::uint8_t* p = img->at(x, y);
      if (p[1] > p[0] + 50 && p[1] > p[2] + 50) ++(x < 60 ? left : right);
    }
  EXPECT_GT(left, 40);
  EXPECT_GT(right, 40);
  // Hidden, they are not drawn.
  s.root.children[0].visible = false;
  auto none = test::sharedRenderer().render(s, c, rs);
  ASSERT_TRUE(none.ok());
  int green = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) green += none->at(x, y)[1] > none->at(x, y)[0] + 50;
  EXPECT_EQ(green, 0);
}

TEST(RendererGLTest, DiagramShowsGapsAtUnderCrossings) {
  ViewOptions o;
  o.width = 640;
  o.height = 480;
  o.diagramStyle.crossingLabels = false;
  const core::Diagram d = test::overhandDiagram();
  const Scene s = diagramScene(d, o);
  const Camera cam = diagramCamera(s, o, 640.0 / 480.0);
  RenderSettings rs;
  rs.width = 640;
  rs.height = 480;
  auto img = test::sharedRenderer().render(s, cam, rs);
  ASSERT_TRUE(img.ok()) << img.error().message;
  const Eigen::Matrix4d vp = cam.projectionMatrix(640.0 / 480.0, 10) * cam.viewMatrix();
  const double w = diagramStrokeWidth(d, o.diagramStyle);
  auto px = [&](const Eigen::Vector2d& p) {
    const auto q = projectToPixels(vp, Eigen::Vector3d(p.x(), p.y(), 0), 640, 480);
    return img->at(int(q.x()), int(q.y()));
  };
  const Color ink = o.diagramStyle.strokeColor, paper = o.background;
  for (std::size_t i = 0; i < d.code.size(); ++i) {
    const std::size_t v = d.passes[i].segment;
    // A point one stroke width from the crossing along this strand.
    const Eigen::Vector2d c = d.vertices[v], dir = (d.vertices[v + 1] - c).normalized();
    const Eigen::Vector2d probe = c + dir * 1.0 * w;
    EXPECT_TRUE(near(px(c), ink, 40)) << "crossing of pass " << i << " is drawn";
    if (d.code[i].over)
      EXPECT_TRUE(near(px(probe), ink, 40)) << "over strand continues at pass " << i;
    else
      EXPECT_TRUE(near(px(probe), paper, 40)) << "under strand has a gap at pass " << i;
  }
}

TEST(RendererGLTest, SameSceneGivesIdenticalBytes) {
  SceneSpec o;
  o.width = 256;
  o.height = 160;
  o.view = View::Both;
  const core::Diagram d = test::overhandDiagram();
  const core::Lift l = test::simpleLift(d, 0.5);
  const core::BuildResult built = test::built(d, l);
  auto a = renderScene(test::sharedRenderer(), {built, std::nullopt}, o);
  auto b = renderScene(test::sharedRenderer(), {built, std::nullopt}, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->rgba, b->rgba);
}

TEST(RendererGLTest, MeshesKeptUploadedChangeNoPixel) {
  // The overhand's lift with fingertips, a post and a rod, shadows on, from afar and from
  // close up: the same bytes whether the meshes were uploaded for this frame (a fresh
  // renderer) or kept uploaded from the frames before (the same meshes drawn again, and
  // after a frame of other meshes).
  SceneSpec o;
  o.width = 480;
  o.height = 270;
  o.style.shadows = true;
  const core::Diagram d = test::overhandDiagram();
  const core::Lift l = test::simpleLift(d, 0.5);
  const core::BuildResult built = test::built(d, l);
  Scene s = buildScene({built, std::nullopt}, o, View::Lift);
  FixturesNode fx;
  fx.posts.push_back({Eigen::Vector3d(0.2, 0.1, 0), 0.6, 0.05});
  fx.rods.push_back({Eigen::Vector3d(-0.5, -0.4, 0.3), Eigen::Vector3d(0.6, 0.5, 0.4), 0.03});
  s.root.add(makeNode("fixtures", fx));
  const Camera far = sceneCamera(s, o, View::Lift, 480.0 / 270);
  Camera close = far;
  close.distance *= 0.35;
  RenderSettings rs;
  rs.width = 480;
  rs.height = 270;
  Scene other = s;
  other.root.children.pop_back();  // without the fixtures: their mesh leaves the cache
  for (const Camera& cam : {far, close}) {
    Renderer& r = test::sharedRenderer();
    auto a = r.render(s, cam, rs);
    auto b = r.render(s, cam, rs);  // the meshes of `a`, kept uploaded
    ASSERT_TRUE(r.render(other, cam, rs).ok());
    auto c = r.render(s, cam, rs);  // the fixtures uploaded again, the rest kept
    auto fresh = Renderer::create(GlBackend::OSMesa);
    ASSERT_TRUE(fresh.ok()) << fresh.error().message;
    auto d = (*fresh)->render(s, cam, rs);  // uploaded for this frame
    ASSERT_TRUE(a.ok() && b.ok() && c.ok() && d.ok());
    EXPECT_EQ(a->rgba, d->rgba) << "camera distance " << cam.distance;
    EXPECT_EQ(b->rgba, d->rgba);
    EXPECT_EQ(c->rgba, d->rgba);
  }
}

// A straight rope `height` above a grid at z = 0, with shadows, seen from above.
Scene ropeOverGround(double height, bool shadows, bool outline = false) {
  Scene s;
  RopeNode rope;
  rope.points = {Eigen::Vector3d(-1, 0, height), Eigen::Vector3d(1, 0, height)};
  rope.radius = 0.05;
  rope.gradient = false;
  s.root.add(makeNode("rope", rope, Material{}));
  GridNode g;
  g.halfExtent = 2;
  g.spacing = 0.5;
  s.root.add(makeNode("grid", g));
  s.effects.shadows = shadows;
  s.effects.outline = outline;
  return s;
}

// The largest difference of two pixels' red, green and blue.
int channelDelta(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a[k]) - int(b[k])));
  return d;
}

// Marks in a W×H mask the pixels within `reach` of (x, y), across and down.
void markAround(std::vector<char>& mask, int W, int H, int x, int y, int reach) {
  for (int v = std::max(y - reach, 0); v <= std::min(y + reach, H - 1); ++v)
    for (int u = std::max(x - reach, 0); u <= std::min(x + reach, W - 1); ++u) mask[std::size_t(v) * W + u] = 1;
}

// How much darker the ground gets with shadows: the largest drop in grey level from
// `plain` to `shadowed` over the pixels that are ground or grid in `plain` (grey, light).
int shadowDepth(const Image& plain, const Image& shadowed) {
  int most = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x) {
      const std::uint8_t* p = plain.at(x, y);
      if (std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 12 || p[0] < 150) continue;
      most = std::max(most, int(p[0]) - int(shadowed.at(x, y)[0]));
    }
  return most;
}

TEST(RendererGLTest, ShadowsFallOnTheGroundDarkerWhereTheRopeIsCloseAndTheSameEveryTime) {
  Camera cam;
  cam.elevationDeg = 60;
  cam.azimuthDeg = -90;
  cam.target = Eigen::Vector3d::Zero();
  RenderSettings rs;
  rs.width = 320;
  rs.height = 200;
  Renderer& r = test::sharedRenderer();
  const Camera c = fitToScene(cam, ropeOverGround(0.1, false), 1.6);
  auto plain = r.render(ropeOverGround(0.1, false), c, rs);
  auto low = r.render(ropeOverGround(0.1, true), c, rs);
  auto lowAgain = r.render(ropeOverGround(0.1, true), c, rs);
  auto high = r.render(ropeOverGround(0.6, true), c, rs);
  ASSERT_TRUE(plain.ok() && low.ok() && lowAgain.ok() && high.ok());
  // The ground darkens under a shadow, more where the rope is near it (contact
  // darkening) than where the same rope is high above it.
  auto plainHigh = r.render(ropeOverGround(0.6, false), c, rs);
  ASSERT_TRUE(plainHigh.ok());
  const int nearGround = shadowDepth(*plain, *low), above = shadowDepth(*plainHigh, *high);
  std::cout << "shadow depth: " << nearGround << " grey levels with the rope near the ground, " << above
            << " high above it\n";
  EXPECT_GT(nearGround, 60);
  EXPECT_GT(above, 20);
  EXPECT_GT(nearGround, above + 10);
  // Deterministic: fixed taps, no noise.
  EXPECT_EQ(low->rgba, lowAgain->rgba);
  // Where the rope is not, and far from its shadow, the ground is the same with and
  // without shadows (the corners).
  for (auto [x, y] : {std::pair{2, 2}, {317, 2}})
    for (int k = 0; k < 3; ++k) EXPECT_EQ(low->at(x, y)[k], plain->at(x, y)[k]) << x << "," << y;
}

TEST(RendererGLTest, TheGroundsShadowLayerMatchesShadowsTakenAtEveryPixel) {
  // A rope wide on screen (its shadows shaded at half the resolution, then read back
  // filtered) drawn both ways: the two pictures differ only by the filtering, by a few
  // grey levels, and where no shadow falls not at all (the layer's empty tiles are not
  // drawn, which leaves the same bytes as blending nothing).
  // Also at an odd size, where a texel of the layer covers a little less than two pixels.
  for (auto [width, height] : {std::pair{960, 540}, {961, 541}}) {
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    Camera cam;
    cam.elevationDeg = 40;
    cam.azimuthDeg = -70;
    RenderSettings rs;
    rs.width = width;
    rs.height = height;
    const Scene plainScene = ropeOverGround(0.15, false), shadowed = ropeOverGround(0.15, true);
    const Camera c = fitToScene(cam, plainScene, double(rs.width) / rs.height);
    FrameAssembler assembler;
    auto frame = assembler.assemble(shadowed, c, rs.width, rs.height);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    ASSERT_TRUE(frame->ground.has_value());
    ASSERT_EQ(frame->ground->layerScale, 2);
    auto backend = createGlBackend(GlBackend::OSMesa);
    ASSERT_TRUE(backend.ok()) << backend.error().message;
    auto layered = (*backend)->draw(*frame, rs);
    Frame everyPixel = *frame;
    everyPixel.ground->layerScale = 1;
    auto direct = (*backend)->draw(everyPixel, rs);
    auto plain = test::sharedRenderer().render(plainScene, c, rs);
    ASSERT_TRUE(layered.ok() && direct.ok() && plain.ok())
        << (!layered.ok() ? layered.error().message : !direct.ok() ? direct.error().message : plain.error().message);
    // In shadow: darker than without shadows when taken at every pixel. Near it: within
    // three pixels of such a pixel (the filter's reach at half the resolution).
    const int W = rs.width, H = rs.height;
    std::vector<char> inShadow(std::size_t(W) * H, 0), nearShadow(std::size_t(W) * H, 0);
    int shaded = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (direct->at(x, y)[0] != plain->at(x, y)[0]) {
          inShadow[std::size_t(y) * W + x] = 1;
          ++shaded;
          markAround(nearShadow, W, H, x, y, 3);
        }
    int differ = 0, most = 0, farDiffer = 0, far = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const int d = channelDelta(layered->at(x, y), direct->at(x, y));
        differ += d > 0;
        most = std::max(most, d);
        farDiffer += d > 0 && !nearShadow[std::size_t(y) * W + x];
        far += d > 20;
      }
    std::cout << "ground shadow layer against every pixel: " << differ << " of " << W * H
              << " pixels differ, by at most " << most << ", " << far << " by more than 20; " << shaded
              << " pixels in shadow\n";
    EXPECT_EQ(farDiffer, 0);
    EXPECT_GT(shaded, 5000);             // there is a shadow to compare
    // Only along the shadow's edge, where filtering moves it by a pixel: a tile of the layer
    // left out (32 by 32 pixels) would differ by the shadow's depth in every pixel.
    EXPECT_LE(most, 64);
    EXPECT_LT(far, 400);
  }
}

// The fingertips' shadows are looked up at their vertices and interpolated
// (DrawMesh::vertexShadows), the rope's at every pixel. Drawn both ways, the pictures
// differ only on the fingertips, by little on average, and the fingertips are as much in
// shadow either way. At 1280x720 the fingertips keep their full mesh; at 320x180 they
// have their coarsest level of detail.
TEST(RendererGLTest, FingertipShadowsLookedUpAtTheirVerticesMatchTheLookupAtEveryPixel) {
  auto backend = createGlBackend(GlBackend::OSMesa);
  ASSERT_TRUE(backend.ok()) << backend.error().message;
  for (auto [width, height] : {std::pair{1280, 720}, {320, 180}}) {
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    ViewOptions o;
    o.width = width;
    o.height = height;
    o.shadows = true;
    const Scene s = liftScene(test::simpleLift(test::roseDiagram(), 0.5), o);
    const Camera c = liftCamera(s, o, double(width) / height);
    RenderSettings rs;
    rs.width = width;
    rs.height = height;
    FrameAssembler assembler;
    auto frame = assembler.assemble(s, c, width, height);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    ASSERT_TRUE(frame->shadow.has_value());
    // The fingers, and only they, ask for the lookup at their vertices.
    int fingers = 0;
    for (const DrawMesh& dm : frame->lit) {
      EXPECT_EQ(dm.vertexShadows, dm.node == "fingers") << dm.node;
      fingers += dm.vertexShadows;
    }
    ASSERT_EQ(fingers, 1);
    Frame everyPixel = *frame;
    for (DrawMesh& dm : everyPixel.lit) dm.vertexShadows = false;
    Frame unshadowed = *frame;
    unshadowed.shadow.reset();
    Frame bare = unshadowed;  // without the fingers: where they cover the picture
    bare.lit.erase(std::remove_if(bare.lit.begin(), bare.lit.end(), [](const DrawMesh& dm) { return dm.vertexShadows; }),
                   bare.lit.end());
    auto atVertices = (*backend)->draw(*frame, rs);
    auto atPixels = (*backend)->draw(everyPixel, rs);
    auto plain = (*backend)->draw(unshadowed, rs);
    auto noFingers = (*backend)->draw(bare, rs);
    ASSERT_TRUE(atVertices.ok() && atPixels.ok() && plain.ok() && noFingers.ok());
    const int W = width, H = height;
    std::vector<char> finger(std::size_t(W) * H, 0), nearFinger(std::size_t(W) * H, 0);
    int fingerPixels = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (channelDelta(plain->at(x, y), noFingers->at(x, y)) > 0) {
          finger[std::size_t(y) * W + x] = 1;
          ++fingerPixels;
          markAround(nearFinger, W, H, x, y, 1);
        }
    int differ = 0, elsewhere = 0, shadedAtVertices = 0, shadedAtPixels = 0;
    long sum = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const std::size_t i = std::size_t(y) * W + x;
        const int d = channelDelta(atVertices->at(x, y), atPixels->at(x, y));
        differ += d > 0;
        elsewhere += d > 0 && !nearFinger[i];
        if (!finger[i]) continue;
        sum += d;
        shadedAtVertices += channelDelta(plain->at(x, y), atVertices->at(x, y)) > 16;
        shadedAtPixels += channelDelta(plain->at(x, y), atPixels->at(x, y)) > 16;
      }
    const double mean = double(sum) / std::max(fingerPixels, 1);
    std::cout << "fingertip shadows at the vertices against every pixel: " << differ << " pixels differ, "
              << elsewhere << " off the fingertips; mean difference " << mean << " over " << fingerPixels
              << " fingertip pixels; " << shadedAtVertices << " against " << shadedAtPixels
              << " fingertip pixels in shadow\n";
    EXPECT_EQ(elsewhere, 0);
    EXPECT_GT(fingerPixels, width * height / 400);  // there are fingertips to compare
    EXPECT_GT(shadedAtPixels, fingerPixels / 20);    // and shadows on them
    EXPECT_NEAR(shadedAtVertices, shadedAtPixels, 0.25 * shadedAtPixels);
    EXPECT_LT(mean, 3.0);
  }
}

TEST(RendererGLTest, TheOutlineDarkensTheRopesSilhouette) {
  Camera cam;
  cam.elevationDeg = 60;
  cam.azimuthDeg = -90;
  RenderSettings rs;
  rs.width = 320;
  rs.height = 200;
  Renderer& r = test::sharedRenderer();
  const Camera c = fitToScene(cam, ropeOverGround(0.3, false), 1.6);
  auto plain = r.render(ropeOverGround(0.3, false), c, rs);
  auto outlined = r.render(ropeOverGround(0.3, false, true), c, rs);
  ASSERT_TRUE(plain.ok() && outlined.ok());
  auto nearBlack = [](const Image& img) {
    int n = 0;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4)
      n += std::max({img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]}) < 60;
    return n;
  };
  // A 2 m rope across most of the width: its two silhouette edges, a pixel and more each.
  EXPECT_GT(nearBlack(*outlined), nearBlack(*plain) + 300);
}

TEST(RendererGLTest, EglBackendMatchesOSMesa) {
  auto egl = Renderer::create(GlBackend::EglSurfaceless);
  if (!egl) GTEST_SKIP() << "no EGL surfaceless context here: " << egl.error().message;
  SceneSpec o;
  o.width = 200;
  o.height = 120;
  const core::Diagram d = test::overhandDiagram();
  const core::Lift l = test::simpleLift(d, 0.5);
  const core::BuildResult built = test::built(d, l);
  auto a = renderScene(test::sharedRenderer(), {built, std::nullopt}, o);
  auto b = renderScene(*egl.value(), {built, std::nullopt}, o);
  ASSERT_TRUE(a.ok() && b.ok()) << (a.ok() ? b.error().message : a.error().message);
  EXPECT_EQ(a->rgba, b->rgba);  // same llvmpipe, same rows (top first)
}

TEST(RendererGLTest, ParallelTwinDrawsTheSamePixelsOnTheOtherBackEnd) {
  auto twin = test::sharedRenderer().parallelTwin();
  if (!twin) GTEST_SKIP() << "no twin here: " << twin.error().message;
  EXPECT_NE((*twin)->info().backend, test::sharedRenderer().info().backend);
  EXPECT_EQ((*twin)->info().glRenderer, test::sharedRenderer().info().glRenderer);
  SceneSpec o;
  o.width = 240;
  o.height = 136;
  o.style.shadows = true;  // the shadow map, the ground's layer and the 4x MSAA resolve
  const core::Diagram d = test::overhandDiagram();
  const core::BuildResult built = test::built(d, test::simpleLift(d, 0.5));
  auto a = renderScene(test::sharedRenderer(), {built, std::nullopt}, o);
  auto b = renderScene(**twin, {built, std::nullopt}, o);
  ASSERT_TRUE(a.ok() && b.ok()) << (a.ok() ? b.error().message : a.error().message);
  EXPECT_EQ(a->rgba, b->rgba);
  // And the twin's twin is on the first back end again.
  auto back = (*twin)->parallelTwin();
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ((*back)->info().backend, test::sharedRenderer().info().backend);
}

// The threads of this process (each one a folder of /proc/self/task).
long processThreads() {
  const std::filesystem::directory_iterator tasks("/proc/self/task");
  return long(std::distance(tasks, std::filesystem::directory_iterator{}));
}

TEST(TwinRasterizerThreadsTest, SetsNoRasterizerThreadsWhileItLivesAndLeavesAValueTheUserSet) {
  {
    const test::ScopedEnv unset("LP_NUM_THREADS", nullptr);
    {
      const TwinRasterizerThreads none;
      EXPECT_TRUE(none.active());
      ASSERT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
      EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");
    }
    EXPECT_EQ(std::getenv("LP_NUM_THREADS"), nullptr);
  }
  const test::ScopedEnv three("LP_NUM_THREADS", "3");
  {
    const TwinRasterizerThreads none;
    EXPECT_FALSE(none.active());
    EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "3");
  }
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "3");
}

// A twin made while the setting lives starts no rasterizer threads (llvmpipe starts one
// per core otherwise) and draws the same pixels as one made without it.
TEST(TwinRasterizerThreadsTest, ATwinMadeWhileItLivesStartsNoRasterizerThreadsAndDrawsTheSamePixels) {
  if (std::getenv("LP_NUM_THREADS")) GTEST_SKIP() << "LP_NUM_THREADS is set for this run";
  SceneSpec o;
  o.width = 240;
  o.height = 136;
  o.style.shadows = true;
  const core::Diagram d = test::overhandDiagram();
  const core::BuildResult built = test::built(d, test::simpleLift(d, 0.5));
  // The twin's back end opens its screen anew for each twin here: no other renderer of
  // that back end lives in this test.
  long startedWith = 0, startedWithout = 0;
  std::vector<std::uint8_t> with, without;
  for (bool setting : {false, true}) {
    std::optional<TwinRasterizerThreads> none;
    if (setting) none.emplace();
    const long threads = processThreads();
    auto twin = test::sharedRenderer().parallelTwin();
    if (!twin) GTEST_SKIP() << "no twin here: " << twin.error().message;
    auto img = renderScene(**twin, {built, std::nullopt}, o);
    ASSERT_TRUE(img.ok()) << img.error().message;
    (setting ? startedWith : startedWithout) = processThreads() - threads;
    (setting ? with : without) = img->rgba;
  }
  EXPECT_EQ(with, without);
  if (std::thread::hardware_concurrency() >= 2) {
    EXPECT_LE(startedWith + 2, startedWithout) << "with the setting " << startedWith << " threads, without "
                                               << startedWithout;
  }
  EXPECT_EQ(std::getenv("LP_NUM_THREADS"), nullptr);
}

// Tests of EGL renderers beside other renderers: skipped where no EGL surfaceless context
// can be made; each draws a small frame of the overhand's lift.
class EglRenderersGLTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (auto probe = Renderer::create(GlBackend::EglSurfaceless); !probe)
      GTEST_SKIP() << "no EGL surfaceless context here: " << probe.error().message;
    o.width = 160;
    o.height = 90;
  }
  core::Result<Image> draw(Renderer& r) const { return renderScene(r, {built, std::nullopt}, o); }

  SceneSpec o;
  const core::Diagram d = test::overhandDiagram();
  const core::BuildResult built = test::built(d, test::simpleLift(d, 0.5));
};

TEST_F(EglRenderersGLTest, RenderersOfBothBackEndsTakeTurnsInOneThread) {
  // Run as one process, the test binary failed the twin's test after this file's EGL test
  // (GL_INVALID_VALUE in glUseProgram): EGL did nothing when asked for the context it
  // believed current, though an OSMesa one had replaced it, so the EGL renderer's draws
  // went to the OSMesa context. An EGL renderer made and dropped, then another one taking
  // turns with an OSMesa renderer in the same thread, each frame in its own context.
  auto osmesa = Renderer::create(GlBackend::OSMesa);
  ASSERT_TRUE(osmesa.ok()) << osmesa.error().message;
  {
    auto first = Renderer::create(GlBackend::EglSurfaceless);
    ASSERT_TRUE(first.ok()) << first.error().message;
    auto a = draw(**osmesa);
    auto b = draw(**first);
    ASSERT_TRUE(a.ok() && b.ok()) << (a.ok() ? b.error().message : a.error().message);
  }
  auto egl = Renderer::create(GlBackend::EglSurfaceless);
  ASSERT_TRUE(egl.ok()) << egl.error().message;
  std::vector<std::uint8_t> first;
  for (int turn = 0; turn < 3; ++turn) {
    SCOPED_TRACE("turn " + std::to_string(turn));
    auto a = draw(**osmesa);
    auto b = draw(**egl);
    ASSERT_TRUE(a.ok() && b.ok()) << (a.ok() ? b.error().message : a.error().message);
    EXPECT_EQ(a->rgba, b->rgba);
    if (turn == 0) first = a->rgba;
    EXPECT_EQ(a->rgba, first);
  }
}

TEST_F(EglRenderersGLTest, AnEglRendererDroppedLeavesAnotherOneDrawing) {
  // Every EGL context shares the one surfaceless display, and eglTerminate ends every
  // context on it: the first renderer's destructor used to terminate the display under the
  // second one, whose next frame then failed in eglMakeCurrent.
  auto second = Renderer::create(GlBackend::EglSurfaceless);
  ASSERT_TRUE(second.ok()) << second.error().message;
  std::vector<std::uint8_t> before;
  {
    auto first = Renderer::create(GlBackend::EglSurfaceless);
    ASSERT_TRUE(first.ok()) << first.error().message;
    auto a = draw(**first);
    auto b = draw(**second);
    ASSERT_TRUE(a.ok() && b.ok()) << (a.ok() ? b.error().message : a.error().message);
    EXPECT_EQ(a->rgba, b->rgba);
    before = b->rgba;
  }
  auto after = draw(**second);
  ASSERT_TRUE(after.ok()) << after.error().message;
  EXPECT_EQ(after->rgba, before);
}

TEST(RendererGLTest, BadSizeIsAnInputError) {
  RenderSettings rs;
  rs.width = 0;
  auto r = test::sharedRenderer().render(Scene{}, Camera{}, rs);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, core::ErrorKind::Input);
}

}  // namespace
}  // namespace knot::render
