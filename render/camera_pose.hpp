#pragma once
// Bridges core::CameraPose (plain data, animated by core/motion/timeline.hpp) and render::Camera,
// plus the camera helpers animations need: fitting a pose to a scene with a fixed target,
// and a caption label pinned to a screen position.

#include "core/motion/timeline.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"

namespace knot::render {

// The renderer's camera for a pose (same angles, target, distance and field of view).
Camera cameraFromPose(const core::CameraPose& pose, Projection projection = Projection::Perspective,
                      double orthoHeight = 2);

// The pose of a camera.
core::CameraPose poseFromCamera(const Camera& camera);

// The smallest distance at which the camera, looking at pose.target from the pose's
// direction, sees every corner of the scene's bounds with a margin (1.1 = 10 % spare).
double fitDistance(const Scene& scene, const core::CameraPose& pose, double aspect, double margin = 1.08);

// A label whose anchor projects to pixel (x, y) of a w×h image seen through `camera`
// (at the depth of the camera's target), e.g. a caption at the bottom centre.
Label screenLabel(const Camera& camera, int w, int h, double x, double y, std::string text, float pixelSize);

}  // namespace knot::render
