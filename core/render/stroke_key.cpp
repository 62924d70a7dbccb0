#include "core/render/stroke_key.hpp"

#include <cstring>

namespace ink {

namespace {

constexpr std::uint64_t kPrime = 0x9E3779B185EBCA87ull;

inline std::uint64_t lane(std::uint64_t h, std::uint64_t w) {
  h = (h ^ w) * kPrime;
  return h ^ (h >> 31);
}

// Every byte of the array is hashed (a changed stroke must never render stale), four
// independent lanes at a time so the multiplies overlap: about a cycle per 8 bytes, which keeps
// re-keying a 10,000-stroke document after each edit well under a millisecond.
std::uint64_t hashBytes(std::uint64_t h, const void* data, std::size_t n) {
  const unsigned char* bytes = static_cast<const unsigned char*>(data);
  std::uint64_t l0 = h, l1 = h ^ 0x243F6A8885A308D3ull, l2 = h ^ 0x13198A2E03707344ull, l3 = h ^ 0xA4093822299F31D0ull;
  std::size_t i = 0;
  for (; i + 32 <= n; i += 32) {
    std::uint64_t w[4];
    std::memcpy(w, bytes + i, 32);
    l0 = lane(l0, w[0]);
    l1 = lane(l1, w[1]);
    l2 = lane(l2, w[2]);
    l3 = lane(l3, w[3]);
  }
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes + i, 8);
    l0 = lane(l0, w);
  }
  std::uint64_t tail = 0;
  if (n > i) std::memcpy(&tail, bytes + i, n - i);
  return mixKey(mixKey(mixKey(mixKey(l0, l1), l2), l3), tail ^ std::uint64_t(n));
}

std::uint64_t hashColour(std::uint64_t h, const Rgba& c) {
  float v[4] = {c.r, c.g, c.b, c.a};
  return hashBytes(h, v, sizeof v);
}

}  // namespace

std::uint64_t strokeRenderKey(const Stroke& s) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  h = hashBytes(h, s.path.points.data(), s.path.points.size() * sizeof(Vec2));
  h = hashBytes(h, s.path.widths.data(), s.path.widths.size() * sizeof(float));
  h = hashBytes(h, s.path.alphas.data(), s.path.alphas.size() * sizeof(float));
  h = hashColour(h, s.style.color);
  h = mixKey(h, s.closed ? 1 : 2);
  if (s.style.fill) h = hashColour(mixKey(h, 3), *s.style.fill);
  // Brush strokes draw no outline; solid strokes keep the keys they always had.
  if (s.style.brush.kind != BrushKind::Solid) h = mixKey(h, 4 + std::uint64_t(s.style.brush.kind));
  // Paint on an approximate 3D object is its dabs (a path of its own it has none); strokes
  // without them keep their keys.
  if (!s.paintDabs.empty()) {
    static_assert(sizeof(PaintDab) == 5 * sizeof(float), "PaintDab hashed as its bytes: no padding");
    h = hashBytes(mixKey(h, 0xDAB5ull), s.paintDabs.data(), s.paintDabs.size() * sizeof(PaintDab));
  }
  return h;
}

}  // namespace ink
