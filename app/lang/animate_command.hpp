#pragma once
// The script commands of animations: `animate`, `camkey` (a key-framed camera pose) and
// `keyframe` (a named keyframe shown as a caption), decoded from a ParamDict. Shared by
// the Interpreter and the CheckTarget (docs/language.md, docs/animation.md).

#include <optional>
#include <string>
#include <vector>

#include "app/lang/commands.hpp"
#include "app/exec/args.hpp"
#include "app/exec/motions.hpp"
#include "app/lang/param_dict.hpp"
#include "app/exec/progress.hpp"

namespace knot::app {

// animate MOTION "OUT"... [frames=N|A-B] [fps=F] [duration=S] [easing=E] [loop=on|off]
//         [captions=on|off] [progress=auto|bar|json|none] [crf=N] [motion_json="m.json"]
//         [motion parameters]
struct AnimateCommand {
  AnimateArgs args;  // the options, outputs and encoder settings
  SourceLoc loc;
};
// Reads the arguments; keys and keyframes gathered by earlier camkey/keyframe commands
// are added by the caller.
AnimateCommand decodeAnimate(ParamDict& p);

// camkey TIME [orbit=DEG] [elevation=DEG] [distance=D] [fov=DEG]: fields not given are
// those of the camera the animation starts from (`base`). camkey clear forgets the keys.
struct CamkeyArgs {
  bool clear = false;
  double time = 0;
  std::optional<double> orbit, elevation, distance, fov;
  // The key's pose, from `base` with the given fields replaced.
  core::CameraKey resolve(const core::CameraPose& base) const;
};
CamkeyArgs decodeCamkey(ParamDict& p);

// keyframe TIME "NAME" [caption="TEXT"] [hold=S], or keyframe clear.
struct KeyframeArgs {
  bool clear = false;
  core::Keyframe keyframe;
};
KeyframeArgs decodeKeyframe(ParamDict& p);

// Parses a `frames` value: a count N, a range A-B written bare (frames=100-199, which the
// evaluator would read as a subtraction, so the source text decides) or a string "A-B".
core::Result<core::FramesOption> framesOptionOf(const Value& v);

}  // namespace knot::app
