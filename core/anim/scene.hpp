#pragma once
// The stage: instances of models placed in 3D and the virtual camera looking at them.
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "core/anim/camera_output.hpp"

namespace ink {

/// Values by track property name (core/anim/track_property.hpp).
using PropertyValues = std::vector<std::pair<std::string, double>>;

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
  /// The values of its other keyable properties when no track animates them, by track
  /// property name, as the timeline names them: "channel:<id>" for a custom channel of its
  /// model, and what higher levels key on an instance ("bone:<id>.yaw", "group:<id>"), held
  /// here without being read (core/rig/bone_property.hpp, core/group/group_property.hpp).
  PropertyValues values;
  bool operator==(const Instance&) const = default;
};

struct Camera {
  glm::dvec3 position{0, 0, -1000};  // scene px
  Orientation orientation;           // at rest it looks along +z
  double zoom = 1;                   // screen scale at the instances' depth of rest
  CameraOutput output;               // not keyable: one picture size per project
  bool operator==(const Camera&) const = default;
};

struct Scene {
  std::vector<Instance> instances;
  Camera camera;
  bool operator==(const Scene&) const = default;
};

}  // namespace ink
