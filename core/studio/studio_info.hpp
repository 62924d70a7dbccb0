#pragma once
// Plain values the page reads about the drawing, the brush and the last frame.
#include <span>
#include <string>

#include "core/base/fields.hpp"
#include "core/brush/brush_tip.hpp"
#include "core/stroke/stroke.hpp"
#include "core/studio/brush_settings.hpp"

namespace ink {

/// What the last frame cost and drew.
struct FrameStats {
  int strokes = 0;         // strokes of the sketch layer
  int drawCalls = 0;       // draw commands of the last frame
  double coreFrameMs = 0;  // core work of the last frame: pointer batches since the frame before,
                           // evaluating the drawing shown, building its render data (not GL)
  double evaluateMs = 0;   // of which: the in-between or animation frame (with onion skins)
  int shownStrokes = 0;    // strokes in the drawing shown
  int dabs = 0;            // dab instances of the brush strokes drawn
  int brushStrokes = 0;    // paint and air brush strokes drawn
  static constexpr auto fields() {
    return std::tuple{field("strokes", &FrameStats::strokes),         field("drawCalls", &FrameStats::drawCalls),
                      field("coreFrameMs", &FrameStats::coreFrameMs), field("evaluateMs", &FrameStats::evaluateMs),
                      field("shownStrokes", &FrameStats::shownStrokes), field("dabs", &FrameStats::dabs),
                      field("brushStrokes", &FrameStats::brushStrokes)};
  }
};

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

struct BrushStyleInfo {
  std::string kind;  // "solid", "paint" or "air"
  double softness = 0, spacing = 0, flowRate = 0, jitter = 0;
  std::string tipId;
  double opacity = 1;  // the colour's alpha
  static constexpr auto fields() {
    return std::tuple{field("kind", &BrushStyleInfo::kind),         field("softness", &BrushStyleInfo::softness),
                      field("spacing", &BrushStyleInfo::spacing),   field("flowRate", &BrushStyleInfo::flowRate),
                      field("jitter", &BrushStyleInfo::jitter),     field("tipId", &BrushStyleInfo::tipId),
                      field("opacity", &BrushStyleInfo::opacity)};
  }
  bool operator==(const BrushStyleInfo&) const = default;
};

struct TipInfo {
  std::string id, name;
  int width = 0, height = 0;
  static constexpr auto fields() {
    return std::tuple{field("id", &TipInfo::id), field("name", &TipInfo::name), field("width", &TipInfo::width),
                      field("height", &TipInfo::height)};
  }
};

}  // namespace ink
