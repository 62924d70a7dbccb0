#pragma once
// Writing one stroke of a particle's component into a slot of the frame's drawing, placed
// (docs/gas.md, "Drawing a frame"). A frame of 10,000 particles writes tens of thousands of
// strokes into slots that hold last frame's strokes, often of the same component, where every
// field but the points and widths is equal already: so each field is compared first and
// written only when it differs, which also leaves the slot's other cache lines clean.
#include "core/model/drawing_transform.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// How a particle's stroke is written: as the animator drew it, or (common outlines) its
/// outline alone, widened to twice its width because the interior drawn later covers the inner
/// half, or its interior alone (the fill, the outline made transparent).
enum class StrokePass { AsDrawn, OutlineOnly, InteriorOnly };

/// What placing a component's stroke needs to know of it, found once per memoised in-between.
struct StrokeLook {
  /// A solid closed stroke with a fill: it has an outline and an interior to draw apart.
  bool splits = false;
  /// No flow (with its weights and runs), lean or paint dabs: a slot only needs those
  /// emptied (an in-between of solid strokes has none).
  bool bare = false;
};

StrokeLook lookOf(const Stroke& s);

/// Makes `slot` equal to `from` (whose look is `look`) as `pass` writes it, placed by `place`
/// (points moved, widths scaled), whatever the slot held; its memory is reused. `placed`, when
/// given, holds `from`'s points placed by `place` already (its outline's slot, for an
/// interior): they are copied, not computed again.
void placeStrokeInto(const Stroke& from, StrokeLook look, const DrawingTransform& place, StrokePass pass,
                     Stroke& slot, const Vec2* placed = nullptr);

}  // namespace ink
