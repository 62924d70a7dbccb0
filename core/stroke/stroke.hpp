#pragma once
// A stroke: what the pen did (samples), what it became (path), and how it looks (style).
#include <cstdint>
#include <string>
#include <vector>

#include "core/stroke/fit_settings.hpp"
#include "core/stroke/paint_dab.hpp"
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
  /// Airbrush paint released with time (format 6): where the pen was along the curve at every
  /// tick of the flow rate (1 / flowRate s apart), as fractions of arc length (0..1,
  /// ascending). Each pair of consecutive ticks holds one dab's paint, spread evenly between
  /// them: a slow stroke has close ticks (dense paint), a resting pen equal ones (paint piles
  /// up). Derived from the samples' times when the stroke is drawn (core/brush/dab_flow.cpp),
  /// kept so in-betweens and edits carry it.
  std::vector<float> flow;
  /// Opacity multiplier of the flow between each tick and the next, one per `flow` entry;
  /// empty means all 1. Only in-betweens fill it (each extreme's flow at that extreme's
  /// weight, so flow fades continuously between extremes); never saved.
  std::vector<float> flowWeights;
  /// In-betweens: where each extreme's run of ticks starts in `flow` (paint lies only between
  /// ticks of one run); empty: one run. Never saved.
  std::vector<std::uint32_t> flowRuns;
  /// The pen's lean along the curve (format 6): x, y pairs at evenly spaced arc fractions
  /// (first at 0, last at 1), the part of the pen's unit direction that lies in the paper
  /// (length cos(altitude), pointing along the azimuth), scene axes. Empty: an upright pen.
  /// Made from the samples' tilt (core/stroke/pen_lean.hpp); blended in in-betweens.
  std::vector<float> lean;
  /// Paint on an approximate 3D object (chapter 5, core/approx): when not empty, a Paint or Air
  /// stroke paints exactly these dabs instead of spacing dabs along its path. Written by the
  /// frame for each painted stroke at each frame; never saved.
  std::vector<PaintDab> paintDabs;
  bool operator==(const Stroke&) const = default;
};

}  // namespace ink
