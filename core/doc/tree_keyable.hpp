#pragma once
// A tree instance's keyable look (docs/trees.md, "In the project"): its level of detail and its
// wind, keyed per instance by name ("tree:detail", "tree:wind.strength", "tree:wind.direction",
// "tree:wind.gusts"), unkeyed at the tree model's own values (TreeSpec). The names, their ranges
// and the look at a frame are core/tree's (tree_look.hpp); here, what the document reads of them.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/anim/scene.hpp"
#include "core/tree/tree_look.hpp"
#include "core/tree/tree_spec.hpp"

namespace ink {

/// Prefix of a tree instance's keyable properties.
inline constexpr std::string_view kTreePropertyPrefix = "tree:";

/// The spec's value of a property at rest (unkeyed); nullopt for a name not of a tree.
std::optional<double> treeRestValue(const TreeSpec& spec, std::string_view name);

}  // namespace ink
