#pragma once
// Which particles of a phenomenon are alive at a moment, and since when (docs/gas.md,
// "Emission"), as closed-form rules of the spec and the time:
// - Rate: particle k is born at startSeconds + k / rate while that is <= stopSeconds (or
//   forever); it lives while its life lasts.
// - Count: N slots; slot i is first born at startSeconds + i * L / N (L: the life at speed
//   factor 1), so the N spread evenly over one life; when replaceFinished it is born again the
//   moment its life ends (its g-th life is particle number g * 2^17 + i), else once. A slot
//   keeps its speed over its lives (so its births stay closed form); every other random value
//   is drawn anew per life.
// A life is the travel time of the path at the particle's speed (+ physics.seconds when physics
// is on). At most kGasMaxParticles are kept alive: the newest (Rate) or the first slots (Count).
#include <cstdint>
#include <vector>

#include "core/gas/gas_path.hpp"
#include "core/gas/gas_spec.hpp"

namespace ink {

inline constexpr std::size_t kGasMaxParticles = 100'000;
/// Count: a life's number is life * 2^17 + slot (100,000 slots fit).
inline constexpr unsigned kGasSlotBits = 17;
/// Rate: at most this many births are looked at per moment (absurd rates and lives only).
inline constexpr std::uint64_t kGasBirthScan = 4'000'000;

struct GasBirth {
  std::uint64_t number = 0;  // the particle's emission number (its random values' counter)
  double seconds = 0;        // since it was born
  double speedFactor = 1;    // its speed as a share of the spec's, deviation included
  double pathSeconds = 0;    // its travel time of the path at that speed
};

/// The speed deviation of particle (or Count slot) `number`: max(0.05, 1 + dev * rand(-1..1)).
double gasSpeedFactor(const GasSpec& spec, std::uint64_t number);

/// The particles alive `seconds` into the timeline, in emission order (Rate: by birth; Count:
/// by slot), into `out`; returns how many are alive before the cut at kGasMaxParticles.
std::uint64_t birthsAlive(const GasSpec& spec, const GasPath& path, double seconds, std::vector<GasBirth>& out);

}  // namespace ink
