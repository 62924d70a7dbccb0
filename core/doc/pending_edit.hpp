#pragma once
// An edit being made by a gesture that shows its result live (erasing, dragging a selection):
// strokes are replaced in the document as the gesture goes, and at the end the whole gesture
// becomes one Edit, so one undo takes all of it back.
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/doc/edit.hpp"

namespace ink {

class PendingEdit {
 public:
  /// Remembers the drawing order (of the sketch layer, or of `target`) as the gesture begins.
  PendingEdit(const Document& doc, std::string label);
  PendingEdit(const Document& doc, DrawingRef target, std::string label);
  const DrawingRef& target() const { return target_; }

  /// Replaces the stroke at `index` by `replacement` (none, one or several strokes, in place).
  void replace(Document& doc, std::size_t index, std::vector<Stroke> replacement);
  /// The stroke with this id as it was when the gesture began, if the gesture changed it.
  const Stroke* original(const std::string& id) const;
  bool changed() const { return !originals_.empty() || !fresh_.empty(); }

  /// The single edit that takes the document from the gesture's start to where it is now.
  Edit finish(const Document& doc) const;
  /// Puts the document back as it was when the gesture began.
  void revert(Document& doc) const;

 private:
  std::string label_;
  DrawingRef target_;
  std::vector<std::string> startOrder_;
  std::uint64_t startNextId_;
  std::unordered_map<std::string, Stroke> originals_;  // changed strokes as they were
  std::unordered_set<std::string> fresh_;               // ids of strokes the gesture put in
};

}  // namespace ink
