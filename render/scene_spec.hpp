#pragma once
// The scene spec: what an image shows (view, parts), how (style) and from where (camera),
// as plain typed data, and the one function that turns a spec and the pipeline's
// certified results into scenes, cameras and images. Scripts and the command line fill
// the same spec; docs/cli.md lists its defaults.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.hpp"
#include "core/pipeline/pipeline.hpp"
#include "render/camera.hpp"
#include "render/construction_scene.hpp"
#include "render/frame_layout.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"
#include "render/views.hpp"

namespace knot::render {

class Renderer;

// The parts a scene can show or hide.
enum class ScenePart { Diagram, Rope, Fingers, Labels, Cells, Grid, Axes, Exterior, Ends, Vertices, DragLine };

// Every part's name ("diagram", "rope", …, "dragline"), in documentation order.
const std::vector<std::string>& scenePartNames();
std::optional<ScenePart> scenePartFromName(std::string_view name);

// Colours, sizes and shapes; unset fields keep the defaults.
struct SceneStyle {
  std::optional<Color> background, rope, start, end, diagram, exterior, labels, fingers;
  std::optional<double> radius;      // rope radius, world units
  std::optional<double> stroke;      // diagram stroke width, diagram units
  std::optional<double> labelSize;   // crossing label glyph height, pixels
  std::optional<double> fingerSize;  // fingertip radius, world units
  std::optional<double> gap;         // clearance each side of an over strand, stroke widths
  std::optional<double> heightScale; // lift heights for display (0 or unset: automatic for
                                     // images, true heights for meshes)
  std::optional<FingerShape> fingerShape;
  std::optional<bool> gradient;      // colour along the string (the rope's default: on)
  std::optional<bool> shadows;       // shadows and contact darkening (default: on in tying
                                     // animations, off elsewhere)
  std::optional<bool> outline;       // a dark outline along the rope's silhouette (off)

  // Takes every field `more` sets. A plain rope colour turns the gradient off, unless
  // `more` asks for it too.
  void apply(const SceneStyle& more);
  bool empty() const;
};

// The lift camera; unset fields are fitted (distance, height) or the defaults.
struct SceneCamera {
  std::optional<double> azimuth;      // degrees about +z, from +x (default −60)
  std::optional<double> elevation;    // degrees above the ground plane (default 35)
  std::optional<double> distance;     // eye to target; set: no fitting
  std::optional<double> fov;          // vertical field of view, degrees (default 35)
  std::optional<double> orthoHeight;  // visible height (orthographic); set: no fitting
  std::optional<Projection> projection;
};

// Everything the next image shows.
struct SceneSpec {
  View view = View::Lift;
  std::map<ScenePart, bool> parts;  // shown (true) or hidden (false); absent: the view's default
  SceneStyle style;
  SceneCamera camera;
  int width = 1280;
  int height = 720;
  bool sizeGiven = false;  // the size was set (size WxH, --size): GIF-only animations keep it
  int samples = 4;  // MSAA samples per pixel (1: none)
  // A title drawn in a band of its own at the top of every image and animation frame.
  std::optional<std::string> title;

  // Whether a part is shown, given the default when nothing was said.
  bool shown(ScenePart part, bool def) const;
  // The ViewOptions of views.hpp this spec gives, for a smooth or polygonal rope.
  ViewOptions viewOptions(bool smoothRope) const;
};

// What a scene shows: the pipeline's certified results, and the paper construction's
// step to draw instead of the finished diagram (layout paper step=…).
struct SceneContent {
  const core::BuildResult& built;
  std::optional<ConstructionStep> step;
};

// The scene of one view (Diagram, Lift or Top; Both is two of them side by side):
// the diagram with labels, cells, exterior, ends, grasp vertices and the drag line of an
// aligned diagram; or the lift's rope with fingers at its grasp vertices (the diagram's
// corners, paper §3), ground grid, axes, the diagram beneath (top view) and the drag line
// in 3D.
Scene buildScene(const SceneContent& content, const SceneSpec& spec, View view);

// The camera of one view of a scene built by buildScene at `aspect` (width / height).
Camera sceneCamera(const Scene& scene, const SceneSpec& spec, View view, double aspect);

// Whether the spec can draw `step`: a construction step is drawn by the diagram view
// only (Error::input otherwise).
core::Result<void> checkSceneStep(const SceneSpec& spec, std::optional<ConstructionStep> step);

// Renders the spec's view (Both: the diagram left, the lift right), under the spec's
// title in a band of its own (render/frame_layout.hpp) when it has one. `liftCamera`, if
// given, replaces the lift camera (animation frames). Error::input for a construction
// step with a view other than the diagram.
core::Result<Image> renderScene(Renderer& renderer, const SceneContent& content, const SceneSpec& spec,
                                const Camera* liftCamera = nullptr);

// The width of the lift part of an image of the spec (the right half for Both).
int liftViewWidth(const SceneSpec& spec);
// The height of the picture of an image of the spec: its height less the title band.
int pictureHeight(const SceneSpec& spec);

// The title band of a width × height image, laid out (wrapped onto at most two lines):
// its lines and height (none and 0 without a title).
struct TitleBand {
  std::vector<BandLine> lines;
  int height = 0;
};
core::Result<TitleBand> titleBand(const std::optional<std::string>& title, int width, int height);

}  // namespace knot::render
