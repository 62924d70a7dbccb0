#pragma once
// What a point transform moves: the pick, and after restoreGroup the points of the restored
// group's descendants too (rotating the upper arm carries the forearm and the hand). In the
// sketch layer the anchors of the restored group and its descendants move with their points;
// a model's anchors are shared by all its extremes, so a move in one extreme leaves them.
#include <vector>

#include "core/geom/affine.hpp"
#include "core/editor/edit_context.hpp"

namespace ink {

/// The groups of the drawing `ref`: the sketch layer's or its model's (null if none).
const std::vector<PointGroup>* groupsOf(const Document& doc, const DrawingRef& ref);
std::vector<PointGroup>* groupsOf(Document& doc, const DrawingRef& ref);
/// The points a transform of the target's pick moves.
PointPick movingPick(const EditContext& ctx);
/// The sketch layer's groups with the anchors a transform m of the pick carries moved; none
/// when nothing of them moves (a model target, or no restored group).
std::optional<std::vector<PointGroup>> carriedAnchors(const EditContext& ctx, const Affine& m);

}  // namespace ink
