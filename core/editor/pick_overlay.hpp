#pragma once
// How a point pick is shown: the picked part of each curve highlighted (the segments any
// picked control point shapes). The control points themselves appear only in the inspection
// view (show curve structure).
#include "core/group/point_selection.hpp"
#include "core/render/overlay.hpp"

namespace ink {

inline constexpr Rgba kPickColour{0.95f, 0.45f, 0.1f, 0.9f};

void drawPick(const std::vector<Stroke>& drawing, const PointPick& pick, bool showPoints, Overlay& out);

}  // namespace ink
