#pragma once
// What the paper shows, as rendering reads it: the strokes back to front, the paper colour and
// the brush tips they paint with. A view, not a copy: the spans point into the document (the
// sketch layer, an extreme's curves) or into frames an evaluator keeps (an in-between, the
// camera's picture and its onion skins), and stay valid until their owner changes them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/brush/brush_tip.hpp"
#include "core/render/drawing_changes.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Strokes in drawing order made of a few runs laid one over the other (onion skins under the
/// frame on show, say), read as one sequence without concatenating them.
class StrokeRuns {
 public:
  static constexpr std::size_t kMaxRuns = 4;

  StrokeRuns() = default;
  StrokeRuns(std::span<const Stroke> only) { add(only); }
  /// Adds `run` over the runs already there; empty runs are skipped.
  void add(std::span<const Stroke> run);

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const Stroke& operator[](std::size_t i) const;

 private:
  std::array<std::span<const Stroke>, kMaxRuns> runs_{};
  std::size_t count_ = 0, size_ = 0;
};

struct DrawingView {
  StrokeRuns strokes;
  Rgba paper{1, 1, 1, 1};
  std::span<const BrushTip> tips;
  /// Curves hidden in this drawing (Stroke::visible false) are drawn at this fraction of their
  /// opacity, so the animator can find them in the extreme being edited; 0 draws them not at all.
  float hiddenOpacity = 0;
  /// Changes whenever anything above changes (the strokes, their content, the tips); render
  /// caches look at the view again only then.
  std::uint64_t revision = 0;
  /// Changes whenever the tips may have (the document's revision, say): the tips are compared
  /// (ids and PNG bytes) only then, not on every new view of the same project.
  std::uint64_t tipsRevision = 0;
  /// How `strokes` came from those of the earlier views of the same maker (whose revisions these
  /// are), if it says: a render cache that built the maker's last views then looks only at the
  /// strokes that changed. Null: anything may have.
  const DrawingChanges* changes = nullptr;
};

}  // namespace ink
