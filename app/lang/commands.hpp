#pragma once
// The arguments of each command, decoded from a ParamDict into plain structs, and the
// scene settings they accumulate. Shared by the Interpreter and the CheckTarget, so a
// check accepts exactly what a run accepts.

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/lang/param_dict.hpp"
#include "core/codes/catalog.hpp"
#include "core/base/result.hpp"

namespace knot::app {

// knot NAME | knot gauss "CODE" | knot dt "CODE" [cut=N]
struct KnotArgs {
  enum class Kind { Auto, Gauss, DT };
  Kind kind = Kind::Auto;  // Auto: a catalog name or any code notation
  Value spec;              // the name or the code, with its location
  std::size_t cut = 0;     // closed codes: cut before this pass
  SourceLoc cutLoc;        // where cut= was written (the knot's name if it was not)
};
KnotArgs decodeKnot(ParamDict& p);
// Resolves the knot: catalog lookup or code parsing, with the cut applied. Errors point
// into the code's text.
core::ResolvedKnot resolveKnotArgs(const KnotArgs& k);

// layout balanced [relax=N] [bends=on|off] [tail=L]
// layout paper [rerouting=tight|loose] [step=exterior|interior|final]
struct LayoutArgs {
  std::string method = "balanced";
  std::optional<long> relax;        // balanced: relaxation sweeps after the Tutte placement
  std::optional<bool> removeBends;  // balanced: delete bends that are not needed
  std::optional<double> tail;       // balanced: length of each free end, in edge lengths
  bool looseRerouting = false;      // paper: Lemma 9's midpoint rerouting (3k − 2) instead of j′/j″
  std::optional<std::string> step;  // paper: draw the construction up to this step (Figs. 3, 5, 6)
  std::string from = "balanced";    // aligned: the layout ALIGN rearranges (balanced or paper)
  long sequence = 1;                // aligned: which weaving sequence of the better end (1 = first)
  SourceLoc loc;
};
const std::vector<std::string>& layoutMethods();
const std::vector<std::string>& paperSteps();
LayoutArgs decodeLayout(ParamDict& p);

// lift polygonal|smooth [samples=N]
struct LiftArgs {
  std::string method = "polygonal";  // Theorem 11's chain, or a smooth rope for rendering
  std::optional<long> samples;       // smooth: pieces per segment
  SourceLoc loc;
};
LiftArgs decodeLift(ParamDict& p);

// view diagram|lift|both|top
const std::vector<std::string>& viewNames();
std::string decodeView(ParamDict& p);

// show/hide PART...: the parts a scene can show.
const std::vector<std::string>& sceneParts();
std::vector<std::string> decodeParts(ParamDict& p);

// camera [orbit=DEG] [elevation=DEG] [distance=D] [fov=DEG] [height=H] [fit] [ortho|persp] [reset]
struct CameraArgs {
  std::optional<double> orbit;      // azimuth around z, degrees
  std::optional<double> elevation;  // above the ground plane, degrees
  std::optional<double> distance;   // eye to target; setting it turns fitting off
  std::optional<double> fov;        // vertical field of view, degrees (perspective)
  std::optional<double> height;     // visible height (orthographic); turns fitting off
  std::optional<bool> ortho;        // ortho / persp
  bool fit = false;                 // frame the whole scene again
  bool reset = false;               // back to the defaults first
};
CameraArgs decodeCamera(ParamDict& p);

// style [NAME=VALUE]...: colours, widths, the rope radius and finger markers.
struct StyleArgs {
  std::map<std::string, Rgba> colours;   // background, rope, start, end, diagram, labels, exterior, fingers
  std::map<std::string, double> numbers;  // radius, stroke, label_size, finger_size, gap
  std::optional<std::string> fingerShape;  // fingertip | sphere
  std::optional<bool> gradient;             // colour along the string
};
const std::vector<std::string>& styleColourNames();
const std::vector<std::string>& styleNumberNames();
StyleArgs decodeStyle(ParamDict& p);

// size WxH | size W H
struct SizeArgs {
  int width = 0;
  int height = 0;
};
SizeArgs decodeSize(ParamDict& p);

// msaa 0|1|2|4|off|on: samples per pixel (1 and 0 and off mean none).
int decodeMsaa(ParamDict& p);

// render "FILE.png"
struct OutputArgs {
  std::string path;
  SourceLoc loc;
};
OutputArgs decodeRender(ParamDict& p);

// export [svg|obj|glb|stl|ply|json] "FILE": the format word is optional when the
// file's extension names it.
struct ExportArgs {
  std::string format;
  std::string path;
  SourceLoc loc;
  // export motion KIND "m.json" [fps=30]: the certified tying motion as JSON.
  std::string motion;  // fold-sliding, fold-fixed, weave or untangle; empty otherwise
  double fps = 30;
};
const std::vector<std::string>& exportFormats();
ExportArgs decodeExport(ParamDict& p);

// print ITEM...: a bare word names an analysis value; anything else prints as text.
struct PrintItem {
  bool query = false;  // a bare word: an analysis value
  std::string name;    // the query, or the text
  SourceLoc loc;
};
const std::vector<std::string>& printQueries();
// False for the queries about settings (view, size, camera), which need no knot.
bool queryNeedsKnot(const std::string& query);
std::vector<PrintItem> decodePrint(ParamDict& p);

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

// expect golden "NAME.png" [tolerance=PRESET] [channel=N] [pixels=N] [ratio=R]
// expect QUERY=VALUE...: analysis values, as `print QUERY` prints them.
struct ExpectArgs {
  std::string golden;  // empty for value expectations
  Tolerance tolerance;
  SourceLoc loc;
  struct ValueCheck {
    std::string query;
    std::string expected;
    SourceLoc loc;
  };
  std::vector<ValueCheck> values;
};
ExpectArgs decodeExpect(ParamDict& p);

// Everything the show/hide/view/camera/style/size/msaa commands set: what the next
// render draws. Unset optionals keep the renderer's defaults.
struct SceneSettings {
  std::string view = "lift";
  std::map<std::string, bool> parts;  // shown (true) or hidden (false); absent: default
  CameraArgs camera;                  // accumulated (fit/reset are applied, then cleared)
  StyleArgs style;                    // accumulated
  int width = 800;
  int height = 600;
  int msaa = 4;

  void apply(const CameraArgs& c);
  void apply(const StyleArgs& s);
  // Whether a part is shown, given the default when nothing was said.
  bool shown(const std::string& part, bool def) const;
};

// The longest side an image may have, in pixels.
constexpr int kMaxImageSide = 8192;

// Throws ScriptError for a core error about `v`, pointing into v's text when the error
// carries an offset and v is a plain literal. Exit 2 for input errors, 3 otherwise.
[[noreturn]] void throwCoreError(const core::Error& e, const Value& v, const std::string& prefix = {});
// The same, located at `loc`.
[[noreturn]] void throwCoreError(const core::Error& e, const SourceLoc& loc, const std::string& prefix = {});

}  // namespace knot::app
