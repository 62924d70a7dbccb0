#pragma once
// Boundaries and curves the gas tests draw: straight strokes (one cubic with its handles on
// the chord, so arc length is exact) and polylines of them, model px (y down).
#include <vector>

#include "core/gas/gas_path.hpp"
#include "core/gas/gas_spec.hpp"
#include "core/stroke/stroke.hpp"

namespace ink::gas_test {

/// A stroke through `points`, one straight cubic per piece.
inline Stroke strokeThrough(const std::vector<Vec2>& points) {
  Stroke s;
  s.path.points.push_back(points.front());
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Vec2 a = points[i - 1], b = points[i];
    s.path.points.push_back(a + (b - a) / 3.0);
    s.path.points.push_back(a + 2.0 * (b - a) / 3.0);
    s.path.points.push_back(b);
  }
  s.path.widths.assign(s.path.points.size(), 2.0f);
  s.path.alphas.assign(s.path.points.size(), 1.0f);
  return s;
}

/// A chimney's plume: two parallel boundaries `width` apart rising `height` px from y = 0.
struct Plume {
  Stroke a, b;
  explicit Plume(double width = 100, double height = 300)
      : a(strokeThrough({{0, 0}, {0, -height}})), b(strokeThrough({{width, 0}, {width, -height}})) {}
};

/// A steady spec: no speed deviation, so every life is the same and counts are exact.
inline GasSpec steadySpec() {
  GasSpec spec;
  spec.isGas = true;
  spec.speedDeviation = 0;
  return spec;
}

inline GasPath plumePath(const GasSpec& spec, const Stroke* acceleration = nullptr, double width = 100,
                         double height = 300) {
  const Plume p(width, height);
  return GasPath::make(p.a, p.b, acceleration, spec).value();
}

}  // namespace ink::gas_test
