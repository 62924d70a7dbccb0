#include "core/render/stroke_key.hpp"

#include <cstring>

namespace ink {

namespace {

// Word-at-a-time hash of a float/double array: a few cycles per word, not per byte.
template <class T>
std::uint64_t hashArray(std::uint64_t h, const T* data, std::size_t count) {
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(data);
  std::size_t n = count * sizeof(T);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes + i, 8);
    h = (h ^ w) * 0x100000001B3ull;
    h ^= h >> 29;
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, bytes + i, n - i);
  return mixKey(h, tail ^ n);
}

std::uint64_t hashColour(std::uint64_t h, const Rgba& c) {
  float v[4] = {c.r, c.g, c.b, c.a};
  return hashArray(h, v, 4);
}

}  // namespace

std::uint64_t strokeRenderKey(const Stroke& s) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  h = hashArray(h, s.path.points.data(), s.path.points.size());
  h = hashArray(h, s.path.widths.data(), s.path.widths.size());
  h = hashArray(h, s.path.alphas.data(), s.path.alphas.size());
  h = hashColour(h, s.style.color);
  h = mixKey(h, s.closed ? 1 : 2);
  if (s.style.fill) h = hashColour(mixKey(h, 3), *s.style.fill);
  return h;
}

}  // namespace ink
