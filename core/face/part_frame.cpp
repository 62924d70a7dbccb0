#include "core/face/part_frame.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {
constexpr double kNearZeroShare = 0.2;    // of the spread (RMS distance from the centroid) on an axis
constexpr double kNearZeroOfSize = 0.05;  // of the part's size (its bounding box's diagonal)
constexpr double kNearZeroFloor = 1e-3;   // scene px
}  // namespace

PartFrame partFrame(std::span<const Vec2> points) {
  PartFrame f;
  if (points.empty()) return f;
  Vec2 sum{0}, lo = points[0], hi = points[0];
  for (Vec2 p : points) sum += p, lo = glm::min(lo, p), hi = glm::max(hi, p);
  f.origin = sum / double(points.size());
  Vec2 spread{0};
  for (Vec2 p : points) spread += (p - f.origin) * (p - f.origin);
  spread = glm::sqrt(spread / double(points.size()));
  const double size = glm::length(hi - lo);
  const double floor = std::max(kNearZeroOfSize * size, kNearZeroFloor);
  f.nearZero = {std::max(kNearZeroShare * spread.x, floor), std::max(kNearZeroShare * spread.y, floor)};
  if (!std::isfinite(f.nearZero.x) || !std::isfinite(f.nearZero.y)) f.nearZero = Vec2{1};
  return f;
}

Vec2 partScale(std::span<const Vec2> from, const PartFrame& fromFrame, std::span<const Vec2> to,
               const PartFrame& toFrame) {
  Vec2 ab{0}, bb{0};
  const std::size_t n = std::min(from.size(), to.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 b = from[i] - fromFrame.origin, a = to[i] - toFrame.origin;
    ab += a * b, bb += b * b;
  }
  auto axis = [](double ab, double bb, double nearZero, std::size_t n) {
    // An axis whose spread is below "near zero" says nothing about scale there.
    if (!(bb > nearZero * nearZero * double(n)) || !std::isfinite(ab)) return 1.0;
    return std::clamp(ab / bb, -kMaxPartScale, kMaxPartScale);
  };
  return {axis(ab.x, bb.x, fromFrame.nearZero.x, n), axis(ab.y, bb.y, fromFrame.nearZero.y, n)};
}

}  // namespace ink
