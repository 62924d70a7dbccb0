#include "core/anim/track.hpp"

#include <algorithm>

#include "core/anim/key_interpolation.hpp"

namespace ink {

double Track::valueAt(double frame) const {
  if (keys.empty()) return 0;
  if (frame <= keys.front().frame) return keys.front().value;
  if (frame >= keys.back().frame) return keys.back().value;
  // First key after `frame`; the segment starts one before it.
  auto after = std::upper_bound(keys.begin(), keys.end(), frame,
                                [](double f, const Key& k) { return f < k.frame; });
  return interpolateSegment(keys, std::size_t(after - keys.begin()) - 1, frame);
}

}  // namespace ink
