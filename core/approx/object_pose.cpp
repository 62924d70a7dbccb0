// ApproxPose's formula as one affine map:
//   view(p) = pivot + Mt + MR MS (c + Ot + OR OS (p - c) - pivot)
//           = (MR MS OR OS) p + pivot + Mt + MR MS (c + Ot - OR OS c - pivot).
#include "core/approx/object_pose.hpp"

#include <cmath>

#include <glm/matrix.hpp>

#include "core/anim/rotation.hpp"

namespace ink {

namespace {

glm::dmat3 turnAndScale(const Transform3& t) {
  glm::dmat3 s(1.0);
  s[0][0] = t.scale.x;
  s[1][1] = t.scale.y;
  s[2][2] = t.scale.z;
  return rotationOf({t.rotate.x, t.rotate.y, t.rotate.z}) * s;
}

}  // namespace

ObjectToView objectToView(const ApproxPose& pose, std::size_t index, const glm::dvec3& centre,
                          const glm::dvec3& pivot) {
  static const Transform3 kRest;
  const Transform3& object = index < pose.objects.size() ? pose.objects[index] : kRest;
  const glm::dmat3 m = turnAndScale(pose.model), o = turnAndScale(object);
  ObjectToView v;
  v.linear = m * o;
  v.offset = pivot + pose.model.translate + m * (centre + object.translate - o * centre - pivot);
  const double det = glm::determinant(v.linear);
  v.normals = det != 0 ? glm::transpose(glm::inverse(v.linear)) : glm::dmat3(1.0);
  return v;
}

ObjectToView restToView() { return ObjectToView{}; }

bool usable(const ObjectToView& place) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(place.linear[c][r]) || !std::isfinite(place.normals[c][r])) return false;
  if (!std::isfinite(place.offset.x) || !std::isfinite(place.offset.y) || !std::isfinite(place.offset.z)) return false;
  const double det = glm::determinant(place.linear);
  return std::isfinite(det) && std::abs(det) > 1e-300;
}

}  // namespace ink
