#include "core/io/instance_fields.hpp"

#include "core/anim/track_property.hpp"
#include "core/group/group_property.hpp"
#include "core/rig/bone_property.hpp"

namespace ink::io {

InstanceFields fieldsOf(const Instance& instance) {
  InstanceFields f;
  const std::string_view channel = kChannelPropertyPrefix;
  for (const auto& [name, value] : instance.values) {
    if (name.size() > channel.size() && std::string_view(name).starts_with(channel))
      f.channels.emplace_back(name.substr(channel.size()), value);
    else if (std::string_view group = groupOfProperty(name); !group.empty())
      f.groupAngles.emplace_back(std::string(group), value);
  }
  f.bonePoses = bonePosesOf(instance);
  return f;
}

void setFields(Instance& instance, const InstanceFields& fields) {
  instance.values.clear();
  for (const auto& [id, v] : fields.channels) instance.values.emplace_back(channelProperty(id), v);
  for (const auto& [id, v] : fields.groupAngles) instance.values.emplace_back(groupProperty(id), v);
  // Appended as read, a bone named twice included (the reader refuses that file).
  for (const BonePose& p : fields.bonePoses) {
    instance.values.emplace_back(boneTrackProperty(p.boneId, BoneAxis::Yaw), p.yaw);
    instance.values.emplace_back(boneTrackProperty(p.boneId, BoneAxis::Pitch), p.pitch);
    instance.values.emplace_back(boneTrackProperty(p.boneId, BoneAxis::Roll), p.roll);
  }
}

}  // namespace ink::io
