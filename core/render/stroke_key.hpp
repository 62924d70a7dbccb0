#pragma once
// Content keys and bounds of strokes, for the render cache: two strokes with the same key draw
// the same render data.
#include <cstdint>

#include "core/stroke/stroke.hpp"

namespace ink {

/// 64-bit hash of everything that shapes a stroke's render data: path points, widths, alphas,
/// colour, fill, closedness and whether a brush paints it (not its id, samples or fit settings).
std::uint64_t strokeRenderKey(const Stroke& s);

/// Mixes `value` into the running hash `h`.
inline std::uint64_t mixKey(std::uint64_t h, std::uint64_t value) {
  h ^= value + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  h *= 0xFF51AFD7ED558CCDull;
  return h ^ (h >> 33);
}

struct Box {
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  void add(Vec2 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return lo.x > hi.x; }
  bool contains(const Box& b) const { return !b.empty() && lo.x <= b.lo.x && lo.y <= b.lo.y && b.hi.x <= hi.x && b.hi.y <= hi.y; }
};

}  // namespace ink
