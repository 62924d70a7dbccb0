#pragma once
// How the strokes of a drawing view came from those of the earlier views of the same drawing,
// view revision by view revision (core/stroke/drawing_step.hpp), kept by whoever makes the views
// (the studio's ShownDrawing) and read by the render caches: after an edit of one stroke of a
// 10,000-stroke sketch they look at that stroke, not at the 10,000.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/stroke/drawing_step.hpp"

namespace ink {

class DrawingChanges {
 public:
  /// Steps kept (the oldest views' are forgotten past it); a cache further behind looks at
  /// everything again.
  static constexpr std::size_t kMaxSteps = 256;

  /// The view at `revision` is not known to come from any earlier one.
  void reset(std::uint64_t revision);
  /// The view at `revision` came from the previous one by `steps` (none: the same strokes).
  void add(std::uint64_t revision, std::span<const DrawingStep> steps);
  /// The steps from the view at `revision` to the latest, in order; nothing when not known.
  std::optional<std::span<const DrawingStep>> since(std::uint64_t revision) const;
  /// The latest view's revision.
  std::uint64_t revision() const { return latest_; }

 private:
  std::uint64_t knownFrom_ = 0, latest_ = 0;  // views from knownFrom_ to latest_ are connected
  std::vector<DrawingStep> steps_;
  std::vector<std::uint64_t> stepRevision_;   // the view each step led to
};

}  // namespace ink
