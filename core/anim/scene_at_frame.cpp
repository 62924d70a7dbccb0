#include "core/anim/scene_at_frame.hpp"

#include <algorithm>
#include <string_view>
#include <unordered_map>

namespace ink {

namespace {

// A property of level 1's grammar goes where it belongs; a higher level's (a bone's turn, a
// group's angle) is held by the instance by name; any other name changes nothing.
bool applyToInstance(Instance& instance, std::string_view property, double value, std::size_t& from) {
  if (auto p = parseTrackProperty(property)) return writeProperty(instance, *p, value);
  if (!namesHigherLevel(property)) return false;
  setInstanceValue(instance, property, value, from);
  return true;
}

bool applyToInstance(Instance& instance, std::string_view property, double value) {
  std::size_t from = 0;
  return applyToInstance(instance, property, value, from);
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
  Scene out;
  sceneAtFrameInto(scene, timeline, frame, out);
  return out;
}

void sceneAtFrameInto(const Scene& scene, const Timeline& timeline, double frame, Scene& out) {
  out = scene;
  // Many instances with many tracks: look instances up by id once.
  std::unordered_map<std::string_view, Instance*> byId;
  byId.reserve(out.instances.size());
  for (Instance& i : out.instances) byId.emplace(i.id, &i);
  // Per instance, where its next value is likely to be (a rig's bone tracks come in the
  // order its values were keyed): a value found by one name compare, not one per value.
  std::vector<std::size_t> nextValue(out.instances.size(), 0);
  for (const Track& track : timeline.tracks) {
    if (!track.animates()) continue;
    const double value = track.valueAt(frame);
    if (track.target.object == "camera") {
      applyToCamera(out.camera, track.target.property, value);
    } else if (auto it = byId.find(track.target.object); it != byId.end()) {
      applyToInstance(*it->second, track.target.property, value, nextValue[std::size_t(it->second - out.instances.data())]);
    }
  }
  for (const MotionPath& path : timeline.motionPaths) {
    auto it = byId.find(path.instance);
    if (it == byId.end() || !motionCurveProblem(path.curve).empty()) continue;
    const Instance* rest = &scene.instances[std::size_t(it->second - out.instances.data())];
    const ArcLength arc(path.curve);
    const std::vector<PathPlace> places = pathPlacesOf(arc, timeline, path, {rest->position.x, rest->position.y});
    if (auto at = positionOnPath(arc, places, frame)) {
      it->second->position.x = at->x;
      it->second->position.y = at->y;
    }
  }
}

std::vector<PathPlace> pathPlacesOf(const ArcLength& arc, const Timeline& timeline, const MotionPath& path, Vec2 rest) {
  const Track* x = timeline.find({path.instance, "position.x"});
  const Track* y = timeline.find({path.instance, "position.y"});
  return pathPlaces(arc, x, y, rest);
}

std::vector<double> instanceCoords(const std::vector<Channel>& channels, const Instance& instance,
                                   const ViewAngles& angles) {
  std::vector<double> coords;
  instanceCoordsInto(channels, instance, angles, coords);
  return coords;
}

namespace {

// The instance's value of a custom channel ("channel:<id>"), compared in place (every frame).
const double* channelValue(const Instance& instance, const std::string& channelId) {
  const std::string_view prefix = kChannelPropertyPrefix;
  for (const auto& [name, value] : instance.values)
    if (name.size() == prefix.size() + channelId.size() && std::string_view(name).starts_with(prefix) &&
        std::string_view(name).substr(prefix.size()) == channelId)
      return &value;
  return nullptr;
}

}  // namespace

void instanceCoordsInto(const std::vector<Channel>& channels, const Instance& instance, const ViewAngles& angles,
                        std::vector<double>& coords) {
  coords.clear();
  coords.reserve(channels.size());
  for (const Channel& ch : channels) {
    double v = ch.defaultValue;
    if (ch.kind == ChannelKind::Yaw) {
      v = angles.yaw;
    } else if (ch.kind == ChannelKind::Pitch) {
      v = angles.pitch;
    } else if (const double* value = channelValue(instance, ch.id)) {
      v = *value;
    }
    if (!ch.periodic() && ch.min <= ch.max) v = std::clamp(v, ch.min, ch.max);
    coords.push_back(v);
  }
}

}  // namespace ink
