#include "core/anim/timeline.hpp"

namespace ink {

const Track* Timeline::find(const TrackTarget& target) const {
  for (const Track& t : tracks)
    if (t.target == target) return &t;
  return nullptr;
}

}  // namespace ink
