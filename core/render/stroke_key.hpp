#pragma once
// Content keys of strokes, for the render cache: two strokes with the same key draw
// the same render data.
#include <cstdint>

#include "core/stroke/stroke.hpp"

namespace ink {

/// 64-bit hash of everything that shapes a stroke's render data: path points, widths, alphas,
/// colour, fill, closedness, whether a brush paints it and the dabs placed on an approximate 3D
/// object (Stroke::paintDabs) (not its id, samples or fit settings).
std::uint64_t strokeRenderKey(const Stroke& s);

/// Mixes `value` into the running hash `h`.
inline std::uint64_t mixKey(std::uint64_t h, std::uint64_t value) {
  h ^= value + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  h *= 0xFF51AFD7ED558CCDull;
  return h ^ (h >> 33);
}

}  // namespace ink
