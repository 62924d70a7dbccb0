#pragma once
// Emotion groups (dissertation 6.3.1) as undoable commands: made from an instance's current
// emotion values, renamed, deleted (each a step of the model's header), and applied to an
// instance (keys on the timeline). Each is one undo step; a refusal changes nothing.
#include "core/commands/edit_plan.hpp"

namespace ink {

/// The values an instance's emotion channels have at `frame`, one per channel of `model` (a
/// keyed channel its track's value, else the instance's own, else the default; other channels
/// 0).
std::vector<double> emotionValuesAt(const Document& doc, const Instance& instance, const DocumentModel& model,
                                    double frame);

/// A new group `name` on the instance's model holding every emotion channel the instance has
/// above neutral at `frame` (its id in the plan). Refused, saying so, when none is.
EditPlan planNewEmotionGroup(const Document& doc, const std::string& instanceId, double frame, std::string name);
EditPlan planRenameEmotionGroup(const Document& doc, const std::string& modelId, const std::string& groupId,
                                std::string name);
EditPlan planDeleteEmotionGroup(const Document& doc, const std::string& modelId, const std::string& groupId);
/// Keys every member of the group on the instance at `frame` at its degree x amount / 100
/// (0 .. 100 %). A key already at that frame keeps its interpolation and takes the new value, so
/// applying again at another amount replaces those keys. Channels outside the group are left
/// as they are.
EditPlan planApplyEmotionGroup(const Document& doc, const std::string& instanceId, const std::string& groupId,
                               double frame, double amountPercent);

}  // namespace ink
