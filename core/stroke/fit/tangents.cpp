#include "core/stroke/fit/tangents.hpp"

#include <algorithm>
#include <cmath>

#include "core/stroke/fit/scales.hpp"

namespace ink::fit {

namespace {

Vec2 unitOr(Vec2 v, Vec2 fallback) {
  double len = glm::length(v);
  return len > 1e-12 ? v / len : fallback;
}

// The chord to the next distinct sample: always non-zero because duplicates were dropped.
Vec2 chordDirection(const FitPoints& pts, std::size_t i) {
  if (pts.size() < 2) return Vec2{1, 0};
  std::size_t a = i + 1 < pts.size() ? i : i - 1;
  return unitOr(pts.p[a + 1] - pts.p[a], Vec2{1, 0});
}

}  // namespace

Vec2 pointAtArc(const FitPoints& pts, std::size_t i, double target) {
  if (target >= pts.arc[i]) {
    std::size_t end = std::min(pts.last(), i + kWindowPoints);
    for (std::size_t j = i + 1; j <= end; ++j) {
      if (pts.arc[j] >= target) {
        double span = pts.arc[j] - pts.arc[j - 1];
        double f = span > 0 ? (target - pts.arc[j - 1]) / span : 1.0;
        return glm::mix(pts.p[j - 1], pts.p[j], f);
      }
    }
    return pts.p[end];
  }
  std::size_t end = i > kWindowPoints ? i - kWindowPoints : 0;
  for (std::size_t j = i; j > end; --j) {
    if (pts.arc[j - 1] <= target) {
      double span = pts.arc[j] - pts.arc[j - 1];
      double f = span > 0 ? (pts.arc[j] - target) / span : 1.0;
      return glm::mix(pts.p[j], pts.p[j - 1], f);
    }
  }
  return pts.p[end];
}

Vec2 leftTangent(const FitPoints& pts, std::size_t i, double scale) {
  if (i == 0) return rightTangent(pts, i, scale);
  Vec2 back = pointAtArc(pts, i, pts.arc[i] - scale);
  return unitOr(pts.p[i] - back, chordDirection(pts, i - 1));
}

Vec2 rightTangent(const FitPoints& pts, std::size_t i, double scale) {
  if (i + 1 >= pts.size()) return i == 0 ? Vec2{1, 0} : leftTangent(pts, i, scale);
  Vec2 ahead = pointAtArc(pts, i, pts.arc[i] + scale);
  return unitOr(ahead - pts.p[i], chordDirection(pts, i));
}

Vec2 centralTangent(const FitPoints& pts, std::size_t i, double scale) {
  if (i == 0) return rightTangent(pts, i, scale);
  if (i + 1 >= pts.size()) return leftTangent(pts, i, scale);
  Vec2 back = pointAtArc(pts, i, pts.arc[i] - scale);
  Vec2 ahead = pointAtArc(pts, i, pts.arc[i] + scale);
  return unitOr(ahead - back, leftTangent(pts, i, scale));
}

}  // namespace ink::fit
