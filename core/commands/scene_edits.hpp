#pragma once
// Edits of the scene (instances, camera) and the timeline (keys, fps, length), each planned as
// one Edit with before/after snapshots of what it changes.
#include "core/commands/edit_plan.hpp"

namespace ink {

EditPlan planAddInstance(const Document& doc, const std::string& modelId, glm::dvec3 position, Orientation o);
EditPlan planPlaceInstance(const Document& doc, const std::string& instanceId, glm::dvec3 position, Orientation o);
/// Removes the instance and the tracks animating it.
EditPlan planRemoveInstance(const Document& doc, const std::string& instanceId);
EditPlan planSetCamera(const Document& doc, const Camera& camera);

/// Inserts the key in the target's track (created if needed), or replaces the key at its frame.
EditPlan planSetKey(const Document& doc, const TrackTarget& target, Key key);
/// Removes the key at `frame` (and the track when it was its last key).
EditPlan planDeleteKey(const Document& doc, const TrackTarget& target, double frame);
/// Retimes a key; refused if another key sits at `to`.
EditPlan planMoveKey(const Document& doc, const TrackTarget& target, double from, double to);
EditPlan planSetFps(const Document& doc, int fps);
EditPlan planSetFrameCount(const Document& doc, int frames);
/// Replaces the whole timeline in one undoable edit (the other key edits of the editor build on it).
EditPlan planTimeline(const Document& doc, Timeline after, const char* label);
/// A frame as refusals name it: "12", "12.5" (not std::to_string's "12.000000").
std::string frameText(double frame);

}  // namespace ink
