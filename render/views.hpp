#pragma once
// Standard views of a knot: the diagram alone, the lift alone, both side by side, and the
// lift seen from above with the diagram beneath it. Builds scenes and cameras from core
// data, so the CLI and the command language share one path.

#include <optional>
#include <string>

#include "core/diagram/diagram.hpp"
#include "core/base/result.hpp"
#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"

namespace knot::render {

// Which view to draw.
enum class View {
  Diagram,  // the 2D diagram, orthographic from above
  Lift,     // the 3D lift as a rope with fingers, perspective
  Both,     // diagram left, lift right, in one image
  Top,      // the lift seen from above, the diagram drawn beneath it
};

// Parses "diagram", "lift", "both" or "top".
core::Result<View> parseView(const std::string& name);
std::string viewName(View v);

// Controls shared by every view.
struct ViewOptions {
  int width = 1280;
  int height = 720;
  Color background = Color::hex(0xffffff);
  int samples = 4;
  DiagramStyle diagramStyle;                 // strokes, gaps, labels of the diagram
  bool smoothRope = false;                   // smoothed tube instead of sharp bends
  // Display scale of the lift's heights (z). 0 = automatic: heights are shrunk so the
  // lift is at most 35 % as tall as its diagram is wide (1 = true heights). A positive
  // z-scale keeps the projection and every over/under order, so the picture is still a
  // lift of the same diagram.
  double heightScale = 0;
  bool ropeGradient = true;                  // colour along the string
  bool fingers = true;                       // a marker at each grasp vertex
  FingerShape fingerShape = FingerShape::Fingertip;
  bool grid = true;                          // ground grid under the lift
  bool axes = false;                         // x/y/z axes at the origin
  double azimuthDeg = -60;                   // lift camera orbit
  double elevationDeg = 35;                  // lift camera elevation
  Projection projection = Projection::Perspective;
  // The rope's look: a plain colour (the default material's if unset), the gradient's
  // ends, and its radius (0: 1.2 % of the chain's diameter).
  std::optional<Color> ropeColor;
  Color ropeStartColor = Color::hex(0x2a6fdb);
  Color ropeEndColor = Color::hex(0xd9352b);
  double ropeRadius = 0;
  // The fingers' colour (the shape's default if unset) and fingertip radius (0: 1.4
  // rope radii).
  std::optional<Color> fingerColor;
  double fingerSize = 0;
  // Depth cues of the lit views (Effects: shadows with contact darkening, the rope's
  // outline); off by default, on by default in tying animations.
  bool shadows = false;
  bool outline = false;
};

// The Effects a scene drawn with `options` asks for.
Effects viewEffects(const ViewOptions& options);

// The grasp vertices of a lift: every interior vertex of the chain (paper §3 grasps the
// polygon at its vertices), plus the two ends; of a smooth lift, the points at the
// diagram's corners (not the subdivision points along its segments).
std::vector<Eigen::Vector3d> graspPoints(const core::Lift& lift);

// A scene holding the diagram alone, and the camera that frames it from above.
Scene diagramScene(const core::Diagram& diagram, const ViewOptions& options);
Camera diagramCamera(const Scene& scene, const ViewOptions& options, double aspect);

// The height scale a view uses for a lift (heightScale, or the automatic one).
double liftHeightScale(const core::Lift& lift, const ViewOptions& options);

// A scene holding the lift as a rope, its fingers at the grasp points (graspPoints: on a
// smoothed lift, the diagram's corners, at the rope's height) and the ground grid.
Scene liftScene(const core::Lift& lift, const ViewOptions& options);

Camera liftCamera(const Scene& scene, const ViewOptions& options, double aspect);

// The lift from above with the diagram drawn flat beneath it.
Scene topScene(const core::Diagram& diagram, const core::Lift& lift, const ViewOptions& options);
// The diagram beneath a lift: pale strokes wider than the rope, just under its lowest point.
Node topDiagramNode(const core::Diagram& diagram, const core::Lift& lift, const ViewOptions& options);


}  // namespace knot::render
