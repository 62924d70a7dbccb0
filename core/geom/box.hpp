#pragma once
// Axis-aligned boxes in scene px: bounds of strokes and selections, quick rejection. One
// definition for every module: two types named ink::Box would break the one-definition rule
// (the linker keeps one copy of their inline members; it broke the -Os wasm editor).
#include <algorithm>
#include <limits>

#include "core/geom/vec2.hpp"

namespace ink {

struct Box {
  Vec2 min{std::numeric_limits<double>::infinity()};
  Vec2 max{-std::numeric_limits<double>::infinity()};

  bool empty() const { return !(min.x <= max.x && min.y <= max.y); }
  void add(Vec2 p) { min = glm::min(min, p), max = glm::max(max, p); }
  void add(const Box& b) {
    if (!b.empty()) add(b.min), add(b.max);
  }
  Box grown(double r) const { return empty() ? *this : Box{min - Vec2(r), max + Vec2(r)}; }
  bool contains(Vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  /// Whether `b` (not empty) lies wholly inside.
  bool contains(const Box& b) const {
    return !b.empty() && min.x <= b.min.x && min.y <= b.min.y && b.max.x <= max.x && b.max.y <= max.y;
  }
  bool intersects(const Box& b) const {
    return !empty() && !b.empty() && min.x <= b.max.x && b.min.x <= max.x && min.y <= b.max.y &&
           b.min.y <= max.y;
  }
  Vec2 centre() const { return 0.5 * (min + max); }
  Vec2 size() const { return max - min; }
};

}  // namespace ink
