#pragma once
// Which drawing an edit works on: the sketch layer (empty modelId) or one extreme of one model.
#include <string>
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink {

struct Document;

struct DrawingRef {
  std::string modelId;    // empty: the sketch layer (Document::strokes)
  std::string extremeId;  // the extreme of that model
  bool isSketch() const { return modelId.empty(); }
  bool operator==(const DrawingRef&) const = default;
};

/// The curves of the drawing `ref` points at (back to front), or null if it does not exist.
std::vector<Stroke>* drawingOf(Document& doc, const DrawingRef& ref);
const std::vector<Stroke>* drawingOf(const Document& doc, const DrawingRef& ref);

}  // namespace ink
