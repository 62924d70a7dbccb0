#include "core/model/ops/channel_ops.hpp"

#include <cmath>

namespace ink {

OpPlan planAddChannel(const Model& m, std::string id, std::string name, double min, double max,
                      double defaultValue) {
  if (name.empty()) return OpPlan::refuse("a channel needs a name");
  if (!std::isfinite(min) || !std::isfinite(max) || !(min < max))
    return OpPlan::refuse("channel range must be finite with min < max");
  if (!std::isfinite(defaultValue) || defaultValue < min || defaultValue > max)
    return OpPlan::refuse("channel default must lie in its range");
  if (m.channelIndex(id)) return OpPlan::refuse("channel id already used: " + id);
  ModelHeader before = headerOf(m), after = before;
  after.channels.push_back({id, std::move(name), ChannelKind::Custom, min, max, defaultValue});
  std::vector<ModelStep> steps{step::SetHeader{m.id, std::move(before), std::move(after)}};
  for (const Extreme& e : m.extremes) {
    std::vector<double> c = e.coords;
    c.push_back(defaultValue);
    steps.push_back(step::SetCoords{m.id, e.id, e.coords, std::move(c)});
  }
  return OpPlan::done(std::move(steps), std::move(id));
}

OpPlan planRenameChannel(const Model& m, const std::string& channelId, std::string name) {
  auto i = m.channelIndex(channelId);
  if (!i) return OpPlan::refuse("no channel " + channelId);
  if (name.empty()) return OpPlan::refuse("a channel needs a name");
  ModelHeader before = headerOf(m), after = before;
  after.channels[*i].name = std::move(name);
  return OpPlan::done({step::SetHeader{m.id, std::move(before), std::move(after)}});
}

OpPlan planRemoveChannel(const Model& m, const std::string& channelId) {
  auto i = m.channelIndex(channelId);
  if (!i) return OpPlan::refuse("no channel " + channelId);
  if (m.channels[*i].kind != ChannelKind::Custom)
    return OpPlan::refuse("the " + m.channels[*i].name + " channel is built in and can't be removed");
  for (const Extreme& e : m.extremes)
    if (*i < e.coords.size() && e.coords[*i] != m.extremes.front().coords[*i])
      return OpPlan::refuse("extremes differ along " + m.channels[*i].name +
                            ": move them to one value before removing the channel");
  ModelHeader before = headerOf(m), after = before;
  after.channels.erase(after.channels.begin() + std::ptrdiff_t(*i));
  std::vector<ModelStep> steps{step::SetHeader{m.id, std::move(before), std::move(after)}};
  for (const Extreme& e : m.extremes) {
    std::vector<double> c = e.coords;
    if (*i < c.size()) c.erase(c.begin() + std::ptrdiff_t(*i));
    steps.push_back(step::SetCoords{m.id, e.id, e.coords, std::move(c)});
  }
  return OpPlan::done(std::move(steps));
}

}  // namespace ink
