#pragma once
// One undoable change of the document, as data: the strokes it removed (with their indices in
// the old drawing order) and the strokes it added (with their indices in the new order), and
// optionally a change of the document's own properties (name, paper). Applying and reverting
// are exact inverses, so undo gives back the very same document.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/doc/document.hpp"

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
  std::vector<IndexedStroke> removed;  // indices in the order before the edit, ascending
  std::vector<IndexedStroke> added;    // indices in the order after the edit, ascending
  std::uint64_t nextIdBefore = 0, nextIdAfter = 0;  // restored so ids replay identically
  std::optional<DocumentProps> propsBefore, propsAfter;

  bool empty() const { return removed.empty() && added.empty() && propsBefore == propsAfter; }
};

/// Removes `removed` (back to front), then inserts `added` (front to back).
void applyEdit(Document& doc, const Edit& edit);
/// The exact inverse of applyEdit.
void revertEdit(Document& doc, const Edit& edit);

// The helpers below take nextIdBefore/After from doc.nextId as it is now; a caller that minted
// fresh ids for the edit sets nextIdBefore to the value before minting.

/// An edit that only adds `stroke` at the top of the drawing order.
Edit addStrokeEdit(const Document& doc, Stroke stroke, std::string label);
/// An edit that replaces the strokes at `indices` (ascending) by `replacements`, each in place.
Edit replaceStrokesEdit(const Document& doc, const std::vector<std::size_t>& indices,
                        std::vector<Stroke> replacements, std::string label);

}  // namespace ink
