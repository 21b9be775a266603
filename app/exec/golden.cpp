#include "app/exec/golden.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace knot::app {

const std::vector<std::string>& tolerancePresetNames() {
  static const std::vector<std::string> n = {"exact", "strict", "default"};
  return n;
}

std::optional<Tolerance> tolerancePreset(const std::string& name) {
  Tolerance t;
  t.preset = name;
  if (name == "exact") {
    t.channelDelta = 0;
    t.maxPixels = 0;
    t.maxRatio = 0;
  } else if (name == "strict") {
    t.channelDelta = 1;
    t.maxPixels = 0;
    t.maxRatio = 0;
  } else if (name != "default") {
    return std::nullopt;
  }
  return t;
}


namespace fs = std::filesystem;

core::Json sidecarJson(const GoldenSidecar& s) {
  core::Json j = core::Json::object();
  j.set("gl_renderer", s.glRenderer);
  j.set("gl_version", s.glVersion);
  j.set("backend", s.backend);
  j.set("width", s.width);
  j.set("height", s.height);
  j.set("msaa", s.msaa);
  j.set("knotbench", s.knotbench);
  return j;
}

namespace {

// The string or integer value of "key" in a flat JSON object (our own sidecars).
std::optional<std::string> jsonField(const std::string& text, const std::string& key) {
  std::size_t k = text.find("\"" + key + "\"");
  if (k == std::string::npos) return std::nullopt;
  std::size_t c = text.find(':', k);
  if (c == std::string::npos) return std::nullopt;
  std::size_t v = text.find_first_not_of(" \t\r\n", c + 1);
  if (v == std::string::npos) return std::nullopt;
  if (text[v] != '"') {
    std::size_t e = text.find_first_of(",}\n", v);
    return text.substr(v, e == std::string::npos ? std::string::npos : e - v);
  }
  std::string out;
  for (std::size_t i = v + 1; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) {
      out += text[++i];
      continue;
    }
    if (text[i] == '"') return out;
    out += text[i];
  }
  return std::nullopt;
}

int toInt(const std::optional<std::string>& s) { return s ? std::atoi(s->c_str()) : 0; }

std::string percent(double ratio) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", ratio * 100);
  return buf;
}

core::Result<void> writeImage(const render::Image& img, const std::string& path) {
  if (auto d = render::createParentFolders(path); !d) return d.error();
  return render::writePng(img, path);
}

core::Result<void> writeGoldenWithSidecar(const render::Image& img, const std::string& path,
                                          const GoldenSidecar& sidecar) {
  if (auto w = writeImage(img, path); !w) return w.error();
  return render::writeFileAtomic(sidecarPath(path), sidecarJson(sidecar).dump() + "\n");
}

}  // namespace

std::optional<GoldenSidecar> readSidecar(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  GoldenSidecar s;
  s.glRenderer = jsonField(text, "gl_renderer").value_or("");
  s.glVersion = jsonField(text, "gl_version").value_or("");
  s.backend = jsonField(text, "backend").value_or("");
  s.width = toInt(jsonField(text, "width"));
  s.height = toInt(jsonField(text, "height"));
  s.msaa = toInt(jsonField(text, "msaa"));
  s.knotbench = jsonField(text, "knotbench").value_or("");
  return s;
}

std::string sidecarPath(const std::string& pngPath) {
  fs::path p(pngPath);
  return p.replace_extension(".json").string();
}

std::vector<std::string> goldenVariants(const std::string& pngPath) {
  std::vector<std::string> out;
  const fs::path p(pngPath);
  const std::string prefix = p.stem().string() + "@";
  std::error_code ec;
  fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (f.size() > prefix.size() + 4 && f.compare(0, prefix.size(), prefix) == 0 && it->path().extension() == ".png")
      out.push_back(it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

render::GoldenTolerance renderTolerance(const Tolerance& t) {
  render::GoldenTolerance r;
  r.channelDelta = t.channelDelta;
  r.maxPixels = t.maxPixels;
  r.maxRatio = t.maxRatio;
  return r;
}

std::string describeMeasured(const render::GoldenComparison& c) {
  if (!c.sizeMatches) return c.summary;
  if (c.exact) return "identical pixels";
  std::ostringstream s;
  s << c.differingPixels << (c.differingPixels == 1 ? " pixel differs (" : " pixels differ (") << percent(c.ratio)
    << "), max channel delta " << c.maxChannelDelta;
  return s.str();
}

std::string describeAllowed(const Tolerance& t) {
  std::ostringstream s;
  s << "channel delta > " << t.channelDelta << " on at most " << t.maxPixels << " pixel" << (t.maxPixels == 1 ? "" : "s")
    << " and " << percent(t.maxRatio) << " (tolerance " << t.preset << ")";
  return s.str();
}

std::string describeComparison(const render::GoldenComparison& c, const Tolerance& t) {
  if (!c.sizeMatches || c.exact) return describeMeasured(c);
  return describeMeasured(c) + "; allowed: " + describeAllowed(t);
}

namespace {

// Removes files an earlier run of the same check left behind, if present.
core::Result<void> removeStale(std::initializer_list<std::string> paths) {
  for (const std::string& p : paths) {
    std::error_code ec;
    fs::remove(p, ec);
    if (ec) return core::Error::runtime("cannot remove the stale file '" + p + "': " + ec.message());
  }
  return core::success();
}

// The golden --update-goldens=all rewrites: the one among NAME.png and its variants whose
// sidecar names this run's renderer, so that one platform's update leaves the goldens of
// the others alone; NAME.png when none does.
std::string updateTarget(const GoldenRequest& rq, const std::vector<std::string>& variants) {
  std::vector<std::string> all = {rq.goldenPath};
  all.insert(all.end(), variants.begin(), variants.end());
  for (const std::string& g : all) {
    auto side = readSidecar(sidecarPath(g));
    if (side && side->glRenderer == rq.sidecar.glRenderer && side->glVersion == rq.sidecar.glVersion) return g;
  }
  return rq.goldenPath;
}

}  // namespace

core::Result<GoldenResult> checkGolden(const render::Image& actual, const GoldenRequest& rq) {
  GoldenResult r;
  r.allowed = describeAllowed(rq.tolerance);
  const std::string name = fs::path(rq.goldenPath).filename().string();
  const std::string candidate = rq.outStem + ".candidate.png";
  const std::string actualPath = rq.outStem + ".actual.png";
  const std::string expectedPath = rq.outStem + ".expected.png";
  const std::string diffPath = rq.outStem + ".diff.png";
  auto passes = [&](GoldenResult::Status status, std::string message) -> core::Result<GoldenResult> {
    if (auto rm = removeStale({candidate, sidecarPath(candidate), actualPath, expectedPath, diffPath}); !rm)
      return rm.error();
    r.status = status;
    r.message = std::move(message);
    return r;
  };
  std::error_code ec;
  if (!fs::exists(rq.goldenPath, ec)) {
    if (rq.update != UpdateGoldens::None) {
      r.write = GoldenWrite{rq.goldenPath, actual, rq.sidecar};
      return passes(GoldenResult::Status::Accepted,
                    "golden '" + rq.goldenPath + "' is missing: accepted, written with its sidecar when the script completes");
    }
    if (auto rm = removeStale({actualPath, expectedPath, diffPath}); !rm) return rm.error();
    if (auto w = writeGoldenWithSidecar(actual, candidate, rq.sidecar); !w) return w.error();
    r.status = GoldenResult::Status::Missing;
    r.candidatePath = candidate;
    r.message = "golden '" + rq.goldenPath + "' does not exist; a candidate was written to '" + candidate +
                "' (accept it with --update-goldens=missing, or copy it and its .json beside the goldens)";
    return r;
  }
  auto expected = render::readPng(rq.goldenPath);
  if (!expected) return expected.error();
  const render::GoldenComparison c = render::compareImages(actual, expected.value(), renderTolerance(rq.tolerance));
  r.measured = describeMeasured(c);
  const std::string metric = describeComparison(c, rq.tolerance);
  if (c.exact) return passes(GoldenResult::Status::Exact, "golden '" + name + "': " + metric);
  const bool rewrite = rq.update == UpdateGoldens::All;
  if (c.withinTolerance && !rewrite)
    return passes(GoldenResult::Status::WithinTolerance, "golden '" + name + "': within tolerance, " + metric);
  // Another approved golden of the same frame, for a platform that renders differently:
  // NAME@TAG.png beside NAME.png. An exact match is never rewritten.
  const std::vector<std::string> variants = goldenVariants(rq.goldenPath);
  for (const std::string& alt : variants) {
    auto other = render::readPng(alt);
    if (!other) continue;
    const render::GoldenComparison ca = render::compareImages(actual, other.value(), renderTolerance(rq.tolerance));
    if (!ca.exact && (!ca.withinTolerance || rewrite)) continue;
    r.measured = describeMeasured(ca);
    return passes(ca.exact ? GoldenResult::Status::Exact : GoldenResult::Status::WithinTolerance,
                  "golden '" + fs::path(alt).filename().string() + "' (a variant of '" + name +
                      "'): " + describeComparison(ca, rq.tolerance));
  }
  if (rewrite) {
    const std::string target = updateTarget(rq, variants);
    r.write = GoldenWrite{target, actual, rq.sidecar};
    return passes(GoldenResult::Status::Accepted,
                  "golden '" + target + "' differs (" + metric + "): accepted, rewritten when the script completes");
  }
  if (auto rm = removeStale({candidate, sidecarPath(candidate)}); !rm) return rm.error();
  r.status = GoldenResult::Status::Mismatch;
  r.message = "golden '" + rq.goldenPath + "' does not match: " + metric;
  if (auto w = writeImage(actual, actualPath); !w) return w.error();
  if (auto w = writeImage(expected.value(), expectedPath); !w) return w.error();
  if (auto w = writeImage(render::diffImage(actual, expected.value(), rq.tolerance.channelDelta), diffPath); !w)
    return w.error();
  r.actualPath = actualPath;
  r.expectedPath = expectedPath;
  r.diffPath = diffPath;
  r.notes.push_back("wrote " + actualPath + ", " + expectedPath + " and " + diffPath + " (differences in red)");
  if (auto side = readSidecar(sidecarPath(rq.goldenPath))) {
    if (side->glRenderer != rq.sidecar.glRenderer || side->glVersion != rq.sidecar.glVersion)
      r.notes.push_back("the golden was made with '" + side->glRenderer + "' (" + side->glVersion +
                        "), this run uses '" + rq.sidecar.glRenderer + "' (" + rq.sidecar.glVersion + ")");
    if (side->msaa != rq.sidecar.msaa)
      r.notes.push_back("the golden was made with msaa " + std::to_string(side->msaa) + ", this run uses msaa " +
                        std::to_string(rq.sidecar.msaa));
  }
  return r;
}

core::Result<void> commitGolden(const GoldenWrite& w) { return writeGoldenWithSidecar(w.image, w.path, w.sidecar); }

}  // namespace knot::app
