#include "core/face/emotion_groups.hpp"

#include <algorithm>
#include <cmath>

#include "core/face/emotion_channels.hpp"
#include "core/model/channel_values.hpp"

namespace ink {

namespace {

/// A degree clamped to 0 .. 100 on the file's grid, so a saved group or key reads back equal.
double onDegreeGrid(double v) {
  if (!std::isfinite(v)) return kNeutralDegree;
  return snapChannelValue(std::clamp(v, kNeutralDegree, kFullDegree));
}

}  // namespace

std::string emotionGroupProblem(const Model& model, const EmotionGroup& group, std::size_t maxNameBytes) {
  if (group.name.empty()) return "an emotion group needs a name";
  if (group.name.size() > maxNameBytes)
    return "an emotion group's name is at most " + std::to_string(maxNameBytes) + " bytes";
  for (std::size_t i = 0; i < group.members.size(); ++i) {
    const EmotionDegree& d = group.members[i];
    auto c = model.channelIndex(d.channelId);
    if (!c) return "emotion group " + group.name + " names no channel of the model: " + d.channelId;
    const Channel& ch = model.channels[*c];
    if (!ch.emotion()) return "emotion group " + group.name + ": " + ch.name + " is not an emotion channel";
    for (std::size_t j = 0; j < i; ++j)
      if (group.members[j].channelId == d.channelId)
        return "emotion group " + group.name + " lists " + ch.name + " twice";
    if (!std::isfinite(d.degree) || d.degree < kNeutralDegree || d.degree > kFullDegree)
      return "emotion group " + group.name + ": the degree of " + ch.name + " is 0 to 100 %";
  }
  return {};
}

std::vector<EmotionDegree> degreesFromValues(const Model& model, const std::vector<double>& values) {
  std::vector<EmotionDegree> out;
  for (std::size_t i = 0; i < model.channels.size() && i < values.size(); ++i) {
    if (!model.channels[i].emotion()) continue;
    const double degree = onDegreeGrid(values[i]);
    if (degree > kNeutralDegree) out.push_back({model.channels[i].id, degree});
  }
  return out;
}

std::vector<EmotionDegree> scaledDegrees(const EmotionGroup& group, double amountPercent) {
  const double amount = std::isfinite(amountPercent) ? std::clamp(amountPercent, 0.0, 100.0) : 0.0;
  std::vector<EmotionDegree> out = group.members;
  for (EmotionDegree& d : out) d.degree = onDegreeGrid(d.degree * amount / 100);
  return out;
}

const EmotionGroup* findEmotionGroup(const std::vector<EmotionGroup>& groups, const std::string& id) {
  for (const EmotionGroup& g : groups)
    if (g.id == id) return &g;
  return nullptr;
}

}  // namespace ink
