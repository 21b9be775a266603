#include "app/exec/analyze_report.hpp"


namespace knot::app {

namespace {

core::Json points2(const std::vector<Eigen::Vector2d>& v) {
  core::Json a = core::Json::array();
  for (const auto& p : v) {
    core::Json q = core::Json::array();
    q.push(p.x());
    q.push(p.y());
    a.push(q);
  }
  return a;
}

core::Json points3(const std::vector<Eigen::Vector3d>& v) {
  core::Json a = core::Json::array();
  for (const auto& p : v) {
    core::Json q = core::Json::array();
    q.push(p.x());
    q.push(p.y());
    q.push(p.z());
    a.push(q);
  }
  return a;
}

core::Json passSites(const std::vector<core::PassSite>& passes) {
  core::Json a = core::Json::array();
  for (const auto& s : passes) {
    core::Json o = core::Json::object();
    o.set("segment", s.segment);
    o.set("t", s.t);
    a.push(o);
  }
  return a;
}

}  // namespace

AnalyzeReport analyzeReport(const core::BuildResult& built) {
  AnalyzeReport r;
  r.code = built.knot.code.open;
  r.diagram = built.diagram;
  r.lift = built.grasp;
  r.bounds = core::graspBounds(r.code.crossingCount());
  r.used = core::graspUse(r.diagram);
  return r;
}

core::Json analyzeJson(const AnalyzeReport& r) {
  core::Json out = core::Json::object();
  core::Json input = core::Json::object();
  input.set("code", r.code.toString());
  input.set("crossings", r.code.crossingCount());
  out.set("input", input);

  const core::Diagram& d = r.diagram;
  core::Json layout = core::Json::object();
  layout.set("method", d.method);
  layout.set("segments", d.segmentCount());
  layout.set("vertices", points2(d.vertices));
  layout.set("passes", passSites(d.passes));
  layout.set("certified", d.certified);
  layout.set("min_crossing_angle_deg", d.quality.minCrossingAngleDeg);
  layout.set("min_clearance", d.quality.minClearance);
  layout.set("max_strand_turn_deg", d.quality.maxStrandTurnDeg);
  out.set("layout", layout);

  core::Json lift = core::Json::object();
  lift.set("method", r.lift.method);
  lift.set("vertices", points3(r.lift.vertices));
  lift.set("certified", r.lift.certified);
  out.set("lift", lift);

  const core::GraspBounds& b = r.bounds;
  core::Json bounds = core::Json::object();
  bounds.set("segments_lower", b.segmentsLower);
  bounds.set("segments_upper", b.segmentsUpper);
  bounds.set("fingers_lower", b.fingersLower);
  bounds.set("fingers_upper", b.fingersUpper);
  bounds.set("fold_links", b.foldLinks);
  bounds.set("fold_fingers", b.foldFingers);
  bounds.set("sliding_fingers", b.slidingFingers);
  out.set("bounds", bounds);

  core::Json used = core::Json::object();
  used.set("segments", r.used.segments);
  used.set("fingers", r.used.fingers);
  used.set("segments_within_bounds", r.used.segmentsWithinBounds);
  used.set("fingers_within_bounds", r.used.fingersWithinBounds);
  out.set("used", used);
  return out;
}

}  // namespace knot::app
