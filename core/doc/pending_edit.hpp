#pragma once
// An edit being made by a gesture that shows its result live (erasing, dragging a selection):
// strokes are replaced in the document as the gesture goes, and at the end the whole gesture
// becomes one Edit, so one undo takes all of it back.
//
// It keeps where its own strokes are (the originals it took out, by their place when the
// gesture began; the strokes it put in, by their place now), following each replacement, so
// neither starting a gesture nor finishing it reads the whole drawing.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/doc/edit.hpp"
#include "core/stroke/drawing_step.hpp"

namespace ink {

class PendingEdit {
 public:
  /// Starts on the sketch layer, or on `target`, as it is now.
  PendingEdit(const Document& doc, std::string label);
  PendingEdit(const Document& doc, DrawingRef target, std::string label);
  const DrawingRef& target() const { return target_; }

  /// Replaces the stroke at `index` by `replacement` (none, one or several strokes, in place).
  void replace(Document& doc, std::size_t index, std::vector<Stroke> replacement);
  /// The stroke with this id as it was when the gesture began, if the gesture changed it.
  const Stroke* original(const std::string& id) const;
  bool changed() const { return !originals_.empty() || !fresh_.empty(); }
  /// The replacements made since the last call, as drawing steps (for History::noteChange).
  std::vector<DrawingStep> takeSteps() { return std::exchange(steps_, {}); }

  /// The single edit that takes the document from the gesture's start to where it is now.
  Edit finish(const Document& doc) const;
  /// Puts the document back as it was when the gesture began.
  void revert(Document& doc) const;

 private:
  /// Where the untouched stroke now at `index` stood when the gesture began.
  std::uint32_t startIndexOf(std::size_t index) const;

  std::string label_;
  DrawingRef target_;
  std::uint64_t startNextId_;
  std::unordered_map<std::string, Stroke> originals_;         // changed strokes as they were
  std::vector<std::pair<std::uint32_t, std::string>> taken_;  // their places at the start, ascending
  std::vector<std::pair<std::uint32_t, std::string>> fresh_;  // strokes put in: places now, ascending
  std::vector<DrawingStep> steps_;
};

}  // namespace ink
