#include "core/rig/depth_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace ink {

namespace {

// A depth that is not a number sorts as nearest (drawn last), so sorting stays well defined.
double sortDepth(double d) { return std::isnan(d) ? -std::numeric_limits<double>::infinity() : d; }

bool isPermutation(const std::vector<std::size_t>& order, std::size_t n) {
  if (order.size() != n) return false;
  if (n <= 64) {  // the usual case, every frame: no allocation
    std::uint64_t seen = 0;
    for (std::size_t i : order) {
      if (i >= n || (seen >> i & 1)) return false;
      seen |= std::uint64_t{1} << i;
    }
    return true;
  }
  std::vector<char> seen(n, 0);
  for (std::size_t i : order) {
    if (i >= n || seen[i]) return false;
    seen[i] = 1;
  }
  return true;
}

}  // namespace

void orderByDepth(const std::vector<double>& depths, const std::vector<std::size_t>& previous, double hysteresis,
                  std::vector<std::size_t>& order) {
  const std::size_t n = depths.size();
  if (n == 0 || !isPermutation(previous, n)) {
    order.resize(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return sortDepth(depths[a]) > sortDepth(depths[b]); });
    return;
  }
  if (&order != &previous) order.assign(previous.begin(), previous.end());
  // Bubble passes from the previous order: a pair swaps only when the one in front has gone
  // deeper than the one behind by more than the hysteresis. Every swap removes one such
  // inversion, so the passes end, and small noise around equal depths never flips a pair.
  const double h = std::isfinite(hysteresis) ? std::max(hysteresis, 0.0) : 0.0;
  for (bool swapped = true; swapped;) {
    swapped = false;
    for (std::size_t j = 0; j + 1 < n; ++j) {
      const double back = sortDepth(depths[order[j]]), front = sortDepth(depths[order[j + 1]]);
      if (front - back > h) {
        std::swap(order[j], order[j + 1]);
        swapped = true;
      }
    }
  }
}

void putInFront(std::vector<std::size_t>& order, std::size_t front, std::size_t back) {
  if (front == back) return;
  const auto f = std::find(order.begin(), order.end(), front);
  const auto b = std::find(order.begin(), order.end(), back);
  if (f == order.end() || b == order.end() || f > b) return;
  // Everything from just after front up to back slides one place back; front lands after back.
  std::rotate(f, f + 1, b + 1);
}

}  // namespace ink
