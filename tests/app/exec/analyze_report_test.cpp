// The analysis JSON round-trips: the numbers printed read back to the very doubles of the
// certified diagram and lift, so a reader can certify the printed diagram again.
#include "app/exec/analyze_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/codes/gauss_parser.hpp"
#include "core/diagram/certificate.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

TEST(AnalyzeJson, PrintedNumbersReadBackToTheCertifiedDiagramOnEveryTableCode) {
  const auto rows = knot::test::sharedKnotTable();
  if (rows.empty()) GTEST_SKIP() << "shared knot table not found (../shared/data/knots_upto10.tsv)";
  int checked = 0;
  for (const auto& row : rows) {
    const std::size_t passes = 2 * static_cast<std::size_t>(std::stoi(row.at("crossings")));
    for (std::size_t cut : {std::size_t(0), passes / 3, 2 * passes / 3}) {
      auto parsed = core::parseKnotCode(row.at("gauss_over_plus"), cut);
      ASSERT_TRUE(parsed.ok()) << row.at("name");
      for (core::LayoutMethod layout : {core::LayoutMethod::Balanced, core::LayoutMethod::Paper}) {
        core::BuildSpec spec;
        spec.knot.code = parsed->open;
        spec.layout.method = layout;
        auto built = core::build(spec);
        if (!built) continue;  // the paper's construction declines some codes
        const nlohmann::json j = nlohmann::json::parse(analyzeJson(analyzeReport(*built)).dump());
        std::vector<Eigen::Vector2d> vertices;
        for (const auto& v : j["layout"]["vertices"]) vertices.emplace_back(v[0].get<double>(), v[1].get<double>());
        ASSERT_EQ(vertices, built->diagram.vertices) << row.at("name") << " cut " << cut;
        const auto& lift = j["lift"]["vertices"];
        ASSERT_EQ(lift.size(), built->grasp.vertices.size());
        for (std::size_t i = 0; i < lift.size(); ++i)
          ASSERT_EQ(Eigen::Vector3d(lift[i][0].get<double>(), lift[i][1].get<double>(), lift[i][2].get<double>()),
                    built->grasp.vertices[i]);
        // An independent reader certifies the printed diagram again.
        auto again = core::certifyDiagram(parsed->open.normalized(), vertices, "read back");
        EXPECT_TRUE(again.ok()) << row.at("name") << " cut " << cut << ": " << again.error().message;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 747 + 581);  // every balanced layout and every paper layout
}

TEST(Json, NumbersAreTheShortestTextThatReadsBack) {
  core::Json a = core::Json::array();
  for (double d : {0.1, 1.0 / 3, 2.5e-17, -0.0, 1e300, 123456789.125}) a.push(d);
  EXPECT_EQ(a.dump(-1), "[0.1, 0.3333333333333333, 2.5e-17, 0, 1e+300, 123456789.125]");
  const nlohmann::json back = nlohmann::json::parse(a.dump());
  EXPECT_EQ(back[1].get<double>(), 1.0 / 3);
}

TEST(Json, ANumberThatIsNotFiniteIsAnErrorAtTheWriter) {
  core::Json o = core::Json::object();
  o.set("x", std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(o.dump(), std::domain_error);
  o.set("x", std::numeric_limits<double>::infinity());
  EXPECT_THROW(o.dump(), std::domain_error);
}

}  // namespace
}  // namespace knot::app
