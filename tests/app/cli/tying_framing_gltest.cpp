// What a tying animation shows (ctest label "gl"): the framing keeps the part being tied
// large. Measured from the rendered frames alone (tests/support/rope_measure.hpp): at
// 640x360, over the tying phase, the rope covers at least 5 % of the frame on average and
// is at least 8 px wide (the median along its centre line), for the README's tying motions
// and a weave with two weaving sequences (6_3); and the camera glides (recording back end).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "render/image.hpp"
#include "support/rope_measure.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

namespace fs = std::filesystem;
using knot::test::frameName;
using knot::test::quoted;
using knot::test::runKnotbench;

struct Case {
  const char* name;
  const char* args;  // knot, layout and motion
};

std::ostream& operator<<(std::ostream& o, const Case& c) { return o << c.name; }

// 24 frames spread evenly over the motion alone (no hold, no closing shot): the tying
// phase, sampled, with the captions and their band as in every animation.
constexpr int kFrames = 24;

class TyingFraming : public ::testing::TestWithParam<Case> {};

TEST_P(TyingFraming, TheRopeIsLargeWhileItIsTied) {
  const Case& c = GetParam();
  const std::string dir = knot::test::tempDir("tying-framing");
  auto r = runKnotbench(std::string("animate ") + c.args +
                        " --size 640x360 --duration 12 --fps 2 --hold 0 --no-closing --progress none -o " +
                        quoted(dir + "/%04d.png"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  double coverage = 0;
  std::vector<double> widths;
  double least = 1;
  for (int n = 0; n < kFrames; ++n) {
    auto img = render::readPng(dir + "/" + frameName(n));
    ASSERT_TRUE(img.ok()) << img.error().message;
    ASSERT_EQ(img->width, 640);
    ASSERT_EQ(img->height, 360);
    const knot::test::RopeMeasure m = knot::test::measureRope(*img);
    coverage += m.coverage / kFrames;
    least = std::min(least, m.coverage);
    if (m.ridgePixels > 0) widths.push_back(m.medianWidth);
  }
  ASSERT_FALSE(widths.empty());
  std::sort(widths.begin(), widths.end());
  const double width = widths[widths.size() / 2];
  std::cout << c.name << ": coverage " << 100 * coverage << " % on average (least " << 100 * least
            << " %), median rope width " << width << " px\n";
  RecordProperty("coverage_percent", std::to_string(100 * coverage));
  RecordProperty("median_width_px", std::to_string(width));
  EXPECT_GE(coverage, 0.05) << c.name;
  EXPECT_GE(width, 8.0) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Motions, TyingFraming,
    ::testing::Values(Case{"overhand_fold_sliding", "overhand --motion fold-sliding"},
                      Case{"overhand_fold_sliding_paper", "overhand --layout paper --motion fold-sliding"},
                      Case{"overhand_fold_fixed", "overhand --motion fold-fixed"},
                      Case{"figure_eight_fold_sliding", "figure-eight --motion fold-sliding"},
                      Case{"double_coin_weave", "double-coin --motion weave"},
                      Case{"double_coin_paper_weave", "double-coin-paper --motion weave"},
                      Case{"knot_7_1_untangle", "7_1 --motion untangle"},
                      Case{"knot_6_3_weave", "6_3 --layout paper --motion weave"}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

// The cameras of every picture of a 30 fps animation (recording back end: no pixels), as
// (target, distance).
std::vector<std::pair<Eigen::Vector3d, double>> cameras(const std::string& args, const std::string& framing) {
  const std::string dir = knot::test::tempDir("tying-glide");
  auto r = runKnotbench(std::string("animate ") + args + " --framing " + framing +
                            " --size 640x360 --hold 0 --no-closing --progress none -o " + quoted(dir + "/a.mp4"),
                        {}, "KNOT_GL_BACKEND=recording KNOT_RECORD=" + quoted(dir + "/r.jsonl"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::vector<std::pair<Eigen::Vector3d, double>> out;
  std::ifstream in(dir + "/r.jsonl");
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j["meshes"].empty()) continue;  // a caption band
    const auto& c = j["camera"];
    out.push_back({Eigen::Vector3d(c["target"][0], c["target"][1], c["target"][2]), c["distance"]});
  }
  return out;
}

// The largest change of the camera from one frame to the next: how far its target moves
// and how much its distance changes, both relative to the distance.
double largestStep(const std::vector<std::pair<Eigen::Vector3d, double>>& cams) {
  double most = 0;
  for (std::size_t i = 1; i < cams.size(); ++i) {
    const double d = cams[i - 1].second;
    most = std::max(most, (cams[i].first - cams[i - 1].first).norm() / d + std::abs(cams[i].second - d) / d);
  }
  return most;
}

class TyingGlide : public ::testing::TestWithParam<Case> {};

TEST_P(TyingGlide, TheWorkFramingGlidesAtLeastAsSmoothlyAsTheFollowFraming) {
  const Case& c = GetParam();
  const auto work = cameras(c.args, "work"), follow = cameras(c.args, "follow");
  ASSERT_GT(work.size(), 100u);
  ASSERT_EQ(work.size(), follow.size());
  const double w = largestStep(work), f = largestStep(follow);
  std::cout << c.name << ": largest step between frames " << w << " (work), " << f << " (follow)\n";
  // No jump: never more than 5 % of the distance from one frame to the next at 30 fps
  // (the zoom changes by at most about 2 % a frame; the rest is the aim following the
  // work, which is all kept in the picture), and no more than the follow framing's
  // largest step.
  EXPECT_LT(w, 0.05) << c.name;
  EXPECT_LE(w, f) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Motions, TyingGlide,
                         ::testing::Values(Case{"overhand_fold_sliding", "overhand --motion fold-sliding"},
                                           Case{"overhand_fold_fixed", "overhand --motion fold-fixed"},
                                           Case{"knot_7_1_untangle", "7_1 --motion untangle"},
                                           Case{"knot_6_3_weave", "6_3 --layout paper --motion weave"}),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace knot::app
