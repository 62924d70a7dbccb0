#pragma once
// The timeline of a project: frame rate, length, and the tracks of keys.
#include <array>
#include <string>
#include <vector>

#include "core/anim/motion_path.hpp"
#include "core/anim/track.hpp"

namespace ink {

/// The frame rates a project can have, and its longest timeline: what the file holds, the
/// commands accept and refusals name (frameRateChoices(), kMaxFrameCount).
inline constexpr std::array<int, 4> kFrameRates{12, 24, 25, 30};
inline constexpr int kMaxFrameCount = 100'000;

inline bool isFrameRate(int fps) {
  for (int f : kFrameRates)
    if (f == fps) return true;
  return false;
}

/// "12, 24, 25 or 30".
inline std::string frameRateChoices() {
  std::string out;
  for (std::size_t i = 0; i < kFrameRates.size(); ++i) {
    if (i > 0) out += i + 1 == kFrameRates.size() ? " or " : ", ";
    out += std::to_string(kFrameRates[i]);
  }
  return out;
}

struct Timeline {
  int fps = 24;          // one of kFrameRates
  int frameCount = 48;   // frames 0 .. frameCount-1, 1 .. kMaxFrameCount
  std::vector<Track> tracks;
  /// Drawn arcs of motion, at most one per instance (format 7; core/anim/motion_path.hpp).
  std::vector<MotionPath> motionPaths;
  const Track* find(const TrackTarget& target) const;
  bool operator==(const Timeline&) const = default;
};

}  // namespace ink
