// A spec the checks would refuse (not a number, infinite, absurd) can still reach the core
// from a caller that skips them: it gives no particles or finite ones, never a crash, a hang
// or a NaN in the picture.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/gas/gas_emission.hpp"
#include "core/gas/gas_particles.hpp"
#include "native_tests/gas/gas_path_fixtures.hpp"

namespace ink {
namespace {

bool allFinite(const std::vector<GasParticle>& out) {
  for (const GasParticle& p : out)
    for (double v : {p.position.x, p.position.y, p.position.z, p.direction.x, p.direction.y, p.direction.z, p.age,
                     p.roll, p.yaw, p.pitch})
      if (!std::isfinite(v)) return false;
  return true;
}

TEST(GasHostileSpec, every_number_not_a_number_or_infinite_gives_finite_particles_or_none) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (double bad : {nan, inf, -inf, 1e300, -1e300}) {
    GasSpec spec;
    spec.isGas = true;
    spec.physics.enabled = true;
    spec.speedlineShare = 0.5;
    for (int field = 0; field < 16; ++field) {
      GasSpec s = spec;
      double* target[] = {&s.rate, &s.startSeconds, &s.stopSeconds, &s.speed, &s.accelerationHeight, &s.depthScale,
                          &s.speedDeviation, &s.orientationDeviation, &s.massDeviation, &s.massInfluence,
                          &s.speedlineShare, &s.physics.gravity, &s.physics.groundY, &s.physics.bounce,
                          &s.physics.friction, &s.physics.seconds};
      *target[field] = bad;
      const Stroke ramp = gas_test::strokeThrough({{0, 0}, {100, -60}});
      auto path = GasPath::make(gas_test::Plume().a, gas_test::Plume().b, &ramp, s);
      ASSERT_TRUE(path) << "the path does not depend on the emission's numbers";
      std::vector<GasParticle> out;
      std::uint64_t alive = 0;
      for (double t : {0.0, 1.0, 2.2, 40.0}) {
        particlesAt(s, path.value(), t, 2, 1, 1, out, &alive);
        EXPECT_LE(out.size(), kGasMaxParticles);
        EXPECT_GE(alive, out.size());
        EXPECT_TRUE(allFinite(out)) << "field " << field << " = " << bad << " at " << t;
      }
    }
  }
}

TEST(GasHostileSpec, absurd_counts_and_a_nan_time_give_none_or_the_bound) {
  GasSpec spec = gas_test::steadySpec();
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasParticle> out;
  spec.emission = GasEmission::Count;
  spec.count = std::numeric_limits<int>::max();
  particlesAt(spec, path, 3, 1, 0, 0, out);
  EXPECT_EQ(out.size(), kGasMaxParticles);
  particlesAt(spec, path, std::nan(""), 1, 0, 0, out);
  EXPECT_TRUE(out.empty());
  particlesAt(spec, path, -INFINITY, 1, 0, 0, out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace ink
