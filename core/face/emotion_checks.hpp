#pragma once
// The rules a model's facial emotion channels, emotion groups and generated marks keep
// (docs/file-format.md, format 9): one rule set for the file reader (which names the path in the
// file) and for the edits (core/commands/model_soundness, which names the thing for the
// animator). An emotion channel is a custom channel of existing parts, each listed once, running
// 0..100 % from its neutral default 0; a group's members are emotion channels of the model, each
// once, at a finite degree 0..100; a generated extreme names an emotion channel.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/face/emotion_group.hpp"
#include "core/model/model.hpp"

namespace ink {

/// The first broken rule: where it stands (as the file's path names it, relative to the model:
/// `<list>[index].<field>[item].<itemField>`), what is wrong, and whom it concerns.
struct EmotionProblem {
  const char* list = "";            // "channels", "emotionGroups" or "extremes"
  std::size_t index = 0;            // in that list
  const char* field = "";           // "parts", "min", "max", "default", "id", "members", "generated"
  std::optional<std::size_t> item;  // an entry of that field (a part, a member)
  const char* itemField = nullptr;  // within the entry ("channel", "degree") or null
  std::string message;              // "no part \"p9\" in this model"
  std::string subject;              // "Emotion channel 'smile'", "Emotion group 'cheeky'", "Extreme e5"
};

std::optional<EmotionProblem> emotionProblem(const Model& model, const std::vector<EmotionGroup>& groups);

}  // namespace ink
