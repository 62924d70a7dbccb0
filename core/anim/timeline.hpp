#pragma once
// The timeline of a project: frame rate, length, and the tracks of keys.
#include <vector>

#include "core/anim/track.hpp"

namespace ink {

struct Timeline {
  int fps = 24;          // 12, 24, 25 or 30
  int frameCount = 48;   // frames 0 .. frameCount-1
  std::vector<Track> tracks;
  const Track* find(const TrackTarget& target) const;
  bool operator==(const Timeline&) const = default;
};

}  // namespace ink
