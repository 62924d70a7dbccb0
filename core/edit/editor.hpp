#pragma once
// The editor: turns batches of pointer samples into tool actions and undoable commands on the
// document. Knows nothing of the DOM, GL or Emscripten; the wasm app and the tests drive it the
// same way, with recorded input.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/doc/document.hpp"
#include "core/render/overlay.hpp"
#include "core/render/render_data.hpp"
#include "core/stroke/fit_settings.hpp"
#include "core/stroke/stroke_style.hpp"

namespace ink {

/// Layout of one pointer record in a batch (doubles): what web/ sends once per animation frame.
namespace pointer_record {
inline constexpr std::size_t kSize = 9;
enum Field : std::size_t { Phase = 0, DeviceKind, Flags, X, Y, Pressure, TiltX, TiltY, TimeMs };
enum Phase : int { Down = 0, Move = 1, Up = 2, Cancel = 3, Predicted = 4 };
inline constexpr int kFlagEraserEnd = 1;  // pen used with its eraser end (or eraser button)
}  // namespace pointer_record

enum class Tool { Pen, Eraser, Select };
enum class EraserMode { WholeStroke, Partial };

/// Settings for the next strokes drawn.
struct Brush {
  StrokeStyle style;
  FitSettings fit;
  bool fillClosed = false;  // closed strokes get style.fill (or the colour) when true
};

class Editor {
 public:
  Editor();
  ~Editor();

  const Document& document() const;
  /// Replaces the whole document (New, Open); clears the undo history and the selection.
  void replaceDocument(Document doc);
  /// Bumped on every change to the document's strokes (for render caches and autosave).
  std::uint64_t documentRevision() const;

  /// Feeds `count` records of pointer_record::kSize doubles; positions are canvas CSS px and
  /// are mapped into the scene through the current view.
  void pointer(const double* records, std::size_t count);

  void setTool(Tool tool);
  Tool tool() const;
  Brush& brush();
  void setEraser(EraserMode mode, double radiusCssPx);

  void setView(const View& view);
  const View& view() const;
  /// Pans and zooms so the whole drawing fits the canvas with a margin.
  void fitToDrawing();

  bool undo();
  bool redo();
  bool canUndo() const;
  bool canRedo() const;
  /// What undo / redo would take back or do again ("Draw", "Erase", ...; "" when nothing).
  std::string undoLabel() const;
  std::string redoLabel() const;

  // Document-level edits (undoable).
  void setPaper(Rgba paper);
  void rename(std::string name);

  EraserMode eraserMode() const;
  double eraserRadius() const;  // CSS px
  /// True while a gesture (stroke, erase, drag) is in progress.
  bool gestureActive() const;

  // Selection (ids of selected strokes) and what can be done with it.
  const std::vector<std::string>& selection() const;
  void select(std::vector<std::string> ids);
  void selectAll();
  void deleteSelection();
  void duplicateSelection();
  void setSelectionColor(Rgba color);
  void setSelectionFill(std::optional<Rgba> fill);
  void scaleSelectionWidth(double factor);
  /// Numeric transform of the selection about the pivot (scene px, degrees).
  void transformSelection(double dx, double dy, double rotateDeg, double scaleX, double scaleY);
  Vec2 pivot() const;
  void setPivot(Vec2 scenePoint);

  /// The stroke being drawn right now (committed segments + open tail + predicted tail), if any.
  const Stroke* liveStroke() const;
  void setShowCurveStructure(bool on);
  bool showCurveStructure() const;
  /// Lasso, selection box and handles, eraser cursor, curve structure (scene px).
  const Overlay& overlay() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace ink
