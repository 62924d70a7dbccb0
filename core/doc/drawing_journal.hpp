#pragma once
// What each recent revision of the document did to the strokes of its drawings, as positions
// (core/stroke/drawing_step.hpp), so that caches kept per stroke (the render data of a 10,000-
// stroke sketch) follow an edit by looking at the strokes it touched instead of all of them.
// Kept by the history: every revision it bumps is journalled, a change that does not say what
// it did as "anything may have changed", so a cache never follows a change it was not told of.
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "core/doc/drawing_ref.hpp"
#include "core/doc/edit.hpp"
#include "core/stroke/drawing_step.hpp"

namespace ink {

class DrawingJournal {
 public:
  /// Revisions kept; a cache further behind looks at everything again.
  static constexpr std::size_t kDepth = 64;
  /// A step naming more strokes than this is journalled as unknown: looking at every stroke
  /// costs no more then.
  static constexpr std::size_t kMaxPositions = 4096;

  /// At `revision` anything may have changed.
  void unknown(std::uint64_t revision);
  /// At `revision` the strokes of `drawing` took `steps`, and nothing else changed.
  void steps(std::uint64_t revision, const DrawingRef& drawing, std::vector<DrawingStep> steps);
  /// At `revision` `e` was applied (or reverted) just then, as applyEdit / revertEdit do.
  void edit(std::uint64_t revision, const Edit& e, bool reverted);
  /// At `revision` `e` was recorded after the gesture that made it had applied it, each change
  /// of its strokes reported when made: its strokes may have changed in place, no more.
  void recorded(std::uint64_t revision, const Edit& e);

  /// How the strokes of `drawing` went from revision `from` to `to`: the steps in order (none
  /// when they did not change), or nothing when that is not known.
  std::optional<std::vector<DrawingStep>> between(const DrawingRef& drawing, std::uint64_t from,
                                                  std::uint64_t to) const;

 private:
  struct Entry {
    std::uint64_t revision = 0;
    bool known = false;
    DrawingRef drawing;              // whose strokes `steps` took
    std::vector<DrawingStep> steps;
    bool modelsChanged = false;      // model steps: any model's drawings may have changed
  };
  void push(Entry e);
  std::deque<Entry> entries_;
};

}  // namespace ink
