#pragma once
// Moving picked control points: the curves they belong to as they were when the move began,
// the moved curves (only picked points change; the rest of each curve stays exactly where it
// was, so the part between stretches), and the frame of handles around the picked points.
#include <optional>
#include <span>
#include <vector>

#include "core/doc/pending_edit.hpp"
#include "core/geom/affine.hpp"
#include "core/editor/edit_context.hpp"
#include "core/editor/selection_frame.hpp"
#include "core/group/point_selection.hpp"

namespace ink {

/// One picked curve as the move began: where it sits in the drawing and which points move.
struct PickedCurve {
  std::size_t index = 0;
  Stroke original;
  std::vector<std::uint32_t> points;
};

/// The picked curves of `drawing` (the pick checked against it), in drawing order.
std::vector<PickedCurve> capturePick(const std::vector<Stroke>& drawing, const PointPick& pick);
/// The curve's path with its picked points moved by m (their widths scaled by
/// m.widthScale()).
StrokePath movedPath(const PickedCurve& c, const Affine& m);
/// The curve's path with its picked points put at `to` (one per picked point, in order).
StrokePath placedPath(const PickedCurve& c, std::span<const Vec2> to);
/// The curve with path `moved` and its raw samples following it (follow_samples.hpp).
Stroke movedPoints(const PickedCurve& c, const Affine& m);

/// Shows `moved` as the curve's path during a gesture: the first time through `pending`, then
/// in place (a drag frame costs no reordering of the drawing). The samples follow only when
/// `final`, at the gesture's end, since a refit needs them and a preview does not.
void showPath(EditContext& ctx, PendingEdit& pending, const PickedCurve& c, StrokePath moved, bool final);

/// The handle frame around the picked points' box (scene px): a box thinner than the handles'
/// reach is widened about its centre so every handle can still be grabbed.
SelectionFrame pointFrame(const Box& box, std::optional<Vec2> pivot, double cssToScene);

}  // namespace ink
