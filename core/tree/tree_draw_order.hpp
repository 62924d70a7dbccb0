#pragma once
// The order a tree's branches are drawn in, back to front by their average depth (Listing 8.1),
// held steady by the depth order's hysteresis (core/rig/depth_order.hpp): two branches swap only
// once the one drawn in front has gone deeper than the other by more than `hysteresis`, so an
// orbiting camera changes the order only where depths really cross.
#include <cstddef>
#include <vector>

#include "core/tree/tree_view.hpp"

namespace ink {

/// Back-to-front indices of `branches` into `order`, from last frame's `previous` (empty: none).
/// Branches behind the camera come first (they are not drawn).
void orderBranches(const std::vector<BranchInView>& branches, const std::vector<std::size_t>& previous,
                   double hysteresis, std::vector<std::size_t>& order);

}  // namespace ink
