#pragma once
// Rule texts to start a tree from: the classic systems of Prusinkiewicz and Lindenmayer, "The
// Algorithmic Beauty of Plants" (ABOP, 1990), in this project's rule syntax; the sources and
// what was changed are in docs/trees.md, "Presets".
#include <span>
#include <string_view>

namespace ink {

struct TreePreset {
  std::string_view id;      // "deciduous", "pine", "spruce", "oak", "bush"
  std::string_view name;    // as a menu shows it
  std::string_view source;  // where it comes from
  std::string_view rules;   // the rule text (core/tree/lsystem_reader.hpp)
};

std::span<const TreePreset> treePresets();
/// The preset of that id, or null.
const TreePreset* treePreset(std::string_view id);

}  // namespace ink
