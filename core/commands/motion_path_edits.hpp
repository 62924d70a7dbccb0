#pragma once
// Undoable commands on drawn arcs of motion (core/anim/motion_path.hpp): set an instance's path
// from the pen's points (fitted here), or take it away. One timeline edit each.
#include <string>
#include <vector>

#include "core/commands/edit_plan.hpp"
#include "core/doc/document.hpp"

namespace ink {

/// The instance's path becomes the curve fitted (within `tolerance` scene px) to `drawn`
/// (scene px), replacing any it had. An instance without position keys gets keys at the path's
/// start on frame 0 and its end on the last frame (linear), in the same edit. Refused for a
/// missing instance, or points that make no path (motion_path_fit.hpp).
EditPlan planSetMotionPath(const Document& doc, const std::string& instance, std::vector<Vec2> drawn,
                           double tolerance, const char* label);
/// The point of the instance's drawing whose travel a path shows (model px from its origin): the
/// centre of its model's first extreme. The path is kept as the instance origin's travel; the
/// pen and the camera view's chart are this far from it, so the line is where the drawing is.
Vec2 pathAnchor(const Document& doc, const std::string& instance);
/// Takes the instance's path away (its keys stay, and play in straight lines again).
EditPlan planRemoveMotionPath(const Document& doc, const std::string& instance);

}  // namespace ink
