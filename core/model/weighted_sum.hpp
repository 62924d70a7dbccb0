#pragma once
// The blend kernel: a weighted sum of a few arrays in one pass over the output, the sum of each
// element kept in a register. The sums are exactly those that adding one weighted array at a
// time to zeros would give (same terms, same order), so results stay bit-for-bit.
#include <algorithm>
#include <cstddef>
#include <limits>

#include "core/geom/lanes.hpp"
#include "core/model/drawing_transform.hpp"

namespace ink {

inline constexpr std::size_t kFusedSources = 4;  // a grid's four corners; more go one at a time

/// out[i] = finish(((0 + k[0]·src[0][i]) + k[1]·src[1][i]) + ...) for N sources.
template <std::size_t N, class T, class K, class Finish>
void weightedSumOf(T* out, const T* const* src, const K* k, std::size_t n, Finish finish) {
  for (std::size_t i = 0; i < n; ++i) {
    T acc = T(0);
    for (std::size_t j = 0; j < N; ++j) acc += k[j] * src[j][i];
    out[i] = finish(acc);
  }
}

/// The same for m sources, 1 <= m <= kFusedSources (m = 0 gives finish(0)).
template <class T, class K, class Finish>
void weightedSum(T* out, const T* const* src, const K* k, std::size_t m, std::size_t n, Finish finish) {
  switch (m) {
    case 1: return weightedSumOf<1>(out, src, k, n, finish);
    case 2: return weightedSumOf<2>(out, src, k, n, finish);
    case 3: return weightedSumOf<3>(out, src, k, n, finish);
    case 4: return weightedSumOf<4>(out, src, k, n, finish);
    default: return weightedSumOf<0>(out, src, k, n, finish);
  }
}

/// The blend of control points, placed as they are written: place(((0 + k[0]·src[0][i]) +
/// k[1]·src[1][i]) + ...), a point a pair of lanes (the similarity's rotation per lane as
/// DrawingTransform writes it: c·x - s·y is c·x + (-s)·y exactly).
template <std::size_t N>
void placedPointsOf(Vec2* out, const Vec2* const* src, const double* k, std::size_t n, const DrawingTransform& place) {
  using lanes::F64x2;
  F64x2 kv[N > 0 ? N : 1];
  for (std::size_t j = 0; j < N; ++j) kv[j] = F64x2::splat(k[j]);
  const F64x2 cs = F64x2::of(place.c, place.s), ms = F64x2::of(-place.s, place.c);
  const F64x2 origin = F64x2::of(place.origin.x, place.origin.y), zero = F64x2::splat(0);
  auto sum = [&](std::size_t i) {
    F64x2 acc = zero;
    for (std::size_t j = 0; j < N; ++j) acc = acc + kv[j] * F64x2::load(&src[j][i].x);
    return acc;
  };
  if (place.identity) {
    for (std::size_t i = 0; i < n; ++i) sum(i).store(&out[i].x);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const F64x2 q = sum(i);
      ((cs * q.first() + ms * q.second()) + origin).store(&out[i].x);
    }
  }
}

/// The blend of per-point floats, each sum then kept to [lo, hi] (std::clamp: hi < lo never) and
/// scaled: out[i] = clamp(((0 + k[0]·src[0][i]) + ...), lo, hi) · scale, four points at a time.
template <std::size_t N>
void weightedFloatsOf(float* out, const float* const* src, const float* k, std::size_t n, float lo, float hi,
                      float scale) {
  using lanes::F32x4;
  F32x4 kv[N > 0 ? N : 1];
  for (std::size_t j = 0; j < N; ++j) kv[j] = F32x4::splat(k[j]);
  const F32x4 low = F32x4::splat(lo), high = F32x4::splat(hi), times = F32x4::splat(scale), zero = F32x4::splat(0);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    F32x4 acc = zero;
    for (std::size_t j = 0; j < N; ++j) acc = acc + kv[j] * F32x4::load(src[j] + i);
    (min(max(acc, low), high) * times).store(out + i);
  }
  for (; i < n; ++i) {
    float acc = 0;
    for (std::size_t j = 0; j < N; ++j) acc += k[j] * src[j][i];
    acc = acc < lo ? lo : acc;
    out[i] = (hi < acc ? hi : acc) * scale;
  }
}

/// The blend of control points placed as they are written, widths and opacities, for m sources,
/// 1 <= m <= kFusedSources. In wasm through the lanes above; natively through weightedSum, which
/// g++ vectorises better than the lanes (they were slower there).
inline void placedPoints(Vec2* out, const Vec2* const* src, const double* k, std::size_t m, std::size_t n,
                         const DrawingTransform& place) {
#if INK_WASM_LANES
  switch (m) {
    case 1: return placedPointsOf<1>(out, src, k, n, place);
    case 2: return placedPointsOf<2>(out, src, k, n, place);
    case 3: return placedPointsOf<3>(out, src, k, n, place);
    case 4: return placedPointsOf<4>(out, src, k, n, place);
    default: return placedPointsOf<0>(out, src, k, n, place);
  }
#else
  if (place.identity) weightedSum(out, src, k, m, n, [](Vec2 q) { return q; });
  else weightedSum(out, src, k, m, n, [&](Vec2 q) { return place(q); });
#endif
}

#if INK_WASM_LANES
inline void weightedFloats(float* out, const float* const* src, const float* k, std::size_t m, std::size_t n, float lo,
                           float hi, float scale) {
  switch (m) {
    case 1: return weightedFloatsOf<1>(out, src, k, n, lo, hi, scale);
    case 2: return weightedFloatsOf<2>(out, src, k, n, lo, hi, scale);
    case 3: return weightedFloatsOf<3>(out, src, k, n, lo, hi, scale);
    case 4: return weightedFloatsOf<4>(out, src, k, n, lo, hi, scale);
    default: return weightedFloatsOf<0>(out, src, k, n, lo, hi, scale);
  }
}
#endif

/// Widths: never below 0, scaled by the placement's widthScale.
inline void blendWidths(float* out, const float* const* src, const float* k, std::size_t m, std::size_t n,
                        const DrawingTransform& place) {
  const float scale = place.identity ? 1.0f : place.widthScale;
#if INK_WASM_LANES
  weightedFloats(out, src, k, m, n, 0.0f, std::numeric_limits<float>::infinity(), scale);
#else
  if (place.identity) weightedSum(out, src, k, m, n, [](float v) { return std::max(v, 0.0f); });
  else weightedSum(out, src, k, m, n, [=](float v) { return std::max(v, 0.0f) * scale; });
#endif
}

/// Opacities: kept to [0, 1].
inline void blendOpacities(float* out, const float* const* src, const float* k, std::size_t m, std::size_t n) {
#if INK_WASM_LANES
  weightedFloats(out, src, k, m, n, 0.0f, 1.0f, 1.0f);
#else
  weightedSum(out, src, k, m, n, [](float v) { return std::clamp(v, 0.0f, 1.0f); });
#endif
}

}  // namespace ink
