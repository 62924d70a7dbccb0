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
  // Each place's depth travels with its item, read once.
  thread_local std::vector<double> keyMemory;
  thread_local std::vector<std::size_t> swappedMemory, nextMemory;
  std::vector<double>& key = keyMemory;
  std::vector<std::size_t>& swapped = swappedMemory;
  std::vector<std::size_t>& next = nextMemory;
  key.resize(n);
  for (std::size_t j = 0; j < n; ++j) key[j] = sortDepth(depths[order[j]]);
  const auto swapsAt = [&](std::size_t j) {
    if (!(key[j + 1] - key[j] > h)) return false;
    std::swap(order[j], order[j + 1]);
    std::swap(key[j], key[j + 1]);
    return true;
  };
  // The first pass looks at every pair. A later pass only at the pairs one of whose places
  // changed since the last look: pair j when the last pass swapped pair j + 1, or this pass
  // pair j - 1 (a pair just swapped never swaps back, h >= 0). Any other pair holds what it
  // held when it did not swap, so it would not swap again: the same swaps in the same order as
  // full passes, in work proportional to the swaps (the 2,047 branches of the bench's oak
  // turning a degree: about 10,000 swaps in 40-48 passes, 14,000 looks instead of 90,000).
  swapped.clear();
  for (std::size_t j = 0; j + 1 < n; ++j)
    if (swapsAt(j)) swapped.push_back(j);
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  while (!swapped.empty()) {
    next.clear();
    std::size_t k = 0, chained = kNone;
    for (;;) {
      while (k < swapped.size() && swapped[k] == 0) ++k;
      const std::size_t fromLast = k < swapped.size() ? swapped[k] - 1 : kNone;
      const std::size_t j = std::min(fromLast, chained);
      if (j == kNone) break;
      if (j == fromLast) ++k;
      chained = kNone;
      if (j + 1 < n && swapsAt(j)) {
        next.push_back(j);
        if (j + 2 < n) chained = j + 1;
      }
    }
    swapped.swap(next);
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
