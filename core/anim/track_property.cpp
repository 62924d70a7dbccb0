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

// The id after `prefix` in `name`, nullopt without the prefix or without an id.
std::optional<std::string_view> idAfter(std::string_view name, std::string_view prefix) {
  if (name.size() > prefix.size() && name.substr(0, prefix.size()) == prefix) return name.substr(prefix.size());
  return std::nullopt;
}

}  // namespace

std::optional<TrackProperty> parseTrackProperty(std::string_view name) {
  for (const Named& n : kFixed)
    if (n.name == name) return TrackProperty{n.kind, {}};
  if (auto id = idAfter(name, kChannelPropertyPrefix)) return TrackProperty{PropertyKind::Channel, std::string(*id)};
  return std::nullopt;
}

std::string trackPropertyName(const TrackProperty& property) {
  if (property.kind == PropertyKind::Channel) return channelProperty(property.channel);
  for (const Named& n : kFixed)
    if (n.kind == property.kind) return std::string(n.name);
  return {};
}

std::string channelProperty(std::string_view channelId) { return kChannelPropertyPrefix + std::string(channelId); }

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
  if (const double* v = instanceValue(instance, channelProperty(property.channel))) return *v;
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
  setInstanceValue(instance, channelProperty(property.channel), value);
  return true;
}

bool namesHigherLevel(std::string_view name) {
  const std::size_t colon = name.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == name.size()) return false;
  return name.substr(0, colon + 1) != kChannelPropertyPrefix;
}

const double* instanceValue(const Instance& instance, std::string_view property) {
  for (const auto& [name, value] : instance.values)
    if (name == property) return &value;
  return nullptr;
}

void setInstanceValue(Instance& instance, std::string_view property, double value) {
  std::size_t from = 0;
  setInstanceValue(instance, property, value, from);
}

void setInstanceValue(Instance& instance, std::string_view property, double value, std::size_t& from) {
  PropertyValues& values = instance.values;
  const std::size_t n = values.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = from + k < n ? from + k : from + k - n;
    if (values[i].first == property) {
      values[i].second = value;
      from = i + 1;
      return;
    }
  }
  values.emplace_back(std::string(property), value);
  from = values.size();
}

void eraseInstanceValue(Instance& instance, std::string_view property) {
  std::erase_if(instance.values, [&](const auto& v) { return v.first == property; });
}

void eraseInstanceValues(Instance& instance, std::string_view prefix) {
  std::erase_if(instance.values, [&](const auto& v) { return std::string_view(v.first).starts_with(prefix); });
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
    if (ch.kind == ChannelKind::Custom) names.push_back(channelProperty(ch.id));
  return names;
}

}  // namespace ink
