#pragma once
// DrawBranch's affine steps (dissertation 8.4.2, Listing 8.2) on a branch's in-between drawing:
// turned about Z so the line joining its lower and upper midpoints is vertical (alignment), then
// its height scaled to the 3D branch's projected length, turned to the projected direction and
// moved to the projected base. The width is not stretched with the height: widths go by age.
#include "core/geom/affine.hpp"

namespace ink {

/// The turn about `lowerMid` (a rotation in the picture plane) that puts `upperMid` straight
/// above it (towards -y): the alignment of a drawn branch the animator drew nearly upright.
Affine alignBranch(Vec2 lowerMid, Vec2 upperMid);

/// For a branch drawing aligned (upper midpoint `height` px straight above `lowerMid`): the map
/// that puts lowerMid on the projected base and the upper midpoint on the projected tip, keeping
/// horizontal distances (the widths) as they are. A zero-length branch (base == tip) shrinks the
/// drawing's height to nothing, upright.
Affine placeAlignedBranch(Vec2 lowerMid, double height, Vec2 base, Vec2 tip);

/// DrawFoliage's step (dissertation 8.4.3, Listing 8.3): the foliage element's in-between scaled
/// whole (its proportions kept) so its height is the branch's projected length, turned to the
/// projected direction and placed with `lowerMid` on the projected base.
Affine placeFoliage(Vec2 lowerMid, double height, Vec2 base, Vec2 tip);

}  // namespace ink
