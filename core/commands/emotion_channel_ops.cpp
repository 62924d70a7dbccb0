#include "core/commands/emotion_channel_ops.hpp"

#include <algorithm>

#include "core/commands/channel_ops.hpp"
#include "core/face/emotion_channels.hpp"

namespace ink {

namespace {

std::string partsProblem(const DocumentModel& m, const std::vector<std::string>& partIds) {
  if (partIds.empty()) return "an emotion channel needs at least one part";
  for (std::size_t i = 0; i < partIds.size(); ++i) {
    if (std::none_of(m.parts.begin(), m.parts.end(), [&](const Part& p) { return p.id == partIds[i]; }))
      return "no part " + partIds[i] + " in this model";
    if (std::find(partIds.begin(), partIds.begin() + std::ptrdiff_t(i), partIds[i]) != partIds.begin() + std::ptrdiff_t(i))
      return "part " + partIds[i] + " is listed twice";
  }
  return {};
}

}  // namespace

StepsPlan planAddEmotionChannel(const DocumentModel& m, std::string id, std::string name, std::vector<std::string> partIds) {
  if (std::string why = partsProblem(m, partIds); !why.empty()) return refuse(why);
  StepsPlan plan = planAddChannel(m, std::move(id), std::move(name), kNeutralDegree, kFullDegree, kNeutralDegree);
  if (!plan) return plan;
  for (ModelStep& s : plan.value())
    if (auto* h = std::get_if<step::SetHeader>(&s)) h->after.channels.back().partIds = std::move(partIds);
  return plan;
}

StepsPlan planSetEmotionParts(const DocumentModel& m, const std::string& channelId, std::vector<std::string> partIds) {
  auto i = m.channelIndex(channelId);
  if (!i) return refuse("no channel " + channelId);
  const Channel& c = m.channels[*i];
  if (c.kind != ChannelKind::Custom)
    return refuse("the " + c.name + " channel is built in: it cannot be an emotion channel");
  if (!c.emotion() && (c.min != kNeutralDegree || c.max != kFullDegree || c.defaultValue != kNeutralDegree))
    return refuse(c.name + " runs " + std::to_string(int(c.min)) + ".." + std::to_string(int(c.max)) +
                  ": an emotion channel runs 0..100 % from 0; add a new emotion channel instead");
  if (std::string why = partsProblem(m, partIds); !why.empty()) return refuse(why);
  ModelHeader before = headerOf(m), after = before;
  after.channels[*i].partIds = std::move(partIds);
  return ModelSteps{step::SetHeader{m.id, std::move(before), std::move(after)}};
}

}  // namespace ink
