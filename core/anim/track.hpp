#pragma once
// A track animates one property of one object over time with keys.
#include <string>
#include <vector>

#include "core/anim/key.hpp"

namespace ink {

/// What a track animates. `object` is an instance id or "camera"; `property` is one of
/// "position.x", "position.y", "position.z" (scene px), "yaw", "pitch", "roll" (degrees),
/// "zoom" (camera only), "channel:<channelId>" (a custom channel of an instance's model), or
/// "group:<groupId>" (degrees: a group of its model's hierarchy turned about its anchor).
struct TrackTarget {
  std::string object;
  std::string property;
  bool operator==(const TrackTarget&) const = default;
};

struct Track {
  TrackTarget target;
  std::vector<Key> keys;  // sorted by frame, no two at the same frame
  /// Value at `frame` (before the first key: its value; after the last: the last value). An
  /// empty track returns 0: callers ask animates() first.
  double valueAt(double frame) const;
  /// Whether the track has any key (and so overrides the scene's value).
  bool animates() const { return !keys.empty(); }
  bool operator==(const Track&) const = default;
};

}  // namespace ink
