#include "core/approx/view_grid.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace ink {

void ViewGrid::build(std::vector<Triangle> triangles, double perCell) {
  triangles_ = std::move(triangles);
  start_.clear();
  items_.clear();
  nx_ = ny_ = 0;
  if (triangles_.empty()) return;
  glm::dvec2 lo{INFINITY}, hi{-INFINITY};
  for (const Triangle& t : triangles_)
    for (const glm::dvec3& p : {t.a, t.b, t.c}) {
      lo = glm::min(lo, glm::dvec2(p));
      hi = glm::max(hi, glm::dvec2(p));
    }
  const glm::dvec2 span = glm::max(hi - lo, glm::dvec2(1e-9));
  const double cells = std::clamp(double(triangles_.size()) / perCell, 1.0, 65536.0);
  const double side = std::sqrt(span.x * span.y / cells);
  nx_ = std::clamp(int(std::ceil(span.x / side)), 1, 1024);
  ny_ = std::clamp(int(std::ceil(span.y / side)), 1, 1024);
  lo_ = lo;
  cell_ = {span.x / nx_, span.y / ny_};
  // Two passes: count per cell, then place (one flat array, no per-cell vectors).
  auto range = [&](const Triangle& t, int& x0, int& x1, int& y0, int& y1) {
    const double minx = std::min({t.a.x, t.b.x, t.c.x}), maxx = std::max({t.a.x, t.b.x, t.c.x});
    const double miny = std::min({t.a.y, t.b.y, t.c.y}), maxy = std::max({t.a.y, t.b.y, t.c.y});
    x0 = std::clamp(int((minx - lo_.x) / cell_.x), 0, nx_ - 1);
    x1 = std::clamp(int((maxx - lo_.x) / cell_.x), 0, nx_ - 1);
    y0 = std::clamp(int((miny - lo_.y) / cell_.y), 0, ny_ - 1);
    y1 = std::clamp(int((maxy - lo_.y) / cell_.y), 0, ny_ - 1);
  };
  start_.assign(std::size_t(nx_) * ny_ + 1, 0);
  for (const Triangle& t : triangles_) {
    int x0, x1, y0, y1;
    range(t, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++start_[std::size_t(y) * nx_ + x + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
    int x0, x1, y0, y1;
    range(triangles_[i], x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) items_[fill[std::size_t(y) * nx_ + x]++] = i;
  }
}

bool ViewGrid::covered(glm::dvec2 p, double than, std::uint32_t object, double selfMargin,
                       double otherMargin) const {
  if (nx_ == 0) return false;
  const int x = int(std::floor((p.x - lo_.x) / cell_.x)), y = int(std::floor((p.y - lo_.y) / cell_.y));
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return false;
  const std::size_t c = std::size_t(y) * nx_ + x;
  for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
    const Triangle& t = triangles_[items_[k]];
    // Barycentric coordinates of p in the projected triangle.
    const double d = (t.b.y - t.c.y) * (t.a.x - t.c.x) + (t.c.x - t.b.x) * (t.a.y - t.c.y);
    if (!(std::abs(d) > 0)) continue;
    const double u = ((t.b.y - t.c.y) * (p.x - t.c.x) + (t.c.x - t.b.x) * (p.y - t.c.y)) / d;
    const double v = ((t.c.y - t.a.y) * (p.x - t.c.x) + (t.a.x - t.c.x) * (p.y - t.c.y)) / d;
    const double w = 1 - u - v;
    if (u < 0 || v < 0 || w < 0) continue;
    const double z = u * t.a.z + v * t.b.z + w * t.c.z;
    if (z < than - (t.object == object ? selfMargin : otherMargin)) return true;
  }
  return false;
}

}  // namespace ink
