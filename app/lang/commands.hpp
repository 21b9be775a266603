#pragma once
// The arguments of each script command, decoded from a ParamDict into the typed structs
// the executor takes (app/exec/args.hpp, render/scene_spec.hpp), with the source
// locations the interpreter points its errors at. Shared by the Interpreter and the
// CheckTarget, so a check accepts exactly what a run accepts.

#include <optional>
#include <string>
#include <vector>

#include "app/exec/args.hpp"
#include "app/exec/session.hpp"
#include "app/exec/golden.hpp"
#include "app/exec/values.hpp"
#include "app/lang/param_dict.hpp"
#include "core/base/result.hpp"
#include "render/scene_spec.hpp"

namespace knot::app {

// knot NAME | knot gauss "CODE" | knot dt "CODE" [cut=N] [table="FILE"] [column=NAME]
struct KnotCommand {
  KnotArgs args;
  Value spec;        // the name or the code, with its location
  SourceLoc cutLoc;  // where cut= was written (the knot's name if it was not)
  SourceLoc tableLoc;  // where table= was written (the knot's name if it was not)
};
KnotCommand decodeKnot(ParamDict& p);
// Throws a knot's resolution error where it points: at cut= for the cut, at table= for
// the table, else into the knot's text.
[[noreturn]] void throwKnotError(const core::Error& e, const KnotCommand& k);

// layout balanced [relax=N] [bends=on|off] [tail=L]
// layout paper [rerouting=tight|loose] [step=exterior|interior|final]
// layout aligned [from=balanced|paper] [sequence=N]
struct LayoutCommand {
  LayoutArgs args;
  SourceLoc loc;
};
const std::vector<std::string>& paperSteps();
LayoutCommand decodeLayout(ParamDict& p);

// lift polygonal|smooth [samples=N]
struct LiftCommand {
  core::LiftSpec spec;
  SourceLoc loc;
};
LiftCommand decodeLift(ParamDict& p);

// view diagram|lift|both|top
const std::vector<std::string>& viewNames();
render::View decodeView(ParamDict& p);

// show/hide PART...
std::vector<render::ScenePart> decodeParts(ParamDict& p);

// camera [orbit=DEG] [elevation=DEG] [distance=D] [fov=DEG] [height=H] [fit] [ortho|persp] [reset]
struct CameraArgs {
  render::SceneCamera set;  // the fields given
  bool fit = false;         // frame the whole scene again (forget distance and height)
  bool reset = false;       // back to the defaults first
};
CameraArgs decodeCamera(ParamDict& p);
// Applies a camera command to the accumulated camera.
void applyCamera(render::SceneCamera& camera, const CameraArgs& c);

// style [NAME=VALUE]...: colours, widths, the rope radius, height scale and finger markers.
const std::vector<std::string>& styleColourNames();
const std::vector<std::string>& styleNumberNames();
render::SceneStyle decodeStyle(ParamDict& p);

// size WxH | size W H
ImageSize decodeSize(ParamDict& p);
// Sets the spec's size (and that it was given).
void applySize(render::SceneSpec& spec, const ImageSize& size);

// title "TEXT" | title off: the title of every image and animation frame (none: off, or "").
std::optional<std::string> decodeTitle(ParamDict& p);

// msaa 0|1|2|4|8|16|off|on: samples per pixel (1 and 0 and off mean none).
int decodeMsaa(ParamDict& p);

// render "FILE.png"
struct OutputArgs {
  std::string path;
  SourceLoc loc;
};
OutputArgs decodeRender(ParamDict& p);

// export [svg|obj|glb|stl|ply|json] "FILE": the format word is optional when the
// file's extension names it; export motion KIND "m.json" [fps=30].
struct ExportCommand {
  ExportArgs args;
  SourceLoc loc;
};
ExportCommand decodeExport(ParamDict& p);

// print ITEM...: a bare word names an analysis value; anything else prints as text.
struct PrintItem {
  std::optional<Query> query;  // a bare word: an analysis value
  std::string text;            // the text, for anything else
  SourceLoc loc;
};
std::vector<PrintItem> decodePrint(ParamDict& p);

// expect golden "NAME.png" [tolerance=PRESET] [channel=N] [pixels=N] [ratio=R]
// expect QUERY=VALUE...: analysis values, as `print QUERY` prints them.
struct ExpectArgs {
  std::string golden;  // empty for value expectations
  Tolerance tolerance;
  SourceLoc loc;
  struct ValueCheck {
    Query query;
    std::string name;
    std::string expected;
    SourceLoc loc;
  };
  std::vector<ValueCheck> values;
};
ExpectArgs decodeExpect(ParamDict& p);
// The name of an expectation as a test case: the golden as the script names it
// ("overhand_lift.png"), or the values checked ("crossings=3 code=\"1+ 2- 3+ 1- 2+ 3-\"").
std::string expectName(const ExpectArgs& e);

// Where the settings of a session were chosen (invalid: never chosen), for locating its
// errors.
struct SettingLocations {
  SourceLoc knot, layout, lift;
};
// Throws a Session's error at what it is about: an input error about the layout or the
// lift at that command, else at `loc`, with notes naming where the knot and the methods
// were chosen when the error comes from building them.
[[noreturn]] void throwSessionError(const core::Error& e, const SourceLoc& loc, const SettingLocations& at,
                                    const Session& session);

// Throws ScriptError for a core error about `v`, pointing into v's text when the error
// carries an offset and v is a plain literal. Exit 2 for user-side errors, 3 otherwise.
[[noreturn]] void throwCoreError(const core::Error& e, const Value& v, const std::string& prefix = {});
// The same, located at `loc`.
[[noreturn]] void throwCoreError(const core::Error& e, const SourceLoc& loc, const std::string& prefix = {});

}  // namespace knot::app
