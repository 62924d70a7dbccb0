#pragma once
// Editing the keys of a track while keeping them sorted by frame, one key per frame.
#include <cstddef>
#include <vector>

#include "core/anim/track.hpp"

namespace ink {

/// Inserts `key` at its frame, or replaces the key already there. Returns its index.
std::size_t setKey(Track& track, const Key& key);

/// Removes the key at `frame` (exactly); false if there is none.
bool removeKey(Track& track, double frame);

/// Retimes the key at `from` to `to`, keeping the keys sorted. False (and nothing changes) if
/// there is no key at `from`, or another key already sits at `to`.
bool moveKey(Track& track, double from, double to);

/// Indices of the keys with first <= frame <= last, in frame order.
std::vector<std::size_t> keysInRange(const Track& track, double first, double last);

/// Index of the key at exactly `frame`, or keys.size() if none.
std::size_t keyIndexAt(const Track& track, double frame);

}  // namespace ink
