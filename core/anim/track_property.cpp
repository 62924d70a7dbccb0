#include "core/anim/track_property.hpp"

#include <type_traits>

namespace ink {

namespace {

struct Named {
  std::string_view name;
  PropertyKind kind;
};

// Every fixed name, in the order the timeline lists them.
constexpr Named kFixed[] = {
    {"position.x", PropertyKind::PositionX}, {"position.y", PropertyKind::PositionY},
    {"position.z", PropertyKind::PositionZ}, {"yaw", PropertyKind::Yaw},
    {"pitch", PropertyKind::Pitch},          {"roll", PropertyKind::Roll},
    {"zoom", PropertyKind::Zoom},
};

// The placement field shared by instances and the camera, or null for zoom, channels and
// group angles.
template <class Position, class Turn>
auto* placementField(Position& position, Turn& o, PropertyKind kind) {
  using Field = std::remove_reference_t<decltype((position.x))>;
  Field* none = nullptr;
  switch (kind) {
    case PropertyKind::PositionX: return &position.x;
    case PropertyKind::PositionY: return &position.y;
    case PropertyKind::PositionZ: return &position.z;
    case PropertyKind::Yaw: return &o.yaw;
    case PropertyKind::Pitch: return &o.pitch;
    case PropertyKind::Roll: return &o.roll;
    case PropertyKind::Zoom:
    case PropertyKind::Channel:
    case PropertyKind::GroupAngle:
    case PropertyKind::BoneYaw:
    case PropertyKind::BonePitch:
    case PropertyKind::BoneRoll: return none;
  }
  return none;
}

// The id after `prefix` in `name`, nullopt without the prefix or without an id.
std::optional<std::string_view> idAfter(std::string_view name, std::string_view prefix) {
  if (name.size() > prefix.size() && name.substr(0, prefix.size()) == prefix) return name.substr(prefix.size());
  return std::nullopt;
}

// An instance's angle entry for a group, or null.
template <class Entries>
auto* angleEntry(Entries& angles, const std::string& group) {
  for (auto& entry : angles)
    if (entry.first == group) return &entry.second;
  return static_cast<decltype(&angles.front().second)>(nullptr);
}

struct BoneAxis {
  std::string_view suffix;
  PropertyKind kind;
};
constexpr BoneAxis kBoneAxes[] = {
    {".yaw", PropertyKind::BoneYaw}, {".pitch", PropertyKind::BonePitch}, {".roll", PropertyKind::BoneRoll}};

bool isBone(PropertyKind k) {
  return k == PropertyKind::BoneYaw || k == PropertyKind::BonePitch || k == PropertyKind::BoneRoll;
}

// "<boneId>.yaw" and the like: the bone id and the axis, nullopt without either.
std::optional<TrackProperty> boneProperty(std::string_view rest) {
  for (const BoneAxis& a : kBoneAxes) {
    if (rest.size() <= a.suffix.size() || !rest.ends_with(a.suffix)) continue;
    TrackProperty p{a.kind, {}, {}, {}};
    p.bone = std::string(rest.substr(0, rest.size() - a.suffix.size()));
    return p;
  }
  return std::nullopt;
}

// The pose component a bone property stands for.
template <class Pose>
auto& boneComponent(Pose& pose, PropertyKind kind) {
  return kind == PropertyKind::BoneYaw ? pose.yaw : kind == PropertyKind::BonePitch ? pose.pitch : pose.roll;
}

}  // namespace

std::optional<TrackProperty> parseTrackProperty(std::string_view name) {
  for (const Named& n : kFixed)
    if (n.name == name) return TrackProperty{n.kind, {}, {}, {}};
  if (auto id = idAfter(name, kChannelPropertyPrefix)) return TrackProperty{PropertyKind::Channel, std::string(*id), {}, {}};
  if (auto id = idAfter(name, kGroupPropertyPrefix)) return TrackProperty{PropertyKind::GroupAngle, {}, std::string(*id), {}};
  if (auto rest = idAfter(name, kBonePropertyPrefix)) return boneProperty(*rest);
  return std::nullopt;
}

std::string trackPropertyName(const TrackProperty& property) {
  if (property.kind == PropertyKind::Channel) return kChannelPropertyPrefix + property.channel;
  if (property.kind == PropertyKind::GroupAngle) return kGroupPropertyPrefix + property.group;
  for (const BoneAxis& a : kBoneAxes)
    if (a.kind == property.kind) return kBonePropertyPrefix + property.bone + std::string(a.suffix);
  for (const Named& n : kFixed)
    if (n.kind == property.kind) return std::string(n.name);
  return {};
}

bool cameraHas(const TrackProperty& property) {
  return property.kind != PropertyKind::Channel && property.kind != PropertyKind::GroupAngle && !isBone(property.kind);
}
bool instanceHas(const TrackProperty& property) { return property.kind != PropertyKind::Zoom; }

std::optional<double> readProperty(const Camera& camera, const TrackProperty& property) {
  if (property.kind == PropertyKind::Zoom) return camera.zoom;
  if (const double* f = placementField(camera.position, camera.orientation, property.kind)) return *f;
  return std::nullopt;
}

std::optional<double> readProperty(const Instance& instance, const TrackProperty& property,
                                   const Model* model) {
  if (const double* f = placementField(instance.position, instance.orientation, property.kind)) return *f;
  if (property.kind == PropertyKind::GroupAngle) {
    if (const double* a = angleEntry(instance.groupAngles, property.group)) return *a;
    if (model)
      for (const PointGroup& g : model->groups)
        if (g.id == property.group) return 0.0;  // a group no one has turned is at rest
    return std::nullopt;
  }
  if (isBone(property.kind)) {
    for (const BonePose& pose : instance.bonePoses)
      if (pose.boneId == property.bone) return boneComponent(pose, property.kind);
    if (model && model->skeleton.boneIndex(property.bone) != kNoBone) return 0.0;  // a bone no one has posed is at rest
    return std::nullopt;
  }
  if (property.kind != PropertyKind::Channel) return std::nullopt;
  for (const auto& [id, value] : instance.channelValues)
    if (id == property.channel) return value;
  if (model) {
    if (auto i = model->channelIndex(property.channel)) return model->channels[*i].defaultValue;
  }
  return std::nullopt;
}

bool writeProperty(Camera& camera, const TrackProperty& property, double value) {
  if (property.kind == PropertyKind::Zoom) return camera.zoom = value, true;
  double* f = placementField(camera.position, camera.orientation, property.kind);
  if (!f) return false;
  *f = value;
  return true;
}

bool writeProperty(Instance& instance, const TrackProperty& property, double value) {
  if (double* f = placementField(instance.position, instance.orientation, property.kind)) {
    *f = value;
    return true;
  }
  if (property.kind == PropertyKind::GroupAngle) {
    if (double* a = angleEntry(instance.groupAngles, property.group)) return *a = value, true;
    instance.groupAngles.emplace_back(property.group, value);
    return true;
  }
  if (isBone(property.kind)) {
    for (BonePose& pose : instance.bonePoses)
      if (pose.boneId == property.bone) return boneComponent(pose, property.kind) = value, true;
    BonePose& pose = instance.bonePoses.emplace_back();
    pose.boneId = property.bone;
    boneComponent(pose, property.kind) = value;
    return true;
  }
  if (property.kind != PropertyKind::Channel) return false;
  for (auto& [id, v] : instance.channelValues)
    if (id == property.channel) return v = value, true;
  instance.channelValues.emplace_back(property.channel, value);
  return true;
}

std::vector<std::string> cameraKeyableProperties() {
  std::vector<std::string> names;
  for (const Named& n : kFixed) names.emplace_back(n.name);
  return names;
}

std::vector<std::string> instanceKeyableProperties(const Model& model) {
  std::vector<std::string> names;
  for (const Named& n : kFixed)
    if (n.kind != PropertyKind::Zoom) names.emplace_back(n.name);
  for (const Channel& ch : model.channels)
    if (ch.kind == ChannelKind::Custom) names.push_back(kChannelPropertyPrefix + ch.id);
  for (const PointGroup& g : model.groups) names.push_back(kGroupPropertyPrefix + g.id);
  for (const Bone& b : model.skeleton.bones)
    for (const BoneAxis& a : kBoneAxes) names.push_back(kBonePropertyPrefix + b.id + std::string(a.suffix));
  return names;
}

}  // namespace ink
