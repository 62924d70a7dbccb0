#pragma once
// What the last frame cost and drew, as the page's status line and tests read it.
#include "core/base/fields.hpp"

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

}  // namespace ink
