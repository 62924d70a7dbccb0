#pragma once
// The phenomena's random values, counter-based: value `index` of particle `number` of a
// phenomenon seeded `seed` is a hash of the three (SplitMix64's finaliser, Steele, Lea and
// Flood, OOPSLA 2014), never a generator's state carried from one particle to the next. So a
// particle's values depend only on who it is, not on which frame is asked or which particles
// came before it: scrubbing gives what playing gives, and a path edit does not reshuffle them.
#include <cstdint>

namespace ink {

/// Which of a particle's random values is drawn (stable numbers: changing one reshuffles
/// every saved project's particles).
enum class GasDraw : std::uint64_t {
  Across = 0,      // fraction between boundary A and B
  Depth = 1,       // offset off the drawing plane
  Speed = 2,       // speed deviation
  Roll = 3,        // orientation deviation in the picture plane
  Yaw = 4,         // of the view the component is seen from
  Pitch = 5,
  Mass = 6,
  Component = 7,
  Speedline = 8,   // whether it is a speedline
  AfterPhysics = 9 // the component it swaps to when physics takes over
};

inline std::uint64_t gasMix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// The random values of one particle: its hash of seed and number taken once, each value one
/// more mix (what gasBits gives, for a frame of many particles).
class GasDice {
 public:
  GasDice(std::uint64_t seed, std::uint64_t number) : base_(gasMix(gasMix(seed) ^ number)) {}
  std::uint64_t bits(GasDraw draw) const { return gasMix(base_ ^ static_cast<std::uint64_t>(draw)); }
  /// Uniform in [0, 1): the top 53 bits as a fraction.
  double uniform(GasDraw draw) const { return double(bits(draw) >> 11) * 0x1.0p-53; }
  /// Uniform in [-1, 1).
  double signedUnit(GasDraw draw) const { return 2 * uniform(draw) - 1; }
  /// Uniform integer in [0, n) for n > 0; 0 for n == 0.
  std::uint32_t below(GasDraw draw, std::uint32_t n) const {
    return std::uint32_t(((bits(draw) >> 32) * std::uint64_t(n)) >> 32);
  }

 private:
  std::uint64_t base_;
};

/// 64 random bits of value `draw` of particle `number`.
inline std::uint64_t gasBits(std::uint64_t seed, std::uint64_t number, GasDraw draw) {
  return GasDice(seed, number).bits(draw);
}

/// Uniform in [0, 1): the top 53 bits as a fraction.
inline double gasUniform(std::uint64_t seed, std::uint64_t number, GasDraw draw) {
  return GasDice(seed, number).uniform(draw);
}

/// Uniform in [-1, 1).
inline double gasSigned(std::uint64_t seed, std::uint64_t number, GasDraw draw) {
  return 2 * gasUniform(seed, number, draw) - 1;
}

/// Uniform integer in [0, n) for n > 0; 0 for n == 0.
inline std::uint32_t gasBelow(std::uint64_t seed, std::uint64_t number, GasDraw draw, std::uint32_t n) {
  return GasDice(seed, number).below(draw, n);
}

}  // namespace ink
