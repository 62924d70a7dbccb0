#pragma once
// How a stroke looks, and how pen pressure shaped it when it was drawn.
#include <cstdint>
#include <optional>

#include "core/stroke/brush_style.hpp"

namespace ink {

/// Straight (not premultiplied) sRGB colour, 0..1 per channel.
struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
  bool operator==(const Rgba&) const = default;
};

/// Pressure p in 0..1 maps to width = minWidth + (maxWidth - minWidth) * p^gamma. With
/// `enabled` false (and always for a mouse) every point gets maxWidth.
struct PressureCurve {
  bool enabled = true;
  float minWidth = 0.5f;   // scene px
  float maxWidth = 6.0f;   // scene px
  float gamma = 1.0f;      // < 1 soft pen (thick early), > 1 firm pen
  bool drivesOpacity = false;
  float minOpacity = 0.2f;  // opacity multiplier at zero pressure when drivesOpacity

  float width(float pressure) const;
  float opacity(float pressure) const;
  bool operator==(const PressureCurve&) const = default;
};

struct StrokeStyle {
  Rgba color{0.08f, 0.08f, 0.1f, 1.0f};
  std::optional<Rgba> fill;  // only drawn when the stroke is closed
  PressureCurve pressure;
  BrushStyle brush;  // how the curve is painted (solid line by default)
  bool operator==(const StrokeStyle&) const = default;
};

}  // namespace ink
