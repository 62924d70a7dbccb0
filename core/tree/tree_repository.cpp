#include "core/tree/tree_repository.hpp"

#include <algorithm>

namespace ink {

void TreeElement::coordsAt(const ViewAngles& angles, std::vector<double>& out) const {
  out.assign(rest.begin(), rest.end());
  if (yaw >= 0) out[std::size_t(yaw)] = wrapDegrees360(angles.yaw);
  if (pitch >= 0) out[std::size_t(pitch)] = std::clamp(angles.pitch, pitchMin, pitchMax);
}

TreeElement treeElement(const Model& model, const InbetweenCache& cache, bool branch) {
  TreeElement e;
  e.cache = &cache;
  e.rest = model.defaultCoords();
  e.rest.resize(model.channels.size());
  for (std::size_t c = 0; c < model.channels.size(); ++c) {
    const Channel& ch = model.channels[c];
    if (ch.kind == ChannelKind::Yaw && e.yaw < 0) e.yaw = int(c);
    if (ch.kind == ChannelKind::Pitch && e.pitch < 0) {
      e.pitch = int(c);
      e.pitchMin = std::min(ch.min, ch.max);
      e.pitchMax = std::max(ch.min, ch.max);
    }
  }
  if (branch) {
    std::vector<Stroke> front;
    cache.evaluate(e.rest, front);
    e.anatomy = readBranchAnatomy(front);
    if (e.anatomy.hasSides() && !e.anatomy.body.empty()) {
      const std::size_t c = cache.curveIndex(e.anatomy.body);
      if (c < cache.curveCount()) e.body = c;
    }
  }
  return e;
}

}  // namespace ink
