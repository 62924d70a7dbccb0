#pragma once
// The trees' own random numbers: SplitMix64 (Steele, Lea and Flood, "Fast splittable
// pseudorandom number generators", OOPSLA 2014), written here so the same seed gives the same
// tree on every compiler and in wasm. The standard library's distributions are not used: their
// algorithms differ between library implementations.
#include <cstdint>

namespace ink {

class TreeRandom {
 public:
  explicit TreeRandom(std::uint64_t seed = 0) : state_(seed) {}

  /// The next 64 random bits.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1): the top 53 bits as a fraction.
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n) for n > 0 (the multiply-shift reduction, bias below 2^-32 for n < 2^32).
  std::uint32_t below(std::uint32_t n) { return std::uint32_t(((next() >> 32) * std::uint64_t(n)) >> 32); }

 private:
  std::uint64_t state_;
};

/// A generator for item `index` of a seeded set (a branch of a tree): its numbers depend only on
/// the seed and the index, not on how many items come before it.
inline TreeRandom randomAt(std::uint64_t seed, std::uint64_t index) {
  TreeRandom mix(seed ^ (index * 0xD1B54A32D192ED03ull));
  return TreeRandom(mix.next());
}

}  // namespace ink
