#pragma once
// The segments of a polyline binned in a uniform grid, so "what of the stroke lies within r of
// this point" looks at a few cells instead of every segment: oversketch asks it 65 times a batch
// of every stroke near the pen while a stroke is drawn.
#include <cstdint>
#include <vector>

#include "core/editor/polyline.hpp"

namespace ink {

class SegmentGrid {
 public:
  /// Bins the segments of `line` (over `samples`) in cells of about `cell` scene px (coarser
  /// when the polyline is so large that it would take more than 128 x 128 cells).
  SegmentGrid(const std::vector<Sample>& samples, double cell);
  /// The nearest point of the polyline to q if one lies within r (distance inf otherwise).
  Polyline::Projection nearestWithin(const Polyline& line, Vec2 q, double r) const;

 private:
  Vec2 origin_{0, 0};
  double cell_ = 1;
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint32_t> start_;  // per cell, into items_ (cols_ * rows_ + 1 entries)
  std::vector<std::uint32_t> items_;  // segment indices
};

}  // namespace ink
