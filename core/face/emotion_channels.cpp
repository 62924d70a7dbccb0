#include "core/face/emotion_channels.hpp"

#include <algorithm>

namespace ink {

namespace {

bool lists(const Channel& c, const std::string& partId) {
  return std::find(c.partIds.begin(), c.partIds.end(), partId) != c.partIds.end();
}

}  // namespace

std::vector<std::size_t> emotionChannelsOf(const Model& model, const std::string& partId) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < model.channels.size(); ++i)
    if (model.channels[i].emotion() && lists(model.channels[i], partId)) out.push_back(i);
  return out;
}

std::vector<std::string> partsWithEmotions(const Model& model) {
  std::vector<std::string> out;
  for (const Part& p : model.parts)
    for (const Channel& c : model.channels)
      if (c.emotion() && lists(c, p.id)) {
        out.push_back(p.id);
        break;
      }
  return out;
}

bool extremeShowsPart(const Model& model, const Extreme& e, const std::string& partId) {
  for (std::size_t i = 0; i < model.channels.size(); ++i) {
    const Channel& c = model.channels[i];
    if (!c.emotion() || (!partId.empty() && lists(c, partId))) continue;
    const double v = i < e.coords.size() ? e.coords[i] : c.defaultValue;
    if (v != kNeutralDegree) return false;
  }
  return true;
}

}  // namespace ink
