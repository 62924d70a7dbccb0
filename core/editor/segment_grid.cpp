#include "core/editor/segment_grid.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {
constexpr int kMaxCells = 128;
}

SegmentGrid::SegmentGrid(const std::vector<Sample>& samples, double cell) {
  if (samples.size() < 2) return;
  Box box;
  for (const Sample& s : samples) box.add(Vec2{s.x, s.y});
  Vec2 size = box.size();
  cell_ = std::max({cell, size.x / kMaxCells, size.y / kMaxCells, 1e-6});
  origin_ = box.min;
  cols_ = int(size.x / cell_) + 1, rows_ = int(size.y / cell_) + 1;
  auto cellsOf = [&](std::size_t i, auto f) {
    Vec2 a{samples[i].x, samples[i].y}, b{samples[i + 1].x, samples[i + 1].y};
    Vec2 lo = (glm::min(a, b) - origin_) / cell_, hi = (glm::max(a, b) - origin_) / cell_;
    int x0 = std::clamp(int(lo.x), 0, cols_ - 1), x1 = std::clamp(int(hi.x), 0, cols_ - 1);
    int y0 = std::clamp(int(lo.y), 0, rows_ - 1), y1 = std::clamp(int(hi.y), 0, rows_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) f(std::size_t(y * cols_ + x));
  };
  start_.assign(std::size_t(cols_ * rows_) + 1, 0);
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) cellsOf(i, [&](std::size_t c) { ++start_[c + 1]; });
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i + 1 < samples.size(); ++i)
    cellsOf(i, [&](std::size_t c) { items_[fill[c]++] = std::uint32_t(i); });
}

Polyline::Projection SegmentGrid::nearestWithin(const Polyline& line, Vec2 q, double r) const {
  Polyline::Projection best;
  best.distance = INFINITY;
  if (cols_ == 0 || !(r >= 0)) return best;
  Vec2 lo = (q - Vec2(r) - origin_) / cell_, hi = (q + Vec2(r) - origin_) / cell_;
  if (hi.x < 0 || hi.y < 0 || lo.x >= cols_ || lo.y >= rows_) return best;
  int x0 = std::max(int(lo.x), 0), x1 = std::min(int(hi.x), cols_ - 1);
  int y0 = std::max(int(lo.y), 0), y1 = std::min(int(hi.y), rows_ - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      std::size_t c = std::size_t(y * cols_ + x);
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        Polyline::Projection p = line.projectOnto(q, items_[k]);
        // Ties go to the earliest point along the line, as a search of every segment finds it.
        if (p.distance < best.distance || (p.distance == best.distance && p.arc < best.arc)) best = p;
      }
    }
  if (best.distance > r) best.distance = INFINITY;
  return best;
}

}  // namespace ink
