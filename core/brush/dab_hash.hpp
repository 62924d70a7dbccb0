#pragma once
// Stable per-dab randomness: a dab's jitter and tip angle come from (stroke seed, dab index)
// only, so a dab keeps them however the curve moves and whatever happens to its neighbours.
#include <cstdint>
#include <string_view>

namespace ink::dab {

/// A well-mixed 32-bit value of (seed, index, stream) (the 32-bit finaliser of MurmurHash3,
/// applied to a combination of the three).
inline std::uint32_t hash(std::uint32_t seed, std::uint32_t index, std::uint32_t stream) {
  std::uint32_t h = seed ^ (index * 0x9E3779B9u) ^ (stream * 0x85EBCA77u);
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h;
}

/// The hash as a float in [0, 1).
inline float unit(std::uint32_t seed, std::uint32_t index, std::uint32_t stream) {
  return float(hash(seed, index, stream) >> 8) * (1.0f / 16777216.0f);
}

/// A brush stroke's seed from its id (FNV-1a): stable for the stroke's life, different for
/// neighbours, so strokes drawn side by side do not jitter in step.
inline std::uint32_t seedOf(std::string_view id) {
  std::uint32_t h = 2166136261u;
  for (char c : id) h = (h ^ std::uint8_t(c)) * 16777619u;
  return h;
}

}  // namespace ink::dab
