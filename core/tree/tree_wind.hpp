#pragma once
// Wind (beyond the dissertation, which names vegetation in wind as future work, 10.4): each
// branch sways about the axis perpendicular to the wind and to its heading, carrying its
// children along. A pure function of the tree, the wind and the time, so scrubbing to a frame
// gives what playing to it gives, and consecutive frames differ smoothly.
#include <cstdint>

#include <glm/mat3x3.hpp>

#include "core/tree/branch.hpp"
#include "core/tree/tree_spec.hpp"

namespace ink {

/// The gust signal of one branch at `seconds`, in 0.2..1: a steady lean (0.6) and two sines of
/// the gust frequency (per second; 0 keeps every branch still at its own lean) whose phases
/// come from the seed and the branch's index. Smooth in time.
double gustSignal(const TreeWind& wind, std::uint64_t seed, std::size_t branch, double seconds);

/// Whether `wind` moves a tree at all: a finite strength other than 0.
bool windBlows(const TreeWind& wind);

/// `rest` swayed by `wind` at `seconds` into `out` (its memory reused): branch i turns by
/// strength x its flexibility (0.5 at the trunk's order to 1 at the highest) x its share of the
/// path from the root ((e^2 - s^2) / D^2, s and e the path lengths from the root to its base
/// and tip, D the longest) x gustSignal, about heading x wind (so a branch along the wind does
/// not bend). Along a path the shares add up to (e / D)^2: the outermost tips sway by about
/// `strength` degrees, the trunk's foot not at all. `treeToScene` turns the tree's frame into
/// the scene's (the wind's direction is the scene's: 0 along +x, 90 along +z). Strength 0 (or
/// not finite) copies the tree as it is.
void swayTree(const TreeSkeleton& rest, const TreeWind& wind, std::uint64_t seed, double seconds,
              const glm::dmat3& treeToScene, TreeSkeleton& out);

}  // namespace ink
