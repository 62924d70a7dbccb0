#include "core/anim/scene_at_frame.hpp"

#include <algorithm>
#include <string_view>
#include <unordered_map>

namespace ink {

namespace {

// Unknown property names and properties the object lacks leave it unchanged.
bool applyToInstance(Instance& instance, std::string_view property, double value) {
  auto p = parseTrackProperty(property);
  return p && writeProperty(instance, *p, value);
}

bool applyToCamera(Camera& camera, std::string_view property, double value) {
  auto p = parseTrackProperty(property);
  return p && writeProperty(camera, *p, value);
}

}  // namespace

bool applyTrackValue(Scene& scene, const TrackTarget& target, double value) {
  if (target.object == "camera") return applyToCamera(scene.camera, target.property, value);
  for (Instance& instance : scene.instances)
    if (instance.id == target.object) return applyToInstance(instance, target.property, value);
  return false;
}

Scene sceneAtFrame(const Scene& scene, const Timeline& timeline, double frame) {
  Scene out = scene;
  // Many instances with many tracks: look instances up by id once.
  std::unordered_map<std::string_view, Instance*> byId;
  byId.reserve(out.instances.size());
  for (Instance& i : out.instances) byId.emplace(i.id, &i);
  for (const Track& track : timeline.tracks) {
    if (!track.animates()) continue;
    const double value = track.valueAt(frame);
    if (track.target.object == "camera") {
      applyToCamera(out.camera, track.target.property, value);
    } else if (auto it = byId.find(track.target.object); it != byId.end()) {
      applyToInstance(*it->second, track.target.property, value);
    }
  }
  return out;
}

std::vector<double> instanceCoords(const std::vector<Channel>& channels, const Instance& instance,
                                   const ViewAngles& angles) {
  std::vector<double> coords;
  coords.reserve(channels.size());
  for (const Channel& ch : channels) {
    double v = ch.defaultValue;
    if (ch.kind == ChannelKind::Yaw) {
      v = angles.yaw;
    } else if (ch.kind == ChannelKind::Pitch) {
      v = angles.pitch;
    } else {
      for (const auto& [id, value] : instance.channelValues)
        if (id == ch.id) v = value;
    }
    if (!ch.periodic() && ch.min <= ch.max) v = std::clamp(v, ch.min, ch.max);
    coords.push_back(v);
  }
  return coords;
}

}  // namespace ink
