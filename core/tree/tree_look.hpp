#pragma once
// What a tree instance keys (Instance::values, by track property name, as the timeline names
// them): its level of detail and its wind. A value the instance does not hold is the tree's
// own, at rest (TreeSpec::detail, TreeSpec::wind).
#include <string>
#include <utility>
#include <vector>

#include "core/tree/tree_spec.hpp"

namespace ink {

inline constexpr const char* kTreeDetailProperty = "tree:detail";  // 0, 1, 2: FoliageDetail, rounded
inline constexpr const char* kTreeWindStrengthProperty = "tree:wind.strength";
inline constexpr const char* kTreeWindDirectionProperty = "tree:wind.direction";
inline constexpr const char* kTreeWindGustsProperty = "tree:wind.gusts";

/// The tree's look at one frame.
struct TreeLook {
  FoliageDetail detail = FoliageDetail::EveryElement;
  TreeWind wind;
  bool operator==(const TreeLook&) const = default;
};

/// The look from an instance's values over the spec's rest values. The detail is stepped (a
/// keyed 1.4 is 1) and clamped to 0..2; a value that is not finite is ignored (the rest value
/// stays); wind strength and gusts below 0 are 0.
TreeLook treeLookOf(const TreeSpec& spec, const std::vector<std::pair<std::string, double>>& values);

}  // namespace ink
