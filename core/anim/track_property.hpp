#pragma once
// The one grammar of track property names ("position.x", "yaw", "zoom", "channel:<id>",
// "group:<id>", ...):
// parsing a name, reading and writing the property on an instance or the camera, and listing
// what can be keyed. Everything that animates, edits or checks a property goes through here.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/anim/scene.hpp"
#include "core/model/model.hpp"

namespace ink {

/// Prefix of a track property that animates a custom channel: "channel:<channelId>".
inline constexpr const char* kChannelPropertyPrefix = "channel:";
/// Prefix of a track property that turns a group of the model's hierarchy about its anchor
/// (degrees): "group:<groupId>".
inline constexpr const char* kGroupPropertyPrefix = "group:";
/// Prefix of a track property that turns a bone of the model's skeleton (level 2), degrees
/// relative to its rest: "bone:<boneId>.yaw", "bone:<boneId>.pitch", "bone:<boneId>.roll".
inline constexpr const char* kBonePropertyPrefix = "bone:";

enum class PropertyKind {
  PositionX, PositionY, PositionZ, Yaw, Pitch, Roll, Zoom, Channel, GroupAngle,
  BoneYaw, BonePitch, BoneRoll,
};

/// A parsed property name; `channel` is the channel id of a Channel property, `group` the
/// group id of a GroupAngle property, else empty.
struct TrackProperty {
  PropertyKind kind = PropertyKind::PositionX;
  std::string channel;
  std::string group;
  std::string bone;  // the bone id of a BoneYaw / BonePitch / BoneRoll property
  bool operator==(const TrackProperty&) const = default;
};

/// The property a name stands for, or nullopt for a name outside the grammar (including
/// "channel:" or "group:" with no id).
std::optional<TrackProperty> parseTrackProperty(std::string_view name);
/// The name of a property (parseTrackProperty's inverse).
std::string trackPropertyName(const TrackProperty& property);

/// Zoom belongs to the camera only, channels and group angles to instances only; the
/// placement to both.
bool cameraHas(const TrackProperty& property);
bool instanceHas(const TrackProperty& property);

/// The camera's value of a property, nullopt if it has none.
std::optional<double> readProperty(const Camera& camera, const TrackProperty& property);
/// An instance's value: placement, or its channelValues entry, else (when `model` is given)
/// that channel's default; a group angle is its groupAngles entry, else 0 when `model` has
/// that group; nullopt if it has none.
std::optional<double> readProperty(const Instance& instance, const TrackProperty& property,
                                   const Model* model = nullptr);

/// Sets the property; false (nothing changed) if the object has no such property. A channel
/// sets, or adds, the instance's channelValues entry; a group angle its groupAngles entry.
bool writeProperty(Camera& camera, const TrackProperty& property, double value);
bool writeProperty(Instance& instance, const TrackProperty& property, double value);

/// The names that can be keyed on the camera, in the order the timeline lists them.
std::vector<std::string> cameraKeyableProperties();
/// The names that can be keyed on an instance of `model`: the placement, then one per custom
/// channel (the yaw and pitch channels follow the view, so they are not keyed), then one per
/// group of the model's hierarchy, in the model's order, then yaw, pitch and roll per bone of
/// its skeleton, in the skeleton's order. A bone's value is its instance bonePoses entry, else
/// 0 when the model has that bone.
std::vector<std::string> instanceKeyableProperties(const Model& model);

}  // namespace ink
