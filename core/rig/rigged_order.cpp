// The drawing order of a rigged model's views: by depth with hysteresis (from the previous
// frame's order, else from the drawn one), then the animator's overrides in their order (a later one wins over an earlier one).
#include <algorithm>

#include "core/rig/rigged_parts.hpp"
#include "core/rig/depth_order.hpp"

namespace ink {

namespace {

bool inRange(const ResolvedOverride& o, const RiggedParts& parts, double frame) {
  if (o.channel == kNoBone) return o.from <= frame && frame <= o.to;
  const double v = o.channel < parts.coords.size() ? parts.coords[o.channel] : 0;
  if (o.periodic && o.from > o.to) return v >= o.from || v <= o.to;  // wraps through 360
  return o.from <= v && v <= o.to;
}

}  // namespace

std::size_t nearestWholeExtreme(const RiggedParts& parts) {
  if (parts.extremeOrder.empty()) return kNoBone;
  return parts.whole.blend(parts.coords).nearest;
}

bool inFrontInRange(const RiggedParts& parts, double frame) {
  for (const ResolvedOverride& o : parts.overrides)
    if (o.kind == OrderOverrideKind::InFront && o.front != kNoBone && o.back != kNoBone && inRange(o, parts, frame))
      return true;
  return false;
}

void orderViews(RiggedParts& parts, double frame, const std::vector<std::size_t>& previous,
                std::vector<std::size_t>& automatic) {
  parts.depths.resize(parts.views.size());
  for (std::size_t v = 0; v < parts.views.size(); ++v) parts.depths[v] = parts.views[v].depth;
  std::size_t nearest = kNoBone;
  bool looked = false;
  // Without a previous order (first frame, after a jump) the hysteresis starts from the order
  // the animator drew (the nearest whole extreme's), not from the part list: a flat rig keeps
  // its drawn order, and a frame jumped to looks as it does in playback.
  const std::vector<std::size_t>* from = &previous;
  if (previous.size() != parts.views.size()) {
    nearest = nearestWholeExtreme(parts), looked = true;
    if (nearest != kNoBone) from = &parts.extremeOrder[nearest];
  }
  orderByDepth(parts.depths, *from, kDepthHysteresis, automatic);
  parts.drawn = automatic;
  for (const ResolvedOverride& o : parts.overrides) {
    if (o.kind == OrderOverrideKind::ExtremeOrder) {
      if (!looked) nearest = nearestWholeExtreme(parts), looked = true;
      if (o.extreme != kNoBone && o.extreme == nearest) parts.drawn = parts.extremeOrder[nearest];
    } else if (o.front != kNoBone && o.back != kNoBone && inRange(o, parts, frame)) {
      putInFront(parts.drawn, o.front, o.back);
    }
  }
}

}  // namespace ink
