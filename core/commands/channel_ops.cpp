#include "core/commands/channel_ops.hpp"

#include <cmath>

#include "core/model/channel_values.hpp"

namespace ink {

StepsPlan planAddChannel(const DocumentModel& m, std::string id, std::string name, double min, double max,
                      double defaultValue) {
  if (name.empty()) return refuse("a channel needs a name");
  if (m.channelIndex(id)) return refuse("channel id already used: " + id);
  for (double v : {min, max, defaultValue})
    if (!std::isfinite(v) || std::abs(v) > kChannelLimit)
      return refuse(describe(ChannelRangeProblem::NotFinite, {}));
  // Snapped to the file's grid and checked by the reader's rule, so it saves and loads back.
  Channel ch{id, std::move(name), ChannelKind::Custom, snapChannelValue(min), snapChannelValue(max),
             snapChannelValue(defaultValue), {}};
  if (ChannelRangeProblem p = channelRangeProblem(ch); p != ChannelRangeProblem::None)
    return refuse(p == ChannelRangeProblem::DefaultOutside ? "channel default " + describe(p, ch)
                                                                   : "channel " + describe(p, ch));
  defaultValue = ch.defaultValue;
  ModelHeader before = headerOf(m), after = before;
  after.channels.push_back(std::move(ch));
  std::vector<ModelStep> steps{step::SetHeader{m.id, std::move(before), std::move(after)}};
  for (const Extreme& e : m.extremes) {
    std::vector<double> c = e.coords;
    c.push_back(defaultValue);
    steps.push_back(step::SetCoords{m.id, e.id, e.coords, std::move(c)});
    if (e.partCoords.empty()) continue;
    // An extreme drawn for parts holds each part at one value per channel too.
    std::vector<PartCoords> parts = e.partCoords;
    for (PartCoords& pc : parts) pc.coords.push_back(defaultValue);
    steps.push_back(step::SetPartCoords{m.id, e.id, e.partCoords, std::move(parts)});
  }
  return std::move(steps);
}

StepsPlan planRenameChannel(const DocumentModel& m, const std::string& channelId, std::string name) {
  auto i = m.channelIndex(channelId);
  if (!i) return refuse("no channel " + channelId);
  if (name.empty()) return refuse("a channel needs a name");
  ModelHeader before = headerOf(m), after = before;
  after.channels[*i].name = std::move(name);
  return ModelSteps{step::SetHeader{m.id, std::move(before), std::move(after)}};
}

StepsPlan planRemoveChannel(const DocumentModel& m, const std::string& channelId) {
  auto i = m.channelIndex(channelId);
  if (!i) return refuse("no channel " + channelId);
  if (m.channels[*i].kind != ChannelKind::Custom)
    return refuse("the " + m.channels[*i].name + " channel is built in and can't be removed");
  for (const Extreme& e : m.extremes)
    if (*i < e.coords.size() && e.coords[*i] != m.extremes.front().coords[*i])
      return refuse("extremes differ along " + m.channels[*i].name +
                            ": move them to one value before removing the channel");
  ModelHeader before = headerOf(m), after = before;
  after.channels.erase(after.channels.begin() + std::ptrdiff_t(*i));
  // An emotion group keeps its other channels (it then keys those alone).
  for (EmotionGroup& g : after.emotionGroups)
    std::erase_if(g.members, [&](const EmotionDegree& d) { return d.channelId == channelId; });
  std::vector<ModelStep> steps{step::SetHeader{m.id, std::move(before), std::move(after)}};
  for (const Extreme& e : m.extremes) {
    std::vector<double> c = e.coords;
    if (*i < c.size()) c.erase(c.begin() + std::ptrdiff_t(*i));
    steps.push_back(step::SetCoords{m.id, e.id, e.coords, std::move(c)});
    if (e.partCoords.empty()) continue;
    std::vector<PartCoords> parts = e.partCoords;
    for (PartCoords& pc : parts)
      if (*i < pc.coords.size()) pc.coords.erase(pc.coords.begin() + std::ptrdiff_t(*i));
    steps.push_back(step::SetPartCoords{m.id, e.id, e.partCoords, std::move(parts)});
  }
  return std::move(steps);
}

}  // namespace ink
