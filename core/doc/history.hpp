#pragma once
// The undoable command history, kept in the core: a bounded undo stack of Edits and a redo
// stack, plus the document revision counter that render caches and autosave watch.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "core/doc/drawing_journal.hpp"
#include "core/doc/edit.hpp"

namespace ink {

class History {
 public:
  static constexpr std::size_t kDefaultDepth = 500;
  explicit History(std::size_t depth = kDefaultDepth);

  /// Applies `edit` to `doc` and makes it the newest undo step; clears the redo stack.
  /// An empty edit changes nothing and is not recorded.
  void commit(Document& doc, Edit edit);
  /// Records an edit that the caller has already applied to the document (a gesture that
  /// previewed its change live, each change reported by noteChange); clears the redo stack.
  void record(Edit edit);
  /// Records an edit the caller applied just now (applyEdit), with no other report of it.
  void recordApplied(Edit edit);

  bool undo(Document& doc);
  bool redo(Document& doc);
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  std::size_t undoCount() const { return undo_.size(); }
  std::size_t redoCount() const { return redo_.size(); }
  /// Label of the step undo() would take back ("" when none).
  std::string undoLabel() const;
  std::string redoLabel() const;
  /// The step undo() / redo() would take, if any (e.g. to see which drawing it touched).
  const Edit* undoEdit() const { return undo_.empty() ? nullptr : &undo_.back(); }
  const Edit* redoEdit() const { return redo_.empty() ? nullptr : &redo_.back(); }
  /// Heap bytes held by the undo and redo steps (for memory figures).
  std::size_t bytes() const;

  /// Forgets every step (New, Open); the revision still moves on.
  void clear();
  /// Bumped on every change of the document, through the history or not.
  std::uint64_t revision() const { return revision_; }
  /// For changes made outside commit/undo/redo (live previews while dragging, replacing the
  /// document), so caches still see them.
  void noteChange() { journal_.unknown(++revision_); }
  /// The same for a change that took only `drawing`'s strokes, by `steps`: caches kept per
  /// stroke then look only at the strokes the steps name.
  void noteChange(const DrawingRef& drawing, std::vector<DrawingStep> steps) {
    journal_.steps(++revision_, drawing, std::move(steps));
  }
  /// How `drawing`'s strokes went from revision `from` to `to` (DrawingJournal::between).
  std::optional<std::vector<DrawingStep>> drawingSteps(const DrawingRef& drawing, std::uint64_t from,
                                                       std::uint64_t to) const {
    return journal_.between(drawing, from, to);
  }
  /// Called with every edit the document takes through the history (commit, record, undo,
  /// redo; undo and redo pass the step taken back or done again), after it is applied: lets
  /// the autosave know which records changed without comparing the document.
  void observeSteps(std::function<void(const Edit&)> observer) { observer_ = std::move(observer); }

 private:
  void push(Edit edit);  // onto the undo stack, the observer told

  std::size_t depth_;
  std::deque<Edit> undo_;
  std::vector<Edit> redo_;
  std::uint64_t revision_ = 1;
  DrawingJournal journal_;
  std::function<void(const Edit&)> observer_;
};

}  // namespace ink
