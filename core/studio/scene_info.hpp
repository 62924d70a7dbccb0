#pragma once
// The scene and the timeline as the Timeline panel shows them: plain values built from the
// document. Positions in scene px as [x, y, z]; orientations in degrees as [yaw, pitch, roll].
#include <array>
#include <string>
#include <vector>

#include "core/base/fields.hpp"
#include "core/doc/document.hpp"
#include "core/commands/pose_edits.hpp"  // findInstance

namespace ink {

struct InstanceInfo {
  std::string id, modelId;
  std::array<double, 3> position{}, orientation{};
  static constexpr auto fields() {
    return std::tuple{field("id", &InstanceInfo::id), field("modelId", &InstanceInfo::modelId),
                      field("position", &InstanceInfo::position), field("orientation", &InstanceInfo::orientation)};
  }
  bool operator==(const InstanceInfo&) const = default;
};

struct OutputInfo {
  int width = 1280, height = 720;
  std::string background = "paper";  // or "transparent"
  bool safeArea = true;
  static constexpr auto fields() {
    return std::tuple{field("width", &OutputInfo::width), field("height", &OutputInfo::height),
                      field("background", &OutputInfo::background), field("safeArea", &OutputInfo::safeArea)};
  }
  bool operator==(const OutputInfo&) const = default;
};

struct CameraInfo {
  std::array<double, 3> position{}, orientation{};
  double zoom = 1;
  OutputInfo output;
  static constexpr auto fields() {
    return std::tuple{field("position", &CameraInfo::position), field("orientation", &CameraInfo::orientation),
                      field("zoom", &CameraInfo::zoom), field("output", &CameraInfo::output)};
  }
  bool operator==(const CameraInfo&) const = default;
};

struct SceneInfo {
  std::vector<InstanceInfo> instances;
  CameraInfo camera;
  static constexpr auto fields() {
    return std::tuple{field("instances", &SceneInfo::instances), field("camera", &SceneInfo::camera)};
  }
  bool operator==(const SceneInfo&) const = default;
};

struct KeyInfo {
  double frame = 0, value = 0;
  std::string interpolation;  // "hold", "linear", "ease" or "tcb"
  double tension = 0, continuity = 0, bias = 0;
  static constexpr auto fields() {
    return std::tuple{field("frame", &KeyInfo::frame),           field("value", &KeyInfo::value),
                      field("interpolation", &KeyInfo::interpolation), field("tension", &KeyInfo::tension),
                      field("continuity", &KeyInfo::continuity), field("bias", &KeyInfo::bias)};
  }
  bool operator==(const KeyInfo&) const = default;
};

struct TrackInfo {
  std::string object, property;
  std::vector<KeyInfo> keys;
  static constexpr auto fields() {
    return std::tuple{field("object", &TrackInfo::object), field("property", &TrackInfo::property),
                      field("keys", &TrackInfo::keys)};
  }
  bool operator==(const TrackInfo&) const = default;
};

struct TimelineInfo {
  int fps = 24, frameCount = 48;
  std::vector<TrackInfo> tracks;
  std::vector<std::string> motionPaths;  // the instances that have a drawn arc of motion
  static constexpr auto fields() {
    return std::tuple{field("fps", &TimelineInfo::fps), field("frameCount", &TimelineInfo::frameCount),
                      field("tracks", &TimelineInfo::tracks), field("motionPaths", &TimelineInfo::motionPaths)};
  }
  bool operator==(const TimelineInfo&) const = default;
};

SceneInfo infoOf(const Scene& scene);
TimelineInfo infoOf(const Timeline& timeline);

}  // namespace ink
