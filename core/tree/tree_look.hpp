#pragma once
// What a tree instance keys (Instance::values, by track property name, as the timeline names
// them): its level of detail and its wind. A value the instance does not hold is the tree's
// own, at rest (TreeSpec::detail, TreeSpec::wind).
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/tree/tree_spec.hpp"

namespace ink {

inline constexpr const char* kTreeDetailProperty = "tree:detail";  // 0, 1, 2: FoliageDetail, rounded
inline constexpr const char* kTreeWindStrengthProperty = "tree:wind.strength";
inline constexpr const char* kTreeWindDirectionProperty = "tree:wind.direction";
inline constexpr const char* kTreeWindGustsProperty = "tree:wind.gusts";

/// A keyable property of a tree instance and the values a key may hold (the file checks keys
/// against the same ranges): detail 0..2, wind strength 0..90 degrees at the outermost tips,
/// direction in degrees about the vertical axis, gusts 0..10 per second.
struct TreeProperty {
  std::string_view name;
  double lo, hi;
};
/// The four, in the order the timeline lists them.
std::span<const TreeProperty> treeProperties();
/// The property of that name, or null.
const TreeProperty* treeProperty(std::string_view name);

/// The tree's look at one frame.
struct TreeLook {
  FoliageDetail detail = FoliageDetail::EveryElement;
  TreeWind wind;
  bool operator==(const TreeLook&) const = default;
};

/// The look from an instance's values (after the tracks: what sceneAtFrame gave it) over the
/// spec's rest values. Each is clamped to its property's range and the detail stepped (a keyed
/// 1.4 is 1); a value that is not finite is ignored (the rest value stays).
TreeLook treeLookOf(const TreeSpec& spec, const std::vector<std::pair<std::string, double>>& values);

}  // namespace ink
