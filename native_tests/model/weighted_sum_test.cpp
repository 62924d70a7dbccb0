// The blend kernels written in lanes (wasm SIMD in the wasm build) give bit-for-bit what the
// scalar weighted sum gives, placed or not, for every number of sources and every tail length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/model/weighted_sum.hpp"

namespace ink {
namespace {

template <std::size_t N>
void expectPointsAsScalar(std::mt19937& rng, std::size_t n, const DrawingTransform& place) {
  std::uniform_real_distribution<double> v(-500, 500), w(0, 1);
  std::vector<std::vector<Vec2>> src(N > 0 ? N : 1, std::vector<Vec2>(n));
  for (auto& s : src)
    for (Vec2& p : s) p = {v(rng), v(rng)};
  if (n > 0) src[0][0] = {-0.0, 0.0};
  const Vec2* ps[4] = {src[0].data(), src[N > 1 ? 1 : 0].data(), src[N > 2 ? 2 : 0].data(), src[N > 3 ? 3 : 0].data()};
  double k[4] = {w(rng), w(rng), w(rng), w(rng)};
  std::vector<Vec2> lanes(n), scalar(n);
  placedPointsOf<N>(lanes.data(), ps, k, n, place);
  if (place.identity) weightedSumOf<N>(scalar.data(), ps, k, n, [](Vec2 q) { return q; });
  else weightedSumOf<N>(scalar.data(), ps, k, n, [&](Vec2 q) { return place(q); });
  EXPECT_EQ(std::memcmp(lanes.data(), scalar.data(), n * sizeof(Vec2)), 0) << N << " sources, " << n << " points";
}

template <std::size_t N>
void expectFloatsAsScalar(std::mt19937& rng, std::size_t n, float lo, float hi, float scale) {
  std::uniform_real_distribution<float> v(-2, 3), w(0, 1);
  std::vector<std::vector<float>> src(N > 0 ? N : 1, std::vector<float>(n));
  for (auto& s : src)
    for (float& x : s) x = v(rng);
  if (n > 1) src[0][0] = -0.0f, src[0][1] = std::numeric_limits<float>::quiet_NaN();
  const float* fs[4] = {src[0].data(), src[N > 1 ? 1 : 0].data(), src[N > 2 ? 2 : 0].data(), src[N > 3 ? 3 : 0].data()};
  float k[4] = {w(rng), w(rng), w(rng), w(rng)};
  std::vector<float> lanes(n), scalar(n);
  weightedFloatsOf<N>(lanes.data(), fs, k, n, lo, hi, scale);
  weightedSumOf<N>(scalar.data(), fs, k, n, [=](float x) { return std::clamp(x, lo, hi) * scale; });
  EXPECT_EQ(std::memcmp(lanes.data(), scalar.data(), n * sizeof(float)), 0) << N << " sources, " << n << " values";
}

TEST(WeightedSum, placed_points_in_lanes_are_the_scalar_sums_bit_for_bit) {
  std::mt19937 rng(3);
  DrawingTransform turned;
  turned.origin = {1234.5, -77.25};
  turned.c = std::cos(0.7) * 0.8, turned.s = std::sin(0.7) * 0.8;
  turned.identity = false;
  for (std::size_t n : {0, 1, 2, 3, 5, 31, 64})
    for (const DrawingTransform& place : {DrawingTransform{}, turned}) {
      expectPointsAsScalar<1>(rng, n, place);
      expectPointsAsScalar<2>(rng, n, place);
      expectPointsAsScalar<3>(rng, n, place);
      expectPointsAsScalar<4>(rng, n, place);
    }
}

TEST(WeightedSum, widths_and_opacities_in_lanes_are_the_scalar_sums_bit_for_bit) {
  std::mt19937 rng(4);
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t n : {0, 1, 3, 4, 5, 7, 8, 31, 33})
    for (auto [lo, hi, scale] : {std::tuple{0.0f, inf, 1.0f}, {0.0f, inf, 0.37f}, {0.0f, 1.0f, 1.0f}}) {
      expectFloatsAsScalar<1>(rng, n, lo, hi, scale);
      expectFloatsAsScalar<2>(rng, n, lo, hi, scale);
      expectFloatsAsScalar<3>(rng, n, lo, hi, scale);
      expectFloatsAsScalar<4>(rng, n, lo, hi, scale);
    }
}

}  // namespace
}  // namespace ink
