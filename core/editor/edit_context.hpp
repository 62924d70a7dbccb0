#pragma once
// What the tools share: the document and its history, the view, the brush and eraser
// settings, and the selection. Owned by the Editor; tools get it by reference.
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/doc/history.hpp"
#include "core/editor/editor.hpp"
#include "core/group/pick_ops.hpp"
#include "core/editor/stroke_extents.hpp"
#include "core/face/expression_cache.hpp"

namespace ink {

/// The in-between the tools work on as on an extreme (dissertation 3.4: changing its curves
/// "will implicitly generate a new extreme frame"). Until an edit its drawing lives here, not
/// in the document; the first change puts the extreme in (realiseDraft), and the edit that
/// follows takes it as its steps before (adoptDraft): one undo step makes and edits it.
struct InbetweenDraft {
  std::string modelId;
  std::vector<double> coords;   // on the file's grid
  std::uint64_t revision = 0;   // the history revision it was evaluated at
  std::uint64_t idCounter = 0;  // the id counter its extreme's id was taken from
  step::InsertExtreme insert;   // the extreme it becomes (at the end of the model's extremes)
  std::uint64_t nextIdBefore = 0;
  bool inDocument = false;
  DrawingRef ref() const { return {modelId, insert.extreme.id}; }
};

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
  DrawingRef target;        // the drawing the tools edit (kept valid: falls back to the sketch layer)
  std::string currentPart;  // part new curves drawn in an extreme join
  /// The pen hands its finished strokes over instead of drawing them (Editor::setCaptureStrokes).
  bool captureStrokes = false;
  std::optional<Stroke> captured;
  /// Pieces cut by the gesture in progress -> the curve they were cut from (for reconciliation).
  std::unordered_map<std::string, std::string> pieceOf;
  /// Where the target's strokes reach (see stroke_extents.hpp); kept up to date across the
  /// editor's own edits, undo and redo, and measured again after any other change.
  mutable StrokeExtents extentCache;
  /// Where the selected strokes were last found (checked against their ids before use).
  mutable std::vector<std::size_t> selectedAt;

  // Level 3 (Group and Deform tools): the point pick belongs to `pickTarget`; the first look
  // at it after the target changed (setTarget, undo, opening) forgets it, with its pivot and
  // restored group.
  mutable PointPick pointPick;
  mutable std::uint64_t pickRevision = 0;  // history revision pointPick was last checked at
  mutable DrawingRef pickTarget;
  mutable std::optional<Vec2> pointPivot;  // explicit (or a restored group's anchor); none: box centre
  mutable std::string restoredGroup;       // the group restoreGroup picked, while the pick is its
  PickShape pickShape = PickShape::Lasso;
  std::string toolMessage;         // why the last Group/Deform action did nothing

  // The in-between drawn on (see InbetweenDraft); the target is its ref while it is drawn on.
  std::optional<InbetweenDraft> draft;
  ExpressionCache draftCache;  // of draftCacheModel at draftCacheRevision
  std::string draftCacheModel;
  std::uint64_t draftCacheRevision = 0;
  std::string madeExtreme;    // the extreme the last edit made of an in-between, until taken
  /// Whether the target is the in-between drawn on.
  bool onDraft() const { return draft && target == draft->ref(); }
  /// The drawing is about to change: the in-between drawn on goes into the document as its
  /// extreme (not yet an undo step). Nothing when the target is not an in-between.
  void realiseDraft();
  /// An in-between put in by realiseDraft that no edit took is taken out again: the document is
  /// exactly as before.
  void settleDraft();
  /// `e` (not yet recorded) makes the realised in-between's extreme first: its steps before.
  void adoptDraft(Edit& e);
  /// Commits a planned edit as it is (no reconciliation), taking the realised in-between along.
  void commitPlain(Edit e);

  /// CSS px on screen → scene px at the current zoom.
  double cssToScene(double css) const { return css / (view.zoom > 0 ? view.zoom : 1.0); }
  /// The target drawing's curves (hidden ones included).
  std::vector<Stroke>& drawing();
  const std::vector<Stroke>& drawing() const;
  /// The extents of the target drawing's strokes, index for index.
  const std::vector<StrokeExtent>& extents() const;
  /// After a history step taken from revision `before`: `e` is the step's edit (reverted when
  /// undone), so the extents follow it instead of being measured again.
  void followHistory(std::uint64_t before, const Edit* e, bool reverted);
  /// Applies a drawing edit made on the target (not yet applied) as one undo step; in an extreme
  /// it is reconciled with the model's other extremes within the same step.
  void commit(Edit e);
  /// Records a drawing edit on the target that the gesture has already applied (reconciled
  /// likewise).
  void record(Edit e);
  /// Falls back to the sketch layer if the target drawing no longer exists.
  void validateTarget();
  /// Selection ids that still exist, as indices in the target drawing's order.
  std::vector<std::size_t> selectedIndices() const;
  void setSelection(std::vector<std::string> ids);
  /// Selects the stroke at `index` of the target alone (a tap found it there), if visible:
  /// nothing in the drawing is searched.
  void selectOne(std::size_t index);
  /// The point pick of the target (empty if it was made on another drawing), its points
  /// checked against the target's curves (stale ones dropped).
  const PointPick& pick() const;
  /// Makes `p` the target's pick; forgets the pivot and any restored group.
  void setPick(PointPick p);
};

}  // namespace ink
