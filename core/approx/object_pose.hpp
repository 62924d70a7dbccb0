#pragma once
// Where an object's points go in an extreme: the extreme's pose of the model and of the object
// (core/approx/approx_spec.hpp, ApproxPose) as one affine map from object space to the view
// (model px, x right, y down, z away from the viewer; the view looks along +z, orthographic).
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/approx/approx_spec.hpp"

namespace ink {

struct ObjectToView {
  glm::dmat3 linear{1.0};      // rotation and scale
  glm::dvec3 offset{0, 0, 0};  // view = linear * p + offset
  glm::dmat3 normals{1.0};     // inverse transpose of `linear`, for normals (renormalise)

  glm::dvec3 point(const glm::dvec3& p) const { return linear * p + offset; }
};

/// The map of object `index` under `pose` (ApproxPose's formula), with `centre` the object's
/// centre (ApproxMesh::centre) and `pivot` the model's.
ObjectToView objectToView(const ApproxPose& pose, std::size_t index, const glm::dvec3& centre,
                          const glm::dvec3& pivot);
/// The same for an object with no pose given (identity transforms).
ObjectToView restToView();
/// False when a map holds a value that is not a number or cannot be undone (a zero scale):
/// rays and silhouettes skip such an object rather than draw garbage.
bool usable(const ObjectToView& place);

}  // namespace ink
