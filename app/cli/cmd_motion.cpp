#include <cmath>
#include <iostream>
#include <optional>

#include "app/exec/analyze_report.hpp"
#include "app/cli/cli.hpp"
#include "core/codes/catalog.hpp"
#include "core/motion/motion_plan.hpp"
#include "render/image.hpp"

namespace knot::app {

int cmdMotion(ArgList& args) {
  const std::string kindName = args.value("--motion").value_or("fold-sliding");
  const std::optional<std::string> layoutGiven = args.value("--layout");
  std::string layout = layoutGiven.value_or("paper");
  const auto out = args.value("-o");
  const bool json = args.flag("--json");
  double fps = 30;
  if (auto f = args.value("--fps")) {
    try {
      fps = std::stod(*f);
    } catch (...) {
      fps = -1;
    }
    if (!(fps > 0) || !std::isfinite(fps)) return reportUsage("--fps takes a positive number");
  }
  std::size_t cut = 0;
  if (auto c = args.value("--cut")) {
    try {
      cut = static_cast<std::size_t>(std::stoul(*c));
    } catch (...) {
      return reportUsage("--cut takes a pass index (0, 1, ...)");
    }
  }
  auto pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (pos.size() != 1) return reportUsage("motion takes one KNOT (see 'knotbench motion --help')");
  auto kind = core::parseMotionKind(kindName);
  if (!kind) return reportError(kind.error());
  auto knot = core::resolveKnot(pos[0], cut);
  if (!knot) return reportError(knot.error(), pos[0]);
  // Without --layout: the paper's layout, or the balanced one where Algorithms 1-3 fail
  // for the code or the motion on the paper's layout does not certify (as docs/motions.md
  // tabulates the catalog).
  auto diagram = layoutByMethod(knot->code.open, layout);
  std::string paperNote;
  if (!diagram && !layoutGiven && diagram.error().kind != core::ErrorKind::Input) {
    paperNote = "the paper's layout fails for this code";
    layout = "balanced";
    diagram = layoutByMethod(knot->code.open, layout);
  }
  if (!diagram) return reportError(diagram.error());
  auto planned = core::planMotion(kind.value(), diagram.value(), fps);
  if (!planned && !layoutGiven && layout == "paper" && planned.error().kind == core::ErrorKind::Internal) {
    auto balanced = layoutByMethod(knot->code.open, "balanced");
    if (balanced) {
      auto again = core::planMotion(kind.value(), balanced.value(), fps);
      if (!again)
        return reportError(core::Error::internal(planned.error().message + "; balanced layout: " + again.error().message));
      planned = std::move(again);
      layout = "balanced";
      paperNote = "the motion on the paper's layout does not certify";
    }
  }
  // An untangle the paper's layout can only pull through: §6's pulls on the balanced
  // layout, where they certify.
  if (planned && !layoutGiven && layout == "paper" && planned->untangleMethod == "pull-through") {
    if (auto balanced = layoutByMethod(knot->code.open, "balanced")) {
      auto again = core::planMotion(kind.value(), balanced.value(), fps);
      if (again && again->untangleMethod == "reverse-weave") {
        planned = std::move(again);
        layout = "balanced";
        paperNote = "on the paper's layout the untangle could only be pulled through";
      }
    }
  }
  if (!planned) return reportError(planned.error());
  const core::Motion& m = planned->motion;
  const int k = knot->code.open.crossingCount();
  const int targetLinks = static_cast<int>(planned->target.vertices.size()) - 1;
  if (out) {
    auto w = render::writeFileAtomic(*out, core::motionJson(planned.value()).dump() + "\n");
    if (!w) return reportError(w.error());
  }
  if (json) {
    core::Json j = core::Json::object();
    j.set("motion", core::motionKindName(m.kind));
    j.set("layout", layout);
    j.set("target_code", m.target.toString());
    j.set("links", m.links);
    j.set("fingers_used", m.fingersUsed);
    j.set("regrasps", m.regrasps);
    j.set("duration", m.duration());
    j.set("states_checked", static_cast<long long>(planned->statesChecked));
    j.set("min_clearance", planned->minClearance);
    if (!planned->alignMethod.empty()) {
      j.set("align_method", planned->alignMethod);
      j.set("align_readable", planned->relaxedAlign);
      j.set("rope_thinned", planned->ropeThinned);
      if (!planned->untangleMethod.empty()) j.set("untangle_method", planned->untangleMethod);
    }
    core::Json b = core::Json::object();
    b.set("fold_fixed_links", 6 * k - 3);
    // The proof of Theorem 12 adds at most two links per link of the arc it folds: for a
    // target of S links (2k − 1 on the paper's layout), 3S.
    b.set("target_links", targetLinks);
    b.set("fold_fixed_links_for_target", 3 * targetLinks);
    b.set("fold_fixed_fingers", 6 * k - 2);
    b.set("sliding_fingers", 2 * k);
    b.set("weave_regrasps", planned->weaveRegrasps);
    j.set("bounds", b);
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  std::cout << "motion:          " << core::motionKindName(m.kind) << " (certified: " << planned->statesChecked
            << " states checked)\n"
            << "layout:          " << layout << (paperNote.empty() ? "" : " (" + paperNote + ")")
            << '\n'
            << "target:          " << m.target.toString() << '\n'
            << "duration:        " << m.duration() << " s at " << fps << " fps\n"
            << "links:           " << m.links << "   (fixed fingers, Theorem 12: at most " << 6 * k - 3
            << "; its proof on this " << targetLinks << "-link target: " << 3 * targetLinks << ")\n"
            << "fingers:         " << m.fingersUsed << "   (sliding, Theorem 15: " << 2 * k
            << "; fixed, Theorem 12: " << 6 * k - 2 << ")\n"
            << "re-grasps shown: " << m.regrasps << '\n';
  if (!planned->alignMethod.empty())
    std::cout << "aligned by:      " << planned->alignMethod << (planned->relaxedAlign ? ", readable" : "")
              << (planned->ropeThinned ? " (rope 0.6 as thick as it carries)" : "") << '\n';
  if (!planned->untangleMethod.empty()) std::cout << "untangled by:    " << planned->untangleMethod << '\n';
  if (out) std::cout << "wrote " << *out << '\n';
  return kExitOk;
}

}  // namespace knot::app
