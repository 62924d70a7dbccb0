#pragma once
// A tree instance's keyable look (docs/trees.md, "In the project"): its level of detail and its
// wind, keyed per instance by name ("tree:detail", "tree:wind.strength", "tree:wind.direction",
// "tree:wind.gusts"), unkeyed at the tree model's own values (TreeSpec). The names, their
// ranges (which the file checks keys against) and the look an instance has at a frame.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/anim/scene.hpp"
#include "core/tree/tree_spec.hpp"

namespace ink {

/// Prefix of a tree instance's keyable properties.
inline constexpr std::string_view kTreePropertyPrefix = "tree:";

struct TreeProperty {
  std::string_view name;  // the whole property name, "tree:detail"
  double lo, hi;          // the values a key may hold
};

/// detail (0 global outline, 1 per-branch outlines, 2 every element; rounded where used),
/// wind strength (degrees of sway at the outermost tips), direction (degrees about the
/// vertical axis), gusts (per second), in the order the timeline lists them.
std::span<const TreeProperty> treeProperties();
/// The property of that name, or null.
const TreeProperty* treeProperty(std::string_view name);

/// The spec's value of a property at rest (unkeyed); nullopt for a name not of a tree.
std::optional<double> treeRestValue(const TreeSpec& spec, std::string_view name);

/// A level of detail from a keyed value: rounded, clamped to the three levels (NaN: the rest's).
FoliageDetail detailOfValue(double value, FoliageDetail rest);

/// How an instance of a tree shows at a frame: the instance's values (after the tracks: what
/// sceneAtFrame gave it) over the spec's. Values outside their range are clamped, NaN ignored.
struct TreeLook {
  FoliageDetail detail = FoliageDetail::EveryElement;
  TreeWind wind;
  bool operator==(const TreeLook&) const = default;
};
TreeLook treeLookOf(const Instance& instance, const TreeSpec& spec);

}  // namespace ink
