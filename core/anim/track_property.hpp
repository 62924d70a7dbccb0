#pragma once
// Level 1's grammar of track property names ("position.x", "yaw", "zoom", "channel:<id>"):
// parsing a name, reading and writing the property on an instance or the camera, and listing
// what can be keyed. A name outside it belongs to a higher level ("bone:<id>.yaw" of level 2,
// "group:<id>" of level 3): an instance holds its value by name (Instance::values) without
// reading it, and core/doc/keyable.hpp puts the levels' grammars together.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/anim/scene.hpp"
#include "core/model/model.hpp"

namespace ink {

/// Prefix of a track property that animates a custom channel: "channel:<channelId>".
inline constexpr const char* kChannelPropertyPrefix = "channel:";

enum class PropertyKind { PositionX, PositionY, PositionZ, Yaw, Pitch, Roll, Zoom, Channel };

/// A parsed property name; `channel` is the channel id of a Channel property, else empty.
struct TrackProperty {
  PropertyKind kind = PropertyKind::PositionX;
  std::string channel;
  bool operator==(const TrackProperty&) const = default;
};

/// The property a name stands for, or nullopt for a name outside level 1's grammar (including
/// "channel:" with no id).
std::optional<TrackProperty> parseTrackProperty(std::string_view name);
/// The name of a property (parseTrackProperty's inverse).
std::string trackPropertyName(const TrackProperty& property);
/// "channel:<channelId>".
std::string channelProperty(std::string_view channelId);

/// Zoom belongs to the camera only, channels to instances only; the placement to both.
bool cameraHas(const TrackProperty& property);
bool instanceHas(const TrackProperty& property);

/// The camera's value of a property, nullopt if it has none.
std::optional<double> readProperty(const Camera& camera, const TrackProperty& property);
/// An instance's value: placement, or its value of the channel, else (when `model` is given)
/// that channel's default; nullopt if it has none.
std::optional<double> readProperty(const Instance& instance, const TrackProperty& property,
                                   const Model* model = nullptr);

/// Sets the property; false (nothing changed) if the object has no such property. A channel
/// sets, or adds, the instance's value of it.
bool writeProperty(Camera& camera, const TrackProperty& property, double value);
bool writeProperty(Instance& instance, const TrackProperty& property, double value);

/// True for a name shaped as a higher level's property, "<prefix>:<id>" with a prefix other
/// than "channel" ("bone:b1.yaw", "group:g3"): what an instance holds for the levels above.
bool namesHigherLevel(std::string_view name);

/// The value an instance holds by property name (Instance::values), or null.
const double* instanceValue(const Instance& instance, std::string_view property);
/// Sets it, or adds it after the others.
void setInstanceValue(Instance& instance, std::string_view property, double value);
/// The same, looking first at the values from position `from` on (then the ones before it),
/// and leaving `from` just past the one set: a frame setting values in the order the instance
/// holds them finds each at the first compare. The same value as the search from the start,
/// since an instance holds each name once (this never adds a second; the reader refuses one).
void setInstanceValue(Instance& instance, std::string_view property, double value, std::size_t& from);
/// Takes out the value of one property.
void eraseInstanceValue(Instance& instance, std::string_view property);
/// Takes out every value whose name starts with `prefix` ("bone:b3." takes a bone's three).
void eraseInstanceValues(Instance& instance, std::string_view prefix);

/// The names that can be keyed on the camera, in the order the timeline lists them.
std::vector<std::string> cameraKeyableProperties();
/// Level 1's names that can be keyed on an instance of `model`: the placement, then one per
/// custom channel in the model's order (the yaw and pitch channels follow the view, so they
/// are not keyed).
std::vector<std::string> instanceKeyableProperties(const Model& model);

}  // namespace ink
