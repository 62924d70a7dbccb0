#pragma once
// An instance's values as the file lays them out: "channels" {id: value}, "groupAngles"
// {id: degrees} and "bonePoses" [{bone, yaw, pitch, roll}], where the document holds them all
// by track property name (Instance::values: "channel:<id>", "group:<id>", "bone:<id>.yaw").
#include <string>
#include <utility>
#include <vector>

#include "core/anim/scene.hpp"
#include "core/rig/bone.hpp"

namespace ink::io {

struct InstanceFields {
  std::vector<std::pair<std::string, double>> channels;  // by channel id
  std::vector<std::pair<std::string, double>> groupAngles;  // by group id
  std::vector<BonePose> bonePoses;
};

/// The instance's values by field, each in the order the instance names them; values of no
/// field (no level's property) are left out.
InstanceFields fieldsOf(const Instance& instance);
/// Gives the instance exactly these values: channels, then groups, then each pose's yaw,
/// pitch and roll (the order a file read back gives).
void setFields(Instance& instance, const InstanceFields& fields);

}  // namespace ink::io
