#pragma once
// Relative angles: how the camera sees an instance, as the yaw and pitch channel values of its
// model and the roll of its drawing in the picture plane. Conventions in docs/animation.md.
#include <glm/mat3x3.hpp>

#include "core/anim/scene.hpp"

namespace ink {

struct ViewAngles {
  double yaw = 0;    // 0..360: 0 = we see the model's front, 90 = the side on the right of the front drawing
  double pitch = 0;  // -90..90: positive = we see it from above
  double roll = 0;   // rotation of the drawing in the picture plane, degrees, clockwise on screen
};

/// The instance's view angles from the camera: yaw and pitch of the line of sight (camera to
/// instance origin) in the instance's frame, roll from the camera's turn about that line and
/// the instance's own roll (which is always in the picture plane).
ViewAngles viewAngles(const Instance& instance, const Camera& camera);

/// The same for any object at `position` whose frame the rotation `orientation` maps to scene
/// axes (a posed bone's rest-relative frame, level 2); the roll is the camera's alone.
ViewAngles viewAnglesOf(const glm::dmat3& orientation, const glm::dvec3& position, const Camera& camera);
/// The same with the camera's rotation (rotationOf its orientation) given: a tree's thousands
/// of branches see one camera, whose rotation is then made once a frame.
ViewAngles viewAnglesOf(const glm::dmat3& orientation, const glm::dvec3& position, const Camera& camera,
                        const glm::dmat3& cameraRotation);

/// `degrees` wrapped to 0 <= a < 360.
double wrapDegrees360(double degrees);

}  // namespace ink
