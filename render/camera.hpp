#pragma once
// Cameras: perspective or orthographic, placed by orbit (azimuth), elevation and distance
// around a target, with z up. Plain data; matrices are computed on demand.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace knot::render {

struct Scene;
struct BoundingBall;

// Perspective or orthographic projection.
enum class Projection { Perspective, Orthographic };

// A camera looking at `target` from azimuth/elevation/distance (z is up).
struct Camera {
  Projection projection = Projection::Perspective;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double azimuthDeg = -60;   // orbit angle around z, from the +x axis
  double elevationDeg = 35;  // angle above the xy plane; 90 looks straight down
  double distance = 4;       // from the target to the eye
  double fovYDeg = 35;       // vertical field of view (perspective)
  double orthoHeight = 2;    // visible height in world units (orthographic)

  // The eye position.
  Eigen::Vector3d eye() const;
  // World → view matrix (right-handed, looking down -z).
  Eigen::Matrix4d viewMatrix() const;
  // View → clip matrix for an aspect ratio width/height, with near/far planes that
  // enclose a sphere of radius `depthRadius` around the target.
  Eigen::Matrix4d projectionMatrix(double aspect, double depthRadius) const;
};

// The camera moved (target, distance or orthoHeight) so the whole scene fits the image
// with a margin (1.1 = 10 % spare), keeping the direction of view.
Camera fitToScene(const Camera& camera, const Scene& scene, double aspect, double margin = 1.1);
// The same for balls (what fitToScene fits: sceneBalls of the scene), so that a framing
// can fit points without building a scene.
Camera fitToBalls(const Camera& camera, const std::vector<BoundingBall>& balls, double aspect, double margin = 1.1);

// The camera moved back from its target (a larger distance, or orthoHeight), never
// closer, until every bounding ball of `scene` is inside the image with `margin`; target
// and direction kept.
Camera enclose(const Camera& camera, const Scene& scene, double aspect, double margin = 1.1);

// Projects a world point with view and projection matrices to pixel coordinates
// (x right, y down) in a w×h image; z is the NDC depth.
Eigen::Vector3d projectToPixels(const Eigen::Matrix4d& viewProj, const Eigen::Vector3d& p, int w, int h);

}  // namespace knot::render
