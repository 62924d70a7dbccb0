#include "core/studio/channel_sliders.hpp"

#include <cmath>

namespace ink {

double onSlider(const Channel& channel, double value) {
  if (channel.periodic()) return std::fmod(std::fmod(value, 360.0) + 360.0, 360.0);
  return std::fmin(channel.max, std::fmax(channel.min, value));
}

const std::vector<double>& ChannelSliders::valuesOf(const Model& model) {
  std::vector<double>& v = values_[model.id];
  // A channel added or removed since: start again from the defaults.
  if (v.size() != model.channels.size()) v = model.defaultCoords();
  return v;
}

std::vector<double> ChannelSliders::peek(const Model& model) const {
  auto it = values_.find(model.id);
  if (it == values_.end() || it->second.size() != model.channels.size()) return model.defaultCoords();
  return it->second;
}

Result<double> ChannelSliders::set(const Model& model, const std::string& channelId, double value) {
  if (!std::isfinite(value)) return refuse("a channel's value must be a number");
  auto i = model.channelIndex(channelId);
  if (!i) return refuse("the model " + model.name + " has no channel " + channelId);
  valuesOf(model);
  const double v = onSlider(model.channels[*i], value);
  values_[model.id][*i] = v;
  return v;
}

void ChannelSliders::moveTo(const Model& model, const std::vector<double>& coords) {
  if (coords.size() == model.channels.size()) values_[model.id] = coords;
}

}  // namespace ink
