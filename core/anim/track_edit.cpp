#include "core/anim/track_edit.hpp"

#include <algorithm>

namespace ink {

namespace {

std::vector<Key>::iterator lowerBound(std::vector<Key>& keys, double frame) {
  return std::lower_bound(keys.begin(), keys.end(), frame,
                          [](const Key& k, double f) { return k.frame < f; });
}

}  // namespace

std::size_t keyIndexAt(const Track& track, double frame) {
  auto it = std::lower_bound(track.keys.begin(), track.keys.end(), frame,
                             [](const Key& k, double f) { return k.frame < f; });
  if (it != track.keys.end() && it->frame == frame) return std::size_t(it - track.keys.begin());
  return track.keys.size();
}

std::size_t setKey(Track& track, const Key& key) {
  auto it = lowerBound(track.keys, key.frame);
  if (it != track.keys.end() && it->frame == key.frame)
    *it = key;
  else
    it = track.keys.insert(it, key);
  return std::size_t(it - track.keys.begin());
}

bool removeKey(Track& track, double frame) {
  const std::size_t i = keyIndexAt(track, frame);
  if (i == track.keys.size()) return false;
  track.keys.erase(track.keys.begin() + std::ptrdiff_t(i));
  return true;
}

bool moveKey(Track& track, double from, double to) {
  const std::size_t i = keyIndexAt(track, from);
  if (i == track.keys.size()) return false;
  if (from == to) return true;
  if (keyIndexAt(track, to) != track.keys.size()) return false;
  Key k = track.keys[i];
  k.frame = to;
  track.keys.erase(track.keys.begin() + std::ptrdiff_t(i));
  setKey(track, k);
  return true;
}

std::vector<std::size_t> keysInRange(const Track& track, double first, double last) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < track.keys.size(); ++i)
    if (track.keys[i].frame >= first && track.keys[i].frame <= last) out.push_back(i);
  return out;
}

}  // namespace ink
