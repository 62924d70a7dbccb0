#include "core/doc/drawing_ref.hpp"

#include "core/doc/document.hpp"

namespace ink {

const std::vector<Stroke>* drawingOf(const Document& doc, const DrawingRef& ref) {
  if (ref.isSketch()) return &doc.strokes;
  for (const Model& m : doc.models) {
    if (m.id != ref.modelId) continue;
    for (const Extreme& e : m.extremes)
      if (e.id == ref.extremeId) return &e.curves;
    return nullptr;
  }
  return nullptr;
}

std::vector<Stroke>* drawingOf(Document& doc, const DrawingRef& ref) {
  return const_cast<std::vector<Stroke>*>(drawingOf(static_cast<const Document&>(doc), ref));
}

}  // namespace ink
