#pragma once
// Level 3's track property: a group of the model's hierarchy turned about its anchor,
// "group:<groupId>" (degrees). The timeline keys it and an instance holds its unkeyed value by
// name (Instance::values, core/anim/scene.hpp).
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/group/group_turns.hpp"

namespace ink {

/// Prefix of a track property that turns a group: "group:".
inline constexpr const char* kGroupPropertyPrefix = "group:";

/// "group:<groupId>".
std::string groupProperty(std::string_view groupId);
/// The group id a name stands for ("group:g3" -> "g3"), or "" for any other name.
std::string_view groupOfProperty(std::string_view name);

/// The angles held in values by property name (an instance's values): its "group:" entries,
/// by group id, into `out` (its memory reused).
void groupAnglesOf(const std::vector<std::pair<std::string, double>>& values, GroupAngles& out);

/// The hierarchy's keyable names, one per group in the list's order.
std::vector<std::string> groupKeyableProperties(const std::vector<PointGroup>& groups);

}  // namespace ink
