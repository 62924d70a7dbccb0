#pragma once
// An emotion group (dissertation 6.3.1): a named set of emotion-channel degrees for an expression
// the animator uses often ("cheeky": mouth smile 70 %, brows up 40 %). Applying it keys every
// member on an instance, scaled by an amount; the group itself lives with the model.
#include <string>
#include <vector>

namespace ink {

struct EmotionDegree {
  std::string channelId;  // an emotion channel of the model (Channel::partIds not empty)
  double degree = 0;      // 0..100 %
  bool operator==(const EmotionDegree&) const = default;
};

struct EmotionGroup {
  std::string id;    // stable within the model ("g1", ...)
  std::string name;  // shown to the animator
  std::vector<EmotionDegree> members;  // each channel at most once
  bool operator==(const EmotionGroup&) const = default;
};

}  // namespace ink
