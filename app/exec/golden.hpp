#pragma once
// Golden frames for `expect golden` and `knotbench compare`: the layered tolerance of
// render/golden.hpp with named presets, the files written on a mismatch (actual,
// expected, diff), candidates for missing goldens, sidecars and the update policy.

#include <optional>
#include <string>
#include <vector>

#include "core/base/json.hpp"
#include "core/base/result.hpp"
#include "render/golden.hpp"
#include "render/image.hpp"

namespace knot::app {

// The layered tolerance of a golden comparison (docs/language.md, "expect").
struct Tolerance {
  std::string preset = "default";  // exact | strict | default
  int channelDelta = 3;            // a pixel differs if a channel moves by more than this
  std::size_t maxPixels = 400;     // at most this many differing pixels ...
  double maxRatio = 0.001;         // ... and at most this share of all pixels
};
// The named presets: exact (no change at all), strict (rounding only) and default.
std::optional<Tolerance> tolerancePreset(const std::string& name);
const std::vector<std::string>& tolerancePresetNames();

// When `expect golden` may write golden files (docs/cli.md). CI uses None.
enum class UpdateGoldens { None, Missing, All };

// What made an image, recorded in the sidecar NAME.json beside each golden NAME.png.
struct GoldenSidecar {
  std::string glRenderer;  // GL_RENDERER
  std::string glVersion;   // GL_VERSION
  std::string backend;     // osmesa or egl
  int width = 0;
  int height = 0;
  int msaa = 0;
  std::string knotbench;   // version
};

// The sidecar as JSON, and read back (nullopt if the file is missing or unreadable).
core::Json sidecarJson(const GoldenSidecar& s);
std::optional<GoldenSidecar> readSidecar(const std::string& path);
// NAME.json for NAME.png.
std::string sidecarPath(const std::string& pngPath);

// Other approved goldens of the same frame: NAME@TAG.png beside NAME.png, sorted. A
// frame matches if it matches NAME.png or any variant (a platform that legitimately
// renders differently gets its own golden, not a looser tolerance).
std::vector<std::string> goldenVariants(const std::string& pngPath);

// The render library's thresholds for a tolerance.
render::GoldenTolerance renderTolerance(const Tolerance& t);

// What a comparison measured: "5120 pixels differ (6.67 %), max channel delta 255" (or
// "identical pixels", or the sizes).
std::string describeMeasured(const render::GoldenComparison& c);
// What a tolerance allows: "channel delta > 3 on at most 400 pixels and 0.1 % (tolerance
// default)".
std::string describeAllowed(const Tolerance& t);
// One line: "5120 pixels differ (6.67 %), max channel delta 255; allowed: channel delta
// > 3 on at most 400 pixels and 0.1 % (tolerance default)" (or "identical pixels", or the
// sizes).
std::string describeComparison(const render::GoldenComparison& c, const Tolerance& t);

// A golden check to run.
struct GoldenRequest {
  std::string goldenPath;  // the golden NAME.png, resolved
  std::string outStem;     // OUT/NAME without .png: where actual/expected/diff/candidate go
  Tolerance tolerance;
  UpdateGoldens update = UpdateGoldens::None;
  GoldenSidecar sidecar;   // of the image being checked
};

// A golden the update policy accepted: written by commitGolden only once the whole
// script has run without error (a failed script never writes a golden).
struct GoldenWrite {
  std::string path;  // the golden to write: NAME.png, or the NAME@TAG.png of this platform
  render::Image image;
  GoldenSidecar sidecar;
};

// What a golden check found and wrote.
struct GoldenResult {
  enum class Status {
    Exact,            // identical pixels (to the golden or a variant)
    WithinTolerance,  // differs, within every threshold
    Mismatch,         // beyond a threshold (or another size); actual/expected/diff written
    Missing,          // no golden; a candidate written
    Accepted,         // the update policy accepts the image: `write` holds the golden
  };
  Status status = Status::Exact;
  std::string message;             // one line for the user
  std::vector<std::string> notes;  // the files written, a renderer difference
  std::string measured;            // describeMeasured, "" when there was nothing to compare
  std::string allowed;             // describeAllowed of the request's tolerance
  // The files this check left in the out folder ("" for those it did not write).
  std::string actualPath, expectedPath, diffPath, candidatePath;
  std::optional<GoldenWrite> write;  // with Accepted: what commitGolden writes
  bool passed() const { return status == Status::Exact || status == Status::WithinTolerance || status == Status::Accepted; }
};

// Compares `actual` with the golden (and its NAME@TAG.png variants) and acts on the
// outcome: writes actual/expected/diff on a mismatch and a candidate (with its sidecar)
// when the golden is missing. Files an earlier run left for this check that no longer
// apply (the candidate, actual, expected and diff of a check that now passes) are removed.
// A golden the update policy accepts is not written here but returned in `write`.
// Error::runtime if a file cannot be read, written or removed.
core::Result<GoldenResult> checkGolden(const render::Image& actual, const GoldenRequest& request);

// Writes an accepted golden and its sidecar, atomically.
core::Result<void> commitGolden(const GoldenWrite& write);

}  // namespace knot::app
