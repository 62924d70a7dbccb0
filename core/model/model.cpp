#include "core/model/model.hpp"

#include <algorithm>

namespace ink {

std::optional<std::size_t> Model::channelIndex(const std::string& channelId) const {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i].id == channelId) return i;
  return std::nullopt;
}

std::optional<std::size_t> Model::extremeIndex(const std::string& extremeId) const {
  for (std::size_t i = 0; i < extremes.size(); ++i)
    if (extremes[i].id == extremeId) return i;
  return std::nullopt;
}

const Part* Model::partOf(const std::string& curveId) const {
  for (const Part& p : parts)
    if (std::find(p.curveIds.begin(), p.curveIds.end(), curveId) != p.curveIds.end()) return &p;
  return nullptr;
}

std::vector<double> Model::defaultCoords() const {
  std::vector<double> c;
  c.reserve(channels.size());
  for (const Channel& ch : channels) c.push_back(ch.defaultValue);
  return c;
}

Model makeModel(std::string id, std::string name) {
  Model m;
  m.id = std::move(id);
  m.name = std::move(name);
  m.channels.push_back({"yaw", "Y rotation", ChannelKind::Yaw, 0, 360, 0, {}});
  m.channels.push_back({"pitch", "X rotation", ChannelKind::Pitch, -90, 90, 0, {}});
  return m;
}

}  // namespace ink
