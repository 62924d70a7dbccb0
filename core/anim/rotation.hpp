#pragma once
// Rotation matrices of the scene frame: +x right, +y down, +z into the screen (away from the
// camera at rest). The frame is right-handed; all angles in degrees.
#include <glm/mat3x3.hpp>

#include "core/anim/scene.hpp"

namespace ink {

/// Right-hand rotations about the axes: rotateY(a) takes +z towards +x, rotateX(a) takes +y
/// towards +z (the view axis tips up, towards -y), rotateZ(a) takes +x towards +y (clockwise
/// on screen, since +y is down).
glm::dmat3 rotateX(double degrees);
glm::dmat3 rotateY(double degrees);
glm::dmat3 rotateZ(double degrees);

/// Yaw, then pitch about the turned X axis, then roll about the turned view axis:
/// rotateY(yaw) * rotateX(pitch) * rotateZ(roll). Maps object axes to scene axes.
glm::dmat3 rotationOf(const Orientation& o);

}  // namespace ink
