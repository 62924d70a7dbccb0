#pragma once
// The samples as the fitter sees them: sanitised, without duplicates, relative to the first
// sample (so strokes at enormous coordinates keep sub-pixel precision), with their arc length
// and the width and opacity the pressure curve gives them.
#include <cstddef>
#include <vector>

#include "core/geom/vec2.hpp"
#include "core/stroke/sample.hpp"
#include "core/stroke/stroke_style.hpp"

namespace ink::fit {

/// Pressure given to a sample whose pressure is NaN or infinite: what Pointer Events report for
/// a device without pressure while a button is down.
inline constexpr float kDefaultPressure = 0.5f;
/// Two positions closer than this (scene px) are the same point: the later one adds nothing.
inline constexpr double kDuplicateDistance = 1e-6;

/// Cleans s in place: false if its position is not finite (drop it); non-finite pressure becomes
/// kDefaultPressure, pressure is clamped to 0..1, non-finite tilt or time become 0.
bool sanitise(Sample& s);

/// The pressure curve a device really has: a mouse or touch has no pressure (constant width).
PressureCurve effectivePressure(const PressureCurve& pressure, Device device);

struct FitPoints {
  Vec2 origin{0, 0};            // first sample, scene px; every p is relative to it
  std::vector<Vec2> p;          // distinct positions, relative to origin
  std::vector<double> arc;      // arc length along the polyline up to p[i], scene px
  std::vector<float> width;     // full width at p[i], scene px
  std::vector<float> alpha;     // opacity multiplier at p[i]

  std::size_t size() const { return p.size(); }
  bool empty() const { return p.empty(); }
  std::size_t last() const { return p.size() - 1; }
  /// Appends a sanitised sample at absolute position pos; false if it duplicates the last point.
  bool push(Vec2 pos, float pressure, const PressureCurve& curve);
  /// Relative point back to scene px.
  Vec2 absolute(Vec2 rel) const { return origin + rel; }
};

}  // namespace ink::fit
