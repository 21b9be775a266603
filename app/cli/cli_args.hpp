#pragma once
// The options every subcommand shares, read from the command line into the executor's
// typed arguments (app/exec/args.hpp, render/scene_spec.hpp): the same structs the
// script commands decode into, parsed with the same values (app/exec/values.hpp).

#include <optional>
#include <string>

#include "app/cli/cli.hpp"
#include "app/exec/args.hpp"
#include "render/scene_spec.hpp"

namespace knot::app {

// Each reader consumes its options from `args` and returns a usage message for a bad
// value, or nothing.

// --cut N --table FILE --column NAME.
std::optional<std::string> readKnotOptions(ArgList& args, KnotArgs& knot);
// The one KNOT positional (after every option was read): "takes one KNOT" otherwise.
std::optional<std::string> readKnotPositional(ArgList& args, KnotArgs& knot, const std::string& command);
// --layout balanced|paper.
std::optional<std::string> readLayoutOption(ArgList& args, LayoutArgs& layout);
// --smooth: the smooth lift.
void readLiftOption(ArgList& args, core::LiftSpec& lift);
// What an image shows and how: --view V (if `withView`), --size WxH, --samples N,
// --background C, --spheres, --no-fingers, --no-grid, --axes, --cells, --exterior,
// --gradient, --no-labels, --ortho, --azimuth D, --elevation D, --height-scale S,
// --label-size PX, --stroke-width W, --title TEXT, --shadows/--no-shadows,
// --outline/--no-outline.
std::optional<std::string> readSceneOptions(ArgList& args, render::SceneSpec& scene, bool withView);
// -o FILE (also --output FILE): every one given.
std::vector<std::string> readOutputs(ArgList& args);

}  // namespace knot::app
