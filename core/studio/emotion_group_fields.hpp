#pragma once
// The fields of an emotion group as the page reads it (model info `emotionGroups`,
// docs/automation.md): {id, name, members: [{channelId, degree}]}.
#include "core/base/fields.hpp"
#include "core/face/emotion_group.hpp"

namespace ink {

constexpr auto fieldsOf(const EmotionDegree*) {
  return std::tuple{field("channelId", &EmotionDegree::channelId), field("degree", &EmotionDegree::degree)};
}

constexpr auto fieldsOf(const EmotionGroup*) {
  return std::tuple{field("id", &EmotionGroup::id), field("name", &EmotionGroup::name),
                    field("members", &EmotionGroup::members)};
}

}  // namespace ink
