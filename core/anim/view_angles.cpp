#include "core/anim/view_angles.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "core/anim/rotation.hpp"

namespace ink {

double wrapDegrees360(double degrees) {
  // Within a turn either way fmod gives the angle itself (-0 included): skip the call there.
  double a = degrees > -360.0 && degrees < 360.0 ? degrees : std::fmod(degrees, 360.0);
  if (a < 0) a += 360;
  return a >= 360 ? 0 : a;
}

ViewAngles viewAnglesOf(const glm::dmat3& orientation, const glm::dvec3& position, const Camera& camera) {
  return viewAnglesOf(orientation, position, camera, rotationOf(camera.orientation));
}

ViewAngles viewAnglesOf(const glm::dmat3& orientation, const glm::dvec3& position, const Camera& camera,
                        const glm::dmat3& cameraRotation) {
  const glm::dmat3 toInstance = glm::transpose(orientation);
  const glm::dmat3 cameraInInstance = toInstance * cameraRotation;

  // Direction from the object to the camera, in the object's frame (at rest: -z).
  glm::dvec3 toCamera = toInstance * (camera.position - position);
  const double distance = glm::length(toCamera);
  toCamera = distance > 1e-9 ? toCamera / distance : -cameraInInstance[2];

  ViewAngles a;
  a.yaw = wrapDegrees360(glm::degrees(std::atan2(toCamera.x, -toCamera.z)));
  a.pitch = glm::degrees(std::asin(std::clamp(-toCamera.y, -1.0, 1.0)));

  // The camera that sees the model's drawing at (yaw, pitch) upright orbits the rest camera
  // by -yaw and -pitch. What the real camera adds is a turn about the line of sight: the
  // drawing's x axis, seen by the real camera, gives the picture-plane roll. That axis is
  // column 0 of rotateY(-yaw) * rotateX(-pitch); rotateX's column 0 is exactly (1, 0, 0), so it
  // is rotateY(-yaw) * (1, 0, 0): the sums glm's product forms, without the pitch's sin and cos.
  const glm::dvec3 uprightX = rotateY(-a.yaw) * glm::dvec3{1, 0, 0};
  const glm::dvec3 drawingX = glm::transpose(cameraInInstance) * uprightX;
  a.roll = glm::degrees(std::atan2(drawingX.y, drawingX.x));
  return a;
}

ViewAngles viewAngles(const Instance& instance, const Camera& camera) {
  // The instance's roll stays in the picture plane, so only yaw and pitch turn it in 3D.
  ViewAngles a = viewAnglesOf(rotateY(instance.orientation.yaw) * rotateX(instance.orientation.pitch),
                              instance.position, camera);
  a.roll += instance.orientation.roll;
  return a;
}

}  // namespace ink
