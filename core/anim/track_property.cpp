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

// The placement field shared by instances and the camera, or null for zoom and channels.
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
    case PropertyKind::Channel: return none;
  }
  return none;
}

}  // namespace

std::optional<TrackProperty> parseTrackProperty(std::string_view name) {
  for (const Named& n : kFixed)
    if (n.name == name) return TrackProperty{n.kind, {}};
  const std::string_view prefix = kChannelPropertyPrefix;
  if (name.size() > prefix.size() && name.substr(0, prefix.size()) == prefix)
    return TrackProperty{PropertyKind::Channel, std::string(name.substr(prefix.size()))};
  return std::nullopt;
}

std::string trackPropertyName(const TrackProperty& property) {
  if (property.kind == PropertyKind::Channel) return kChannelPropertyPrefix + property.channel;
  for (const Named& n : kFixed)
    if (n.kind == property.kind) return std::string(n.name);
  return {};
}

bool cameraHas(const TrackProperty& property) { return property.kind != PropertyKind::Channel; }
bool instanceHas(const TrackProperty& property) { return property.kind != PropertyKind::Zoom; }

std::optional<double> readProperty(const Camera& camera, const TrackProperty& property) {
  if (property.kind == PropertyKind::Zoom) return camera.zoom;
  if (const double* f = placementField(camera.position, camera.orientation, property.kind)) return *f;
  return std::nullopt;
}

std::optional<double> readProperty(const Instance& instance, const TrackProperty& property,
                                   const Model* model) {
  if (const double* f = placementField(instance.position, instance.orientation, property.kind)) return *f;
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
  return names;
}

}  // namespace ink
