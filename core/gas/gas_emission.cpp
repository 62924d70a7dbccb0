#include "core/gas/gas_emission.hpp"

#include <algorithm>
#include <cmath>

#include "core/gas/acceleration_curve.hpp"
#include "core/gas/gas_random.hpp"

namespace ink {
namespace {

// gasSpeedFactor, inline for the births' loops (a call per particle otherwise).
inline double speedFactorOf(const GasSpec& spec, std::uint64_t number) {
  const double dev = std::isfinite(spec.speedDeviation) ? std::max(0.0, spec.speedDeviation) : 0.0;
  return std::max(kGasSlowest, 1 + dev * gasSigned(spec.seed, number, GasDraw::Speed));
}

double physicsSeconds(const GasSpec& spec) {
  const double s = spec.physics.seconds;
  return spec.physics.enabled && std::isfinite(s) && s > 0 ? s : 0.0;
}

double lifeOf(const GasSpec& spec, const GasPath& path, double speedFactor, double& pathSeconds) {
  pathSeconds = path.travelSeconds(speedFactor);
  return pathSeconds + physicsSeconds(spec);
}

/// Births up to the stop: seconds after the start of the last moment a particle may be born
/// (< 0: none yet or none ever).
double lastBirth(const GasSpec& spec, double start, double sinceStart) {
  const double stop = spec.stopSeconds;
  if (std::isfinite(stop) && stop >= 0) return std::min(sinceStart, stop - start);
  return sinceStart;
}

std::uint64_t byRate(const GasSpec& spec, const GasPath& path, double start, double since, std::vector<GasBirth>& out) {
  const double rate = spec.rate;
  if (!std::isfinite(rate) || !(rate > 0)) return 0;
  const double last = lastBirth(spec, start, since);
  if (!(last >= 0)) return 0;
  const double dev = std::isfinite(spec.speedDeviation) ? std::max(0.0, spec.speedDeviation) : 0.0;
  double unused;
  const double longest = lifeOf(spec, path, std::max(kGasSlowest, 1 - dev), unused);
  const double hi = std::floor(last * rate);
  const double lo = std::isfinite(longest) ? std::max(0.0, std::ceil((since - longest) * rate)) : 0.0;
  if (!(hi >= lo) || hi > 0x1.0p52) return 0;
  std::uint64_t alive = 0, looked = 0;
  // Newest first, so the cut keeps the newest; then back to emission order.
  for (double k = hi; k >= lo && looked < kGasBirthScan; k -= 1, ++looked) {
    GasBirth b;
    b.number = std::uint64_t(k);
    b.seconds = since - k / rate;
    b.speedFactor = speedFactorOf(spec, b.number);
    if (!(b.seconds < lifeOf(spec, path, b.speedFactor, b.pathSeconds))) continue;
    ++alive;
    if (out.size() < kGasMaxParticles) out.push_back(b);
  }
  std::reverse(out.begin(), out.end());
  return alive;
}

std::uint64_t byCount(const GasSpec& spec, const GasPath& path, double start, double since, std::vector<GasBirth>& out) {
  if (spec.count <= 0) return 0;
  const std::uint64_t slots = std::uint64_t(spec.count);
  const std::uint64_t kept = std::min<std::uint64_t>(slots, kGasMaxParticles);
  double unused;
  const double L = lifeOf(spec, path, 1.0, unused);
  const double spread = std::isfinite(L) ? L : 0.0;  // speed 0: every slot born at the start
  const double last = lastBirth(spec, start, since);
  std::uint64_t alive = 0;
  for (std::uint64_t i = 0; i < kept; ++i) {
    const double first = double(i) * spread / double(slots);
    if (since < first || first > last) continue;
    GasBirth b;
    b.speedFactor = speedFactorOf(spec, i);
    const double life = lifeOf(spec, path, b.speedFactor, b.pathSeconds);
    double g = 0;
    if (spec.replaceFinished && std::isfinite(life) && life > 0) g = std::floor((since - first) / life);
    if (g > 0x1.0p46) continue;
    const double born = g > 0 ? first + g * life : first;  // (0 * an endless life is not 0)
    if (born > last) {
      // Not born again after the stop: the previous life ended when this one would begin.
      continue;
    }
    b.seconds = since - born;
    if (!(b.seconds < life)) continue;
    b.number = (std::uint64_t(g) << kGasSlotBits) | i;
    ++alive;
    out.push_back(b);
  }
  return alive;
}

}  // namespace

double gasSpeedFactor(const GasSpec& spec, std::uint64_t number) { return speedFactorOf(spec, number); }

std::uint64_t birthsAlive(const GasSpec& spec, const GasPath& path, double seconds, std::vector<GasBirth>& out) {
  out.clear();
  const double start = std::isfinite(spec.startSeconds) ? spec.startSeconds : 0.0;
  const double since = seconds - start;
  if (!std::isfinite(since) || since < 0) return 0;
  return spec.emission == GasEmission::Count ? byCount(spec, path, start, since, out)
                                              : byRate(spec, path, start, since, out);
}

}  // namespace ink
