#include "core/anim/anchor_placement.hpp"

#include <glm/geometric.hpp>

#include "core/anim/view_angles.hpp"

namespace ink {

std::optional<Vec2> placedAnchor(const CameraView& view, const Camera& camera, const Instance& instance,
                                 Vec2 anchor) {
  const ProjectedPoint origin = project(view, instance.position);
  if (!origin.inFront) return std::nullopt;
  const Placement placement{origin.picture, origin.scale, viewAngles(instance, camera).roll, origin.depth};
  return drawingTransform(placement)(anchor);
}

std::optional<Vec2> originForAnchor(const CameraView& view, const Camera& camera, const Instance& instance,
                                    Vec2 anchor, Vec2 picture) {
  // Scale and roll change slowly with where the origin is: start from the instance's own and
  // correct a few times (each step lands within a small fraction of a pixel of the last).
  Instance at = instance;
  std::optional<Vec2> best;
  for (int step = 0; step < 4; ++step) {
    const std::optional<Vec2> placed = placedAnchor(view, camera, at, anchor);
    const ProjectedPoint origin = project(view, at.position);
    if (!placed || !origin.inFront) return best;
    const std::optional<Vec2> next = pictureToPlane(view, picture - (*placed - origin.picture), at.position.z);
    if (!next) return best;
    best = next;
    if (glm::length(*next - Vec2{at.position.x, at.position.y}) < 1e-6) break;
    at.position.x = next->x, at.position.y = next->y;
  }
  return best;
}

}  // namespace ink
