#pragma once
// The stage: instances of models placed in 3D and the virtual camera looking at them.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/rig/bone.hpp"

namespace ink {

/// Orientation as yaw (about the vertical Y axis), pitch (about X) and roll (about the view
/// axis), degrees, applied in that order.
struct Orientation {
  double yaw = 0, pitch = 0, roll = 0;
  bool operator==(const Orientation&) const = default;
};

struct Instance {
  std::string id;
  std::string modelId;
  glm::dvec3 position{0, 0, 0};  // scene px; +x right, +y down (as on paper), +z away from the camera at rest
  Orientation orientation;
  /// Values of the model's custom channels when no track animates them (by channel id).
  std::vector<std::pair<std::string, double>> channelValues;
  /// Rotations (degrees, about each group's anchor) of the model's group hierarchy when no
  /// track animates them (by group id).
  std::vector<std::pair<std::string, double>> groupAngles;
  /// The pose of the model's skeleton when no track animates it (bones not listed: at rest).
  std::vector<BonePose> bonePoses;
  bool operator==(const Instance&) const = default;
};

struct Camera {
  glm::dvec3 position{0, 0, -1000};  // scene px
  Orientation orientation;           // at rest it looks along +z
  double zoom = 1;                   // screen scale at the instances' depth of rest
  bool operator==(const Camera&) const = default;
};

struct Scene {
  std::vector<Instance> instances;
  Camera camera;
  bool operator==(const Scene&) const = default;
};

}  // namespace ink
