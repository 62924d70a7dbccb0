#pragma once
// A stroke's fitted path as the page reads it: views into the stroke, copied once into typed
// arrays by the bindings.
#include <span>
#include <string>

#include "core/base/fields.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// A stroke's fitted path: control points as x, y pairs (3n + 1 points for n segments, scene
/// px), full widths and opacity multipliers per control point; views into the stroke, valid
/// until it changes.
struct StrokePathInfo {
  std::string id;
  std::span<const double> points;
  std::span<const float> widths, alphas;
  float opacity = 1;  // the stroke colour's alpha
  static constexpr auto fields() {
    return std::tuple{field("id", &StrokePathInfo::id), field("points", &StrokePathInfo::points),
                      field("widths", &StrokePathInfo::widths), field("alphas", &StrokePathInfo::alphas),
                      field("opacity", &StrokePathInfo::opacity)};
  }
};

StrokePathInfo pathInfoOf(const Stroke& s);

}  // namespace ink
