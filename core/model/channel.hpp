#pragma once
// A channel of a 2.5D model: one axis of the space its extreme frames are placed in.
#include <string>
#include <vector>

namespace ink {

enum class ChannelKind {
  Yaw,     // Y-rotation, degrees, periodic over 360 (0 = front view, 90 = seen from its right)
  Pitch,   // X-rotation, degrees, -90..90 (positive = seen from above)
  Custom,  // anything else: an emotion, a mouth shape, ... in its own range
};

struct Channel {
  std::string id;    // stable ("yaw" and "pitch" for the two built-in channels)
  std::string name;  // shown to the animator ("Y rotation", "smile")
  ChannelKind kind = ChannelKind::Custom;
  double min = 0, max = 1;  // range; yaw is 0..360 and wraps
  double defaultValue = 0;
  /// Not empty: a facial emotion channel (dissertation 6.3.1, core/face) of these parts only; it
  /// runs 0..100 % from its neutral default 0, and the listed parts are blended over it while
  /// every other curve ignores it. Empty: a channel of the whole model.
  std::vector<std::string> partIds;
  bool emotion() const { return !partIds.empty(); }
  bool periodic() const { return kind == ChannelKind::Yaw; }
  bool operator==(const Channel&) const = default;
};

}  // namespace ink
