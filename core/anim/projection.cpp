#include "core/anim/projection.hpp"

#include <cmath>

#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "core/anim/rotation.hpp"

namespace ink {

CameraView cameraView(const Camera& camera) {
  CameraView v;
  v.sceneToCamera = glm::transpose(rotationOf(camera.orientation));
  v.position = camera.position;
  v.focalLength = kRestFocalLength * camera.zoom;
  return v;
}

ProjectedPoint project(const CameraView& view, const glm::dvec3& point) {
  const glm::dvec3 p = view.sceneToCamera * (point - view.position);
  ProjectedPoint out;
  out.depth = p.z;
  out.inFront = p.z >= kNearDepth;
  if (!out.inFront) return out;
  out.scale = view.focalLength / p.z;
  out.picture = Vec2{p.x, p.y} * out.scale;
  return out;
}

void placeDrawing(std::vector<Stroke>& drawing, const Placement& placement) {
  const double c = std::cos(glm::radians(placement.roll)) * placement.scale;
  const double s = std::sin(glm::radians(placement.roll)) * placement.scale;
  const float widthScale = float(placement.scale);
  for (Stroke& stroke : drawing) {
    stroke.samples.clear();
    for (Vec2& q : stroke.path.points)
      q = placement.origin + Vec2{c * q.x - s * q.y, s * q.x + c * q.y};
    for (float& w : stroke.path.widths) w *= widthScale;
  }
}

}  // namespace ink
