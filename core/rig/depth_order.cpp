#include "core/rig/depth_order.hpp"

#include <numeric>

// Placeholder so everything links; the ordering is being written.
namespace ink {

void orderByDepth(const std::vector<double>& depths, const std::vector<std::size_t>&, double,
                  std::vector<std::size_t>& order) {
  order.resize(depths.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
}

void putInFront(std::vector<std::size_t>&, std::size_t, std::size_t) {}

}  // namespace ink
