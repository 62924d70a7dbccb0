#include "core/gas/gas_particles.hpp"

#include <cmath>

#include "core/gas/gas_emission.hpp"
#include "core/gas/gas_physics.hpp"
#include "core/gas/gas_random.hpp"

namespace ink {
namespace {

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

GasPoint3 unit(GasPoint3 v) {
  const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (!(n > 0) || !std::isfinite(n)) return {};
  const double inverse = 1 / n;
  return {v.x * inverse, v.y * inverse, v.z * inverse};
}

}  // namespace

void particlesAt(const GasSpec& spec, const GasPath& path, double seconds, std::uint32_t componentCount,
                 std::uint32_t speedlineCount, std::uint32_t afterPhysicsCount, std::vector<GasParticle>& out,
                 std::uint64_t* alive) {
  thread_local std::vector<GasBirth> births;
  const std::uint64_t count = birthsAlive(spec, path, seconds, births);
  if (alive) *alive = count;
  out.resize(births.size());

  const std::uint64_t seed = spec.seed;
  const double turn = std::max(0.0, finiteOr(spec.orientationDeviation, 0));
  const double massDeviation = std::max(0.0, finiteOr(spec.massDeviation, 0));
  const double massInfluence = finiteOr(spec.massInfluence, 0);
  const double share = finiteOr(spec.speedlineShare, 0);
  const double afterSeconds = finiteOr(spec.physics.seconds, 0);
  const GasGround ground(spec.physics);

  for (std::size_t i = 0; i < births.size(); ++i) {
    const GasBirth& b = births[i];
    GasParticle& p = out[i];
    // Every field is written below but these two (a whole-struct reset is a rep stos: slow to start).
    p.phase = GasPhase::OnPath;
    p.afterPhysics = false;
    p.number = b.number;
    const GasDice dice(seed, b.number);
    const double u = dice.uniform(GasDraw::Across);
    const double depth = dice.signedUnit(GasDraw::Depth);
    // Mass pulls a particle off its trail: heavier ones drift down (+y), lighter ones up.
    const double mass = 1 + massDeviation * dice.signedUnit(GasDraw::Mass);
    const double drift = massInfluence * (mass - 1);  // px / s^2
    p.roll = turn * dice.signedUnit(GasDraw::Roll);
    p.yaw = turn * dice.signedUnit(GasDraw::Yaw);
    p.pitch = turn * dice.signedUnit(GasDraw::Pitch);
    p.speedline = speedlineCount > 0 && share > 0 && dice.uniform(GasDraw::Speedline) < share;
    p.component = dice.below(GasDraw::Component, p.speedline ? speedlineCount : componentCount);

    GasPoint3 velocity;
    if (b.seconds < b.pathSeconds) {
      const double t = b.seconds;
      const double s = path.distanceAfter(t, b.speedFactor);
      const GasPath::Station station = GasPath::stationOf(s);
      const GasPathPoint at = path.at(station, u, depth);
      p.position = {at.position.x, at.position.y + drift * t * t / 2, at.position.z};
      const double pace = path.pace(station, b.speedFactor);
      velocity = {at.direction.x * pace, at.direction.y * pace + drift * t, at.direction.z * pace};
      if (!(std::abs(velocity.x) + std::abs(velocity.y) + std::abs(velocity.z) > 0)) velocity = at.direction;
      p.age = std::isfinite(b.pathSeconds) && b.pathSeconds > 0 ? t / b.pathSeconds : 0.0;
    } else {
      // Physics takes over at the exit point with the exit velocity (the drift included).
      const double t = b.pathSeconds;
      const GasPath::Station last = GasPath::stationOf(1);
      const GasPathPoint end = path.at(last, u, depth);
      const double pace = path.pace(last, b.speedFactor);
      const GasPoint3 exit{end.position.x, end.position.y + drift * t * t / 2, end.position.z};
      const GasPoint3 v{end.direction.x * pace, end.direction.y * pace + drift * t, end.direction.z * pace};
      const GasFlight flight = ground.flight(exit, v, b.seconds - t);
      p.phase = GasPhase::Physics;
      p.position = flight.position;
      velocity = flight.velocity;
      p.age = afterSeconds > 0 ? std::min(1.0, (b.seconds - t) / afterSeconds) : 0.0;
      if (afterPhysicsCount > 0) {
        p.afterPhysics = true;
        p.speedline = false;
        p.component = dice.below(GasDraw::AfterPhysics, afterPhysicsCount);
      }
    }
    p.direction = unit(velocity);
  }
}

}  // namespace ink
