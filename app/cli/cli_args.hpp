#pragma once
// The options every subcommand shares, read from the command line into the executor's
// typed arguments (app/exec/args.hpp, render/scene_spec.hpp): the same structs the
// script commands decode into, parsed with the same values (app/exec/values.hpp).

#include <optional>
#include <string>

#include "app/cli/cli.hpp"
#include "app/exec/args.hpp"
#include "app/exec/identify_report.hpp"
#include "core/codes/invariants.hpp"
#include "render/scene_spec.hpp"

namespace knot::app {

// Each reader consumes its options from `args` and returns a usage message for a bad
// value, or nothing.

// --cut N --table FILE --column NAME.
std::optional<std::string> readKnotOptions(ArgList& args, KnotArgs& knot);
// The one KNOT positional (after every option was read): "takes one KNOT" otherwise.
// "@FILE" reads the knot (a name or a code, over any number of lines) from FILE and "-"
// from standard input, for codes too long for a command line; KnotArgs::source says so.
std::optional<std::string> readKnotPositional(ArgList& args, KnotArgs& knot, const std::string& command);
// --jones auto|force|skip and --invariants auto|force|skip (core/codes/invariants.hpp).
std::optional<std::string> readInvariantOptions(ArgList& args, core::InvariantOptions& options);
// Prints an error about the knot, pointing into its text (from a file or standard input:
// SOURCE:LINE:COLUMN, and an excerpt of a long line), and returns its exit code.
int reportKnotError(const core::Error& e, const KnotArgs& knot);
// The knot of a naming command (`info`, `identify`): its knot options, --jones and
// --invariants and its KNOT read into `knot`, then resolved and named (nameKnotArgs, with
// progress on a terminal). On an error: printed, its exit code in `exitCode`, nothing
// returned.
std::optional<NamedKnot> readNamedKnot(ArgList& args, const std::string& command, KnotArgs& knot, int& exitCode);
// --layout balanced|paper|compact|minimal.
std::optional<std::string> readLayoutOption(ArgList& args, LayoutArgs& layout);
// --smooth: the smooth lift.
void readLiftOption(ArgList& args, core::LiftSpec& lift);
// What an image shows and how: --view V (if `withView`), --size WxH, --samples N,
// --background C, --spheres, --no-fingers, --no-grid, --axes, --cells, --exterior,
// --gradient, --no-labels, --ortho, --azimuth D, --elevation D, --height-scale S,
// --label-size PX.
std::optional<std::string> readSceneOptions(ArgList& args, render::SceneSpec& scene, bool withView);
// -o FILE (also --output FILE): every one given.
std::vector<std::string> readOutputs(ArgList& args);

}  // namespace knot::app
