#include "core/tree/tree_draw_order.hpp"

#include <limits>

#include "core/rig/depth_order.hpp"

namespace ink {

void orderBranches(const std::vector<BranchInView>& branches, const std::vector<std::size_t>& previous,
                   double hysteresis, std::vector<std::size_t>& order) {
  thread_local std::vector<double> depths;
  depths.resize(branches.size());
  for (std::size_t i = 0; i < branches.size(); ++i)
    depths[i] = branches[i].inFront ? branches[i].depth : std::numeric_limits<double>::infinity();
  orderByDepth(depths, previous, hysteresis, order);
}

}  // namespace ink
