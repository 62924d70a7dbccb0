#include "core/editor/follow_samples.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

double bernstein(int k, double t) {
  double s = 1.0 - t;
  switch (k) {
    case 0: return s * s * s;
    case 1: return 3 * s * s * t;
    case 2: return 3 * s * t * t;
    default: return t * t * t;
  }
}

}  // namespace

Stroke withMovedPath(const Stroke& s, StrokePath moved) {
  Stroke out = s;
  const std::vector<Vec2>& before = s.path.points;
  if (moved.points.size() != before.size() || before.empty()) {
    out.path = std::move(moved);
    return out;
  }
  std::size_t n = s.path.segmentCount();
  auto shift = [&](std::size_t i) { return moved.points[i] - before[i]; };
  if (n == 0 || out.samples.size() < 2) {
    for (Sample& x : out.samples) x.x += shift(0).x, x.y += shift(0).y;
    out.path = std::move(moved);
    return out;
  }
  std::vector<double> segEnd(n);  // arc length of the old path at each segment's end
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) segEnd[i] = total += s.path.segment(i).length();
  std::vector<double> sampleArc(out.samples.size(), 0.0);
  for (std::size_t k = 1; k < out.samples.size(); ++k) {
    const Sample &a = s.samples[k - 1], &b = s.samples[k];
    sampleArc[k] = sampleArc[k - 1] + std::hypot(b.x - a.x, b.y - a.y);
  }
  double sampleTotal = sampleArc.back();
  for (std::size_t k = 0; k < out.samples.size(); ++k) {
    double f = sampleTotal > 0 ? sampleArc[k] / sampleTotal : 0.0;
    double at = f * total;
    std::size_t i = std::size_t(std::lower_bound(segEnd.begin(), segEnd.end(), at) - segEnd.begin());
    i = std::min(i, n - 1);
    double start = i == 0 ? 0.0 : segEnd[i - 1], len = segEnd[i] - start;
    double t = len > 0 ? std::clamp((at - start) / len, 0.0, 1.0) : 0.0;
    Vec2 d{0, 0};
    for (int c = 0; c < 4; ++c) d += bernstein(c, t) * shift(3 * i + std::size_t(c));
    out.samples[k].x += d.x;
    out.samples[k].y += d.y;
  }
  out.path = std::move(moved);
  return out;
}

}  // namespace ink
