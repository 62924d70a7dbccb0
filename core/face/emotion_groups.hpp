#pragma once
// The rules of an emotion group (dissertation 6.3.1) and what it is made from and gives: a group
// is made from an instance's current emotion-channel values (those above neutral), and applied
// as its degrees scaled by an amount. Planning the undoable edits is core/commands' work.
#include <cstddef>
#include <string>
#include <vector>

#include "core/face/emotion_group.hpp"
#include "core/model/model.hpp"

namespace ink {

/// Why `group` cannot stand in `model` ("" when it can): a name of 1 .. maxNameBytes bytes;
/// each member an emotion channel of the model, listed once, at a finite degree 0 .. 100.
/// A group may have no members (its channels were all removed): it then applies nothing.
std::string emotionGroupProblem(const Model& model, const EmotionGroup& group, std::size_t maxNameBytes);

/// The members a group made of `values` (one per channel of `model`, in its order) holds: every
/// emotion channel whose value is above neutral, in channel order, its degree clamped to
/// 0 .. 100 and snapped to the file's grid. Non-finite values count as neutral. Empty when no
/// emotion channel is above neutral.
std::vector<EmotionDegree> degreesFromValues(const Model& model, const std::vector<double>& values);

/// The group's degrees scaled by `amountPercent` (0 .. 100, clamped; not finite counts as 0),
/// each snapped to the file's grid: what applying it at that amount keys.
std::vector<EmotionDegree> scaledDegrees(const EmotionGroup& group, double amountPercent);

/// The group with this id in `groups`, or null.
const EmotionGroup* findEmotionGroup(const std::vector<EmotionGroup>& groups, const std::string& id);

}  // namespace ink
