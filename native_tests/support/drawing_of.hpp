#pragma once
// Test helper: a document's sketch layer as the drawing view rendering reads (the studio makes
// these views in the app; render tests keep their drawings in a Document for convenience).
#include <cstdint>

#include "core/doc/document.hpp"
#include "core/render/drawing_view.hpp"

namespace ink {

inline DrawingView drawingOf(const Document& d, std::uint64_t revision) {
  DrawingView v;
  v.strokes = StrokeRuns(d.strokes);
  v.paper = d.paper;
  v.tips = d.tips;
  v.revision = revision;
  v.tipsRevision = revision;
  return v;
}

}  // namespace ink
