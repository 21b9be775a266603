// knotbench compare: two PNG images under the layered golden-frame tolerance.

#include <iostream>

#include "app/cli/cli.hpp"
#include "app/exec/verbosity.hpp"
#include "app/exec/golden.hpp"

namespace knot::app {

int cmdCompare(ArgList& args) {
  Tolerance tol;
  if (auto preset = args.value("--tolerance")) {
    auto t = tolerancePreset(*preset);
    if (!t) return reportUsage("--tolerance takes exact, strict or default (got '" + *preset + "')");
    tol = *t;
  }
  auto number = [&](const char* name, double lo, double hi, double& out) {
    auto v = args.value(name);
    if (!v) return true;
    char* end = nullptr;
    double d = std::strtod(v->c_str(), &end);
    if (v->empty() || *end != '\0' || d < lo || d > hi) return false;
    out = d;
    return true;
  };
  double channel = tol.channelDelta, pixels = static_cast<double>(tol.maxPixels), ratio = tol.maxRatio;
  if (!number("--channel", 0, 255, channel)) return reportUsage("--channel takes a whole number 0..255");
  if (!number("--max-pixels", 0, 1e12, pixels)) return reportUsage("--max-pixels takes a whole number >= 0");
  if (!number("--max-ratio", 0, 1, ratio)) return reportUsage("--max-ratio takes a number in 0..1");
  if (channel != static_cast<int>(channel) || pixels != static_cast<double>(static_cast<std::size_t>(pixels)))
    return reportUsage("--channel and --max-pixels take whole numbers");
  tol.channelDelta = static_cast<int>(channel);
  tol.maxPixels = static_cast<std::size_t>(pixels);
  tol.maxRatio = ratio;
  const auto diff = args.value("--diff");
  auto pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (pos.size() != 2) return reportUsage("compare takes ACTUAL.png EXPECTED.png (see 'knotbench compare --help')");
  // readPng's message names the file and says why ("cannot read 'a.png': ...").
  auto actual = render::readPng(pos[0]);
  if (!actual) return reportUsage("compare: " + actual.error().message);
  auto expected = render::readPng(pos[1]);
  if (!expected) return reportUsage("compare: " + expected.error().message);
  const render::GoldenComparison c = render::compareImages(actual.value(), expected.value(), renderTolerance(tol));
  if (diff) {
    auto w = render::writePng(render::diffImage(actual.value(), expected.value(), tol.channelDelta), *diff);
    if (!w) return reportError(w.error());
  }
  const bool match = c.withinTolerance;
  std::cout << (match ? "match: " : "mismatch: ") << describeComparison(c, tol) << '\n';
  if (diff) noteStream() << "wrote " << *diff << '\n';
  return match ? kExitOk : kExitGoldenMismatch;
}

}  // namespace knot::app
