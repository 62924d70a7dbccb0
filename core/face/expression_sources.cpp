#include "core/face/expression_sources.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/number_text.hpp"
#include "core/face/emotion_channels.hpp"
#include "core/model/channel_values.hpp"

namespace ink {

namespace {

bool wholeModel(const Model& m, const Extreme& e) {
  return e.partCoords.empty() && e.coords.size() == m.channels.size();
}

// Every emotion channel other than `except` at its neutral degree (on the file's grid).
bool othersNeutral(const Model& m, const Extreme& e, std::size_t except) {
  for (std::size_t i = 0; i < m.channels.size(); ++i)
    if (i != except && m.channels[i].emotion() && channelSteps(e.coords[i]) != channelSteps(kNeutralDegree)) return false;
  return true;
}

// The extreme's coords with channel `c` at its neutral degree.
std::vector<double> neutralOf(const Extreme& e, std::size_t c) {
  std::vector<double> coords = e.coords;
  coords[c] = kNeutralDegree;
  return coords;
}

// Whether two neutrals differ only in yaw and pitch (the model-wide custom channels agree).
bool sameCustomChannels(const Model& m, const Extreme& a, const Extreme& b) {
  for (std::size_t i = 0; i < m.channels.size(); ++i)
    if (m.channels[i].kind == ChannelKind::Custom && !m.channels[i].emotion() &&
        channelSteps(a.coords[i]) != channelSteps(b.coords[i]))
      return false;
  return true;
}

// How far from the front view (yaw 0, pitch 0) an extreme is, in degrees.
double offFront(const Model& m, const Extreme& e) {
  double d = 0;
  for (std::size_t i = 0; i < m.channels.size(); ++i) {
    if (m.channels[i].kind == ChannelKind::Yaw) {
      const double y = std::fmod(std::abs(e.coords[i]), 360.0);
      d += std::min(y, 360.0 - y);
    } else if (m.channels[i].kind == ChannelKind::Pitch) {
      d += std::abs(e.coords[i]);
    }
  }
  return d;
}

bool hasPart(const Model& m, const std::string& id) {
  return std::any_of(m.parts.begin(), m.parts.end(), [&](const Part& p) { return p.id == id; });
}

Result<EmotionSources> sourcesOf(const Model& m, std::size_t c) {
  const Channel& ch = m.channels[c];
  const std::string who = ch.name + ": ";
  if (std::none_of(ch.partIds.begin(), ch.partIds.end(), [&](const std::string& p) { return hasPart(m, p); }))
    return refuse(who + "none of its parts is in the model");
  std::vector<std::size_t> neutrals;  // whole-model extremes with every emotion channel neutral
  for (std::size_t i = 0; i < m.extremes.size(); ++i)
    if (wholeModel(m, m.extremes[i]) && othersNeutral(m, m.extremes[i], m.channels.size())) neutrals.push_back(i);

  // Drawn versions, gathered by the neutral at their viewpoint.
  struct Candidate {
    std::size_t neutral;
    std::vector<DrawnVersion> drawn;
  };
  std::vector<Candidate> candidates;
  bool anyDrawn = false;
  for (std::size_t i = 0; i < m.extremes.size(); ++i) {
    const Extreme& e = m.extremes[i];
    if (!wholeModel(m, e) || e.generated || !othersNeutral(m, e, c)) continue;
    const double degree = e.coords[c];
    if (!(channelSteps(degree) > channelSteps(kNeutralDegree))) continue;
    anyDrawn = true;
    const std::vector<double> at = neutralOf(e, c);
    for (std::size_t n : neutrals) {
      if (!sameChannelCoords(m.channels, m.extremes[n].coords, at)) continue;
      auto k = std::find_if(candidates.begin(), candidates.end(), [&](const Candidate& x) { return x.neutral == n; });
      if (k == candidates.end()) k = candidates.insert(candidates.end(), Candidate{n, {}});
      k->drawn.push_back({degree, i});
    }
  }
  if (!anyDrawn)
    return refuse(who + "no version is drawn yet: draw one (an extreme with " + ch.name +
                  " above 0 %, the other emotions at 0 %) before generating");
  if (candidates.empty())
    return refuse(who + "its drawn versions have no neutral drawing at their viewpoint (every emotion at 0 %)");
  const Candidate* best = &candidates[0];
  for (const Candidate& k : candidates)
    if (k.drawn.size() > best->drawn.size() ||
        (k.drawn.size() == best->drawn.size() && offFront(m, m.extremes[k.neutral]) < offFront(m, m.extremes[best->neutral])))
      best = &k;

  EmotionSources s{c, best->neutral, best->drawn, {}};
  std::sort(s.drawn.begin(), s.drawn.end(), [](const DrawnVersion& a, const DrawnVersion& b) { return a.degree < b.degree; });
  const Extreme& vp0 = m.extremes[s.neutral];
  for (std::size_t n : neutrals)
    if (n != s.neutral && sameCustomChannels(m, m.extremes[n], vp0)) s.hints.push_back(n);
  if (s.hints.empty())
    return refuse(who + "no hint at another viewpoint: copy the neutral at " + viewpointText(m, vp0) +
                  " to another Y or X rotation and redraw it there");
  return s;
}

}  // namespace

std::vector<Result<EmotionSources>> emotionSources(const Model& m) {
  std::vector<Result<EmotionSources>> out;
  for (std::size_t c = 0; c < m.channels.size(); ++c)
    if (m.channels[c].emotion()) out.push_back(sourcesOf(m, c));
  return out;
}

std::string viewpointText(const Model& m, const Extreme& e) {
  std::string yaw = "0", pitch = "0";
  for (std::size_t i = 0; i < m.channels.size() && i < e.coords.size(); ++i) {
    if (m.channels[i].kind == ChannelKind::Yaw) yaw = numberText(e.coords[i], 6);
    if (m.channels[i].kind == ChannelKind::Pitch) pitch = numberText(e.coords[i], 6);
  }
  return "Y " + yaw + "°, X " + pitch + "°";
}

}  // namespace ink
