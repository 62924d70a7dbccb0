#pragma once
// One undoable change of the document, as data: the strokes it removed from one drawing (the
// sketch layer or one extreme; with their indices in the old drawing order) and the strokes it
// added (with their indices in the new order); then a journal of model steps (structural model
// changes and the reconciliation of the other extremes, model_step.hpp); optionally the scene
// and the timeline before and after, and a change of the document's own properties (name,
// paper), of the sketch layer's groups, the deformation settings and the brush tips. Applying and reverting are exact inverses, so undo gives back the very same document.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/doc/document.hpp"
#include "core/doc/drawing_ref.hpp"
#include "core/doc/model_step.hpp"

namespace ink {

struct IndexedStroke {
  std::size_t index = 0;  // position in the drawing order (see Edit)
  Stroke stroke;
  bool operator==(const IndexedStroke&) const = default;
};

/// The document's own properties, for edits such as "Paper colour" or "Rename".
struct DocumentProps {
  std::string name;
  Rgba paper;
  bool operator==(const DocumentProps&) const = default;
};

struct Edit {
  std::string label;                   // what the user did ("Draw", "Erase", "Move", ...)
  DrawingRef target;                   // the drawing `removed` and `added` refer to
  std::vector<IndexedStroke> removed;  // indices in the order before the edit, ascending
  std::vector<IndexedStroke> added;    // indices in the order after the edit, ascending
  std::uint64_t nextIdBefore = 0, nextIdAfter = 0;  // restored so ids replay identically
  std::optional<DocumentProps> propsBefore, propsAfter;
  /// Applied before the drawing change: the extreme an edit of an in-between makes first
  /// (dissertation 3.4), so making it and the edit are one undo step.
  std::vector<ModelStep> stepsBefore;
  std::vector<ModelStep> modelSteps;   // applied after the drawing change, in order
  std::optional<Scene> sceneBefore, sceneAfter;
  std::optional<Timeline> timelineBefore, timelineAfter;
  // Level 3 and brushes: the sketch layer's groups, the deformation settings, the brush tips.
  std::optional<std::vector<PointGroup>> groupsBefore, groupsAfter;
  std::optional<DeformSettings> deformBefore, deformAfter;
  std::optional<std::vector<BrushTip>> tipsBefore, tipsAfter;

  bool empty() const {
    return removed.empty() && added.empty() && propsBefore == propsAfter && modelSteps.empty() && stepsBefore.empty() &&
           sceneBefore == sceneAfter && timelineBefore == timelineAfter &&
           groupsBefore == groupsAfter && deformBefore == deformAfter && tipsBefore == tipsAfter;
  }
  /// True when the edit changes the strokes of its target drawing.
  bool drawsOnTarget() const { return !removed.empty() || !added.empty(); }
  /// Heap bytes held (for undo memory figures).
  std::size_t bytes() const;
};

/// Applies the steps before, removes `removed` from the target drawing (back to front), inserts
/// `added` (front to back), then applies the model steps, the scene, timeline and properties.
void applyEdit(Document& doc, const Edit& edit);
/// The exact inverse of applyEdit.
void revertEdit(Document& doc, const Edit& edit);

// The helpers below take nextIdBefore/After from doc.nextId as it is now; a caller that minted
// fresh ids for the edit sets nextIdBefore to the value before minting.

/// An edit that only adds `stroke` at the top of the drawing order (of the sketch layer, or of
/// `target`).
Edit addStrokeEdit(const Document& doc, Stroke stroke, std::string label);
Edit addStrokeEdit(const Document& doc, const DrawingRef& target, Stroke stroke, std::string label);
/// An edit that replaces the strokes at `indices` (ascending) by `replacements`, each in place.
Edit replaceStrokesEdit(const Document& doc, const std::vector<std::size_t>& indices,
                        std::vector<Stroke> replacements, std::string label);
Edit replaceStrokesEdit(const Document& doc, const DrawingRef& target,
                        const std::vector<std::size_t>& indices, std::vector<Stroke> replacements,
                        std::string label);
/// An edit made only of model steps (and the scene/timeline snapshots the caller adds).
Edit modelEdit(const Document& doc, std::vector<ModelStep> steps, std::string label);

}  // namespace ink
