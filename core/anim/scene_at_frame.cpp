#include "core/anim/scene_at_frame.hpp"

#include <algorithm>
#include <optional>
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

// A bone's tracked angles at this frame, gathered so its pose entry is looked up and written
// once (unset components keep the instance's unkeyed pose).
struct BoneTracks {
  Instance* instance;
  std::string bone;  // short ids: no allocation
  std::optional<double> yaw, pitch, roll;
};

void gather(std::vector<BoneTracks>& bones, Instance* instance, const TrackProperty& p, double value) {
  auto it = std::find_if(bones.begin(), bones.end(),
                         [&](const BoneTracks& b) { return b.instance == instance && b.bone == p.bone; });
  if (it == bones.end()) it = bones.insert(bones.end(), BoneTracks{instance, p.bone, {}, {}, {}});
  (p.kind == PropertyKind::BoneYaw ? it->yaw : p.kind == PropertyKind::BonePitch ? it->pitch : it->roll) = value;
}

void writeBone(const BoneTracks& b) {
  BonePose* pose = nullptr;
  for (BonePose& q : b.instance->bonePoses)
    if (q.boneId == b.bone) pose = &q;
  if (!pose) {
    pose = &b.instance->bonePoses.emplace_back();
    pose->boneId = b.bone;
  }
  if (b.yaw) pose->yaw = *b.yaw;
  if (b.pitch) pose->pitch = *b.pitch;
  if (b.roll) pose->roll = *b.roll;
}

bool isBoneProperty(PropertyKind k) {
  return k == PropertyKind::BoneYaw || k == PropertyKind::BonePitch || k == PropertyKind::BoneRoll;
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
  std::vector<BoneTracks> bones;
  for (const Track& track : timeline.tracks) {
    if (!track.animates()) continue;
    const double value = track.valueAt(frame);
    if (track.target.object == "camera") {
      applyToCamera(out.camera, track.target.property, value);
    } else if (auto it = byId.find(track.target.object); it != byId.end()) {
      auto p = parseTrackProperty(track.target.property);
      if (!p) continue;
      if (isBoneProperty(p->kind)) {
        gather(bones, it->second, *p, value);
      } else {
        writeProperty(*it->second, *p, value);
      }
    }
  }
  for (const BoneTracks& b : bones) writeBone(b);
  return out;
}

std::vector<double> instanceCoords(const std::vector<Channel>& channels, const Instance& instance,
                                   const ViewAngles& angles) {
  std::vector<double> coords;
  instanceCoordsInto(channels, instance, angles, coords);
  return coords;
}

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
    } else {
      for (const auto& [id, value] : instance.channelValues)
        if (id == ch.id) v = value;
    }
    if (!ch.periodic() && ch.min <= ch.max) v = std::clamp(v, ch.min, ch.max);
    coords.push_back(v);
  }
}

}  // namespace ink
