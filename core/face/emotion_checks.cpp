#include "core/face/emotion_checks.hpp"

#include <unordered_map>

#include "core/base/number_text.hpp"
#include "core/face/emotion_channels.hpp"

namespace ink {

namespace {

std::string quoted(const std::string& id) { return "\"" + id + "\""; }
std::string named(const std::string& name, const std::string& id) { return "'" + (name.empty() ? id : name) + "'"; }

bool hasPart(const Model& m, const std::string& id) {
  for (const Part& p : m.parts)
    if (p.id == id) return true;
  return false;
}


std::optional<EmotionProblem> channelProblem(const Model& m, std::size_t i) {
  const Channel& c = m.channels[i];
  if (!c.emotion()) return std::nullopt;
  EmotionProblem p{"channels", i, "parts", {}, nullptr, {}, "Emotion channel " + named(c.name, c.id)};
  if (c.kind != ChannelKind::Custom) {
    p.message = "the yaw and pitch channels cannot be emotion channels (of parts)";
    return p;
  }
  if (c.min != kNeutralDegree || c.max != kFullDegree) {
    p.field = c.min != kNeutralDegree ? "min" : "max";
    p.message = "an emotion channel runs 0..100 (%), got " + numberText(c.min) + ".." + numberText(c.max);
    return p;
  }
  if (c.defaultValue != kNeutralDegree) {
    p.field = "default";
    p.message = "an emotion channel is neutral at 0 (its default), got " + numberText(c.defaultValue);
    return p;
  }
  std::unordered_map<std::string, std::size_t> listed;
  for (std::size_t k = 0; k < c.partIds.size(); ++k) {
    const std::string& id = c.partIds[k];
    p.item = k;
    if (!hasPart(m, id)) {
      p.message = "no part " + quoted(id) + " in this model";
      return p;
    }
    if (auto [it, fresh] = listed.emplace(id, k); !fresh) {
      p.message = "part " + quoted(id) + " is listed twice (also parts[" + std::to_string(it->second) + "])";
      return p;
    }
  }
  return std::nullopt;
}

/// Why `id` cannot be named as an emotion channel, or empty.
std::string notAnEmotionChannel(const Model& m, const std::string& id) {
  std::optional<std::size_t> c = m.channelIndex(id);
  if (!c) return "no channel " + quoted(id) + " in this model";
  if (!m.channels[*c].emotion()) return "channel " + quoted(id) + " is not an emotion channel (it lists no parts)";
  return {};
}

std::optional<EmotionProblem> groupProblem(const Model& m, const std::vector<EmotionGroup>& groups, std::size_t g,
                                           std::unordered_map<std::string, std::size_t>& ids) {
  const EmotionGroup& group = groups[g];
  EmotionProblem p{"emotionGroups", g, "id", {}, nullptr, {}, "Emotion group " + named(group.name, group.id)};
  if (group.id.empty()) {
    p.message = "an emotion group needs an id";
    return p;
  }
  if (auto [it, fresh] = ids.emplace(group.id, g); !fresh) {
    p.message = "duplicate id " + quoted(group.id) + " (also emotionGroups[" + std::to_string(it->second) + "].id)";
    return p;
  }
  p.field = "members";
  std::unordered_map<std::string, std::size_t> members;
  for (std::size_t k = 0; k < group.members.size(); ++k) {
    const EmotionDegree& d = group.members[k];
    p.item = k;
    p.itemField = "channel";
    if (std::string why = notAnEmotionChannel(m, d.channelId); !why.empty()) {
      p.message = why;
      return p;
    }
    if (auto [it, fresh] = members.emplace(d.channelId, k); !fresh) {
      p.message = "channel " + quoted(d.channelId) + " is in the group twice (also members[" +
                  std::to_string(it->second) + "])";
      return p;
    }
    p.itemField = "degree";
    if (!(d.degree >= kNeutralDegree && d.degree <= kFullDegree)) {
      p.message = "a degree runs 0..100 (%), got " + numberText(d.degree);
      return p;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<EmotionProblem> emotionProblem(const Model& model, const std::vector<EmotionGroup>& groups) {
  for (std::size_t i = 0; i < model.channels.size(); ++i)
    if (auto p = channelProblem(model, i)) return p;
  std::unordered_map<std::string, std::size_t> ids;
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (auto p = groupProblem(model, groups, g, ids)) return p;
  for (std::size_t k = 0; k < model.extremes.size(); ++k) {
    const Extreme& e = model.extremes[k];
    if (!e.generated) continue;
    if (std::string why = notAnEmotionChannel(model, e.generated->channelId); !why.empty())
      return EmotionProblem{"extremes", k, "generated", {}, "channel", why, "Extreme " + e.id};
  }
  return std::nullopt;
}

}  // namespace ink
