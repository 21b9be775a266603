#include "app/exec/weave_report.hpp"
#include "core/base/plural.hpp"

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace knot::app {

namespace {

core::Json labelsJson(const std::vector<int>& labels) {
  core::Json a = core::Json::array();
  for (int l : labels) a.push(l);
  return a;
}

core::Json sequencesJson(const std::vector<std::vector<int>>& seqs) {
  core::Json a = core::Json::array();
  for (const auto& s : seqs) a.push(labelsJson(s));
  return a;
}

core::Json pointJson(const Eigen::Vector3d& p) {
  core::Json q = core::Json::array();
  q.push(p.x());
  q.push(p.y());
  q.push(p.z());
  return q;
}

std::string joinPasses(const std::vector<core::Pass>& passes) {
  std::string s;
  for (const core::Pass& p : passes) s += (s.empty() ? "" : " ") + core::formatPass(p, core::Notation::Paper);
  return s;
}

std::string passesText(const std::vector<core::Pass>& passes) {
  return passes.empty() ? "(none)" : joinPasses(passes);
}

std::string labelsText(const std::vector<int>& labels) {
  std::string s;
  for (int l : labels) s += (s.empty() ? "" : " ") + std::to_string(l);
  return s.empty() ? "-" : s;
}

std::string sequencesText(const std::vector<std::vector<int>>& seqs) {
  std::string s;
  for (const auto& q : seqs) s += (s.empty() ? "(" : " (") + labelsText(q) + ")";
  return s.empty() ? "-" : s;
}

// "passes", "layable (kinks 1, twist 1)" or "fails at 6 7".
std::string warpCheckText(const core::WarpCheck& w) {
  if (w.passes()) return "passes";
  if (!w.layable()) {
    std::vector<int> bad;
    for (int v : w.violations)
      if (v != w.twist && std::find(w.kinks.begin(), w.kinks.end(), v) == w.kinks.end()) bad.push_back(v);
    return "fails at " + labelsText(bad);
  }
  std::vector<int> kinks;
  for (int v : w.kinks)
    if (v != w.twist) kinks.push_back(v);
  std::string s = "layable (";
  if (!kinks.empty()) s += "kinks " + labelsText(kinks);
  if (std::find(w.violations.begin(), w.violations.end(), w.twist) != w.violations.end())
    s += std::string(kinks.empty() ? "" : ", ") + "twist " + std::to_string(w.twist);
  return s + ")";
}

core::Json warpCheckJson(const core::WarpCheck& w) {
  core::Json j = core::Json::object();
  j.set("code", joinPasses(w.code));
  j.set("from", w.fromStart ? "start" : "end");
  j.set("violations", labelsJson(w.violations));
  j.set("kinks", labelsJson(w.kinks));
  j.set("twist", w.twist);
  j.set("passes", w.passes());
  j.set("layable", w.layable());
  return j;
}

}  // namespace

WeaveReport makeWeaveReport(const core::ParsedCode& code) {
  WeaveReport r;
  r.code = code.open.normalized();
  r.right = core::weave(r.code, core::WeaveEnd::Right);
  r.left = core::weave(r.code, core::WeaveEnd::Left);
  r.best = core::betterWeave(r.left, r.right) ? r.left : r.right;
  if (code.closed) r.bestCut = core::weaveBestCut(*code.closed);
  return r;
}

core::Json weaveResultJson(const core::WeaveResult& r) {
  core::Json j = core::Json::object();
  j.set("end", core::weaveEndName(r.end));
  j.set("sequences", sequencesJson(r.sequences));
  j.set("weft", labelsJson(r.weft));
  j.set("warp", labelsJson(r.warp));
  j.set("regrasps", r.regrasps());
  core::Json steps = core::Json::array();
  for (const core::WeaveStep& s : r.steps) {
    core::Json o = core::Json::object();
    o.set("label", s.label);
    o.set("pass", core::formatPass({s.label, s.over}, core::Notation::Paper));
    o.set("role", s.role == core::CrossingRole::Weft ? "weft" : "warp");
    // Numbered from 1, as the text and the scripts' sequence= number them; null for warp.
    o.set("sequence", s.sequence >= 0 ? core::Json(s.sequence + 1) : core::Json());
    o.set("last", s.last);
    steps.push(o);
  }
  j.set("steps", steps);
  j.set("warp_check", warpCheckJson(r.warpCheck));
  j.set("lemma16", core::lemma16Name(r.lemma16));
  core::Json counts = core::Json::object();
  counts.set("aligned_segments_bound", r.alignedSegmentBound());
  counts.set("segments", r.segmentBound());
  counts.set("fingers", r.fingerCount());
  counts.set("fingers_bound", r.fingerBound());
  j.set("counts", counts);
  return j;
}

core::Json weavingJson(const WeaveReport& report) {
  core::Json j = weaveResultJson(report.best);
  core::Json ends = core::Json::object();
  ends.set("right", weaveResultJson(report.right));
  ends.set("left", weaveResultJson(report.left));
  j.set("ends", ends);
  if (report.bestCut) {
    core::Json c = weaveResultJson(report.bestCut->result);
    c.set("cut", report.bestCut->cut);
    c.set("code", report.bestCut->result.code.toString());
    j.set("best_cut", c);
  }
  return j;
}

core::Json alignedJson(const core::Result<core::AlignedDiagram>& aligned) {
  core::Json j = core::Json::object();
  if (!aligned) {
    j.set("certified", false);
    j.set("error", aligned.error().message);
    return j;
  }
  const core::AlignedDiagram& a = aligned.value();
  j.set("method", a.method);
  j.set("sequence", a.sequence + 1);  // from 1, as in the text
  j.set("labels", labelsJson(a.aligned));
  j.set("unaligned", labelsJson(a.unaligned));
  core::Json v = core::Json::array();
  for (const auto& p : a.lift.vertices) v.push(pointJson(p));
  j.set("vertices", v);
  core::Json line = core::Json::array();
  for (const auto& p : a.line) line.push(pointJson(p));
  j.set("line", line);
  j.set("certified", a.diagram.certified && a.lift.certified);
  j.set("segments", a.segments);
  j.set("segment_bound", a.segmentBound);
  if (a.method == "algorithm5") {
    j.set("extreme_segments", a.extremeSegments);
    j.set("joints", a.joints);
    j.set("connections", a.connections);
  } else if (!a.algorithm5Error.empty()) {
    j.set("algorithm5_error", a.algorithm5Error);
  }
  return j;
}

std::string alignedSummary(const core::Result<core::AlignedDiagram>& aligned) {
  if (!aligned) return "not aligned: " + aligned.error().message;
  const core::AlignedDiagram& a = aligned.value();
  std::string s = a.method;
  if (a.method == "algorithm5")
    s += " (" + core::counted(a.extremeSegments, "extreme segment") + ", " + core::counted(a.joints, "joint") + " turned)";
  s += ", sequence " + std::to_string(a.sequence + 1) + " (" + labelsText(a.aligned) + ") on one line";
  if (!a.unaligned.empty()) s += ", " + labelsText(a.unaligned) + " left off (self-crossing stretch)";
  s += ", " + std::to_string(a.segments) + " segments (Lemma 18: 2k-1 = " + std::to_string(a.segmentBound) + "), " +
       (a.diagram.certified && a.lift.certified ? "certified" : "NOT certified");
  return s;
}

void printWeaveReport(std::ostream& os, const WeaveReport& report) {
  const core::WeaveResult& best = report.best;
  os << "code:        " << report.code.toString() << "   (k = " << report.code.crossingCount() << ")\n\n";

  std::vector<std::vector<std::string>> rows = {
      {"end", "m", "sequences", "weft", "warp", "warp check (Lemma 20)", "Lemma 16"}};
  for (const core::WeaveResult* r : {&report.right, &report.left})
    rows.push_back({core::weaveEndName(r->end), std::to_string(r->regrasps()), sequencesText(r->sequences),
                    labelsText(r->weft), labelsText(r->warp), warpCheckText(r->warpCheck),
                    core::lemma16Name(r->lemma16)});
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c)
      line += row[c] + (c + 1 < row.size() ? std::string(width[c] - row[c].size() + 2, ' ') : "");
    os << line << '\n';
  }
  os << "best end:    " << core::weaveEndName(best.end) << "\n\n";

  os << "removal from the " << core::weaveEndName(best.end) << " end (Algorithm 4):\n"
     << "  step  pass  role  sequence\n";
  for (std::size_t t = 0; t < best.steps.size(); ++t) {
    const core::WeaveStep& s = best.steps[t];
    std::ostringstream line;
    line << "  " << std::setw(4) << (t + 1) << "  " << std::left << std::setw(4)
         << core::formatPass({s.label, s.over}, core::Notation::Paper) << "  "
         << (s.role == core::CrossingRole::Weft ? "weft" : "warp") << "  "
         << (s.sequence >= 0 ? std::to_string(s.sequence + 1) : std::string("-"));
    if (s.last) line << "         last crossing, formed by a twist";
    os << line.str() << '\n';
  }
  os << "\nwarp left:   " << passesText(best.warpCheck.code) << "   (laid from the "
     << (best.warpCheck.fromStart ? "start" : "end") << ")\n";
  os << "m:           " << core::counted(best.regrasps(), "re-grasp") << '\n';
  os << "counts:      Lemma 18: aligned layout <= 2k-1 = " << best.alignedSegmentBound() << " segments\n"
     << "             Theorem 19: 2k-1+2m = " << best.segmentBound() << " segments, " << best.fingerCount()
     << " fingers (< 6k-2 = " << best.fingerBound() << ")\n";
  if (report.bestCut) {
    const core::WeaveResult& c = report.bestCut->result;
    os << "best cut:    " << report.bestCut->cut << ": " << c.code.toString() << "\n             "
       << core::weaveEndName(c.end) << " end, m = " << c.regrasps() << ", sequences "
       << sequencesText(c.sequences) << ", warp check " << warpCheckText(c.warpCheck) << '\n';
  }
}

}  // namespace knot::app
