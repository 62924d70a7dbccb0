#pragma once
// A stroke: what the pen did (samples), what it became (path), and how it looks (style).
#include <cstdint>
#include <string>
#include <vector>

#include "core/stroke/fit_settings.hpp"
#include "core/stroke/sample.hpp"
#include "core/stroke/stroke_path.hpp"
#include "core/stroke/stroke_style.hpp"

namespace ink {

struct Stroke {
  std::string id;                // stable, unique in the document
  Device device = Device::Pen;   // what drew it (a mouse stroke has constant width)
  std::vector<Sample> samples;   // raw samples as drawn (scene px, ms)
  FitSettings fit;               // settings the path was fitted with
  StrokePath path;               // the fitted curve
  StrokeStyle style;
  bool closed = false;           // end meets start; only closed strokes are filled
  bool visible = true;           // false: kept (e.g. in an extreme where the part is hidden) but not drawn
  /// Airbrush paint that flowed while the pen was held still: one entry per extra dab, its
  /// place along the curve as a fraction of arc length (0..1, ascending). Derived from the
  /// samples' times when the stroke is drawn, kept so in-betweens and edits carry it.
  std::vector<float> flow;
  /// Opacity multiplier of each flow dab, one per `flow` entry; empty means all 1. Only
  /// in-betweens fill it (each extreme's flow at that extreme's weight, so flow fades
  /// continuously between extremes); never saved.
  std::vector<float> flowWeights;
  bool operator==(const Stroke&) const = default;
};

}  // namespace ink
