#pragma once
// What the tools share: the document and its history, the view, the brush and eraser
// settings, and the selection. Owned by the Editor; tools get it by reference.
#include <optional>
#include <string>
#include <vector>

#include "core/doc/history.hpp"
#include "core/edit/editor.hpp"

namespace ink {

struct EditContext {
  Document doc;
  History history;
  View view;
  Brush brush;
  EraserMode eraserMode = EraserMode::WholeStroke;
  double eraserRadiusCss = 10;
  std::vector<std::string> selection;
  std::optional<Vec2> pivot;  // explicit pivot; none: the selection box centre
  bool showCurveStructure = false;

  /// CSS px on screen → scene px at the current zoom.
  double cssToScene(double css) const { return css / (view.zoom > 0 ? view.zoom : 1.0); }
  void commit(Edit e) { history.commit(doc, std::move(e)); }
  /// Selection ids that still exist, as document indices in drawing order.
  std::vector<std::size_t> selectedIndices() const;
  void setSelection(std::vector<std::string> ids);
};

}  // namespace ink
