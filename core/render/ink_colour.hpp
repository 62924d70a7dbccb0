#pragma once
// Packing of straight sRGB colours into the premultiplied RGBA8 of InkVertex.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/stroke/stroke_style.hpp"

namespace ink {

/// Premultiplies `c` (times the extra opacity `alpha`) and packs it as 0xAABBGGRR, so the bytes
/// in memory are r, g, b, a. Non-finite channels count as 0.
inline std::uint32_t packPremultiplied(const Rgba& c, float alpha = 1.0f) {
  auto unit = [](float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; };
  float a = unit(c.a) * unit(alpha);
  auto byte = [](float v) { return std::uint32_t(std::lround(v * 255.0f)); };
  return byte(unit(c.r) * a) | byte(unit(c.g) * a) << 8 | byte(unit(c.b) * a) << 16 | byte(a) << 24;
}

/// Scales a packed premultiplied colour by `k` in 0..1 (coverage of hairlines, per-point opacity).
inline std::uint32_t scalePremultiplied(std::uint32_t rgba, float k) {
  if (k >= 1.0f) return rgba;
  if (!(k > 0.0f)) return 0;
  std::uint32_t out = 0;
  for (int shift = 0; shift < 32; shift += 8) {
    float v = float((rgba >> shift) & 0xFFu) * k;
    out |= std::uint32_t(v + 0.5f) << shift;  // v is in 0..255: rounding without lround
  }
  return out;
}

}  // namespace ink
