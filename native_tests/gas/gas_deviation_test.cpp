// Deviations and components (dissertation 9.3.1-9.3.2), seeded: every random value lies in its
// range and fills it, the same seed gives the same particles, another seed others, and a
// particle keeps its fraction, depth, deviations and component for its whole life.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/gas/gas_emission.hpp"
#include "core/gas/gas_particles.hpp"
#include "native_tests/gas/gas_path_fixtures.hpp"

namespace ink {
namespace {

using gas_test::steadySpec;

GasSpec crowdSpec() {
  GasSpec spec = steadySpec();
  spec.rate = 1000;
  spec.orientationDeviation = 30;
  spec.seed = 77;
  return spec;
}

TEST(GasDeviations, rolls_and_view_deviations_fill_plus_minus_the_orientation_deviation) {
  const GasSpec spec = crowdSpec();
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasParticle> out;
  particlesAt(spec, path, 5, 3, 0, 0, out);
  ASSERT_EQ(out.size(), 1500u);
  double lo = 1e9, hi = -1e9, mean = 0;
  for (const GasParticle& p : out) {
    for (double v : {p.roll, p.yaw, p.pitch}) {
      EXPECT_LE(std::abs(v), 30);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    mean += p.roll / double(out.size());
  }
  EXPECT_LT(lo, -29);
  EXPECT_GT(hi, 29);
  EXPECT_NEAR(mean, 0, 1.5);
  EXPECT_NE(out[0].roll, out[0].yaw) << "independent values";
}

TEST(GasDeviations, speed_deviation_spreads_the_lives_as_the_speed_factor_says) {
  GasSpec spec = crowdSpec();
  spec.speedDeviation = 0.5;
  double lo = 9, hi = 0;
  for (std::uint64_t n = 0; n < 4000; ++n) {
    const double f = gasSpeedFactor(spec, n);
    lo = std::min(lo, f), hi = std::max(hi, f);
  }
  EXPECT_GE(lo, 0.5);
  EXPECT_LT(lo, 0.51);
  EXPECT_LE(hi, 1.5);
  EXPECT_GT(hi, 1.49);
  spec.speedDeviation = 3;  // would reach below zero: floored, never standing still
  for (std::uint64_t n = 0; n < 1000; ++n) EXPECT_GE(gasSpeedFactor(spec, n), 0.05);
  // A faster particle is further along its path at the same age.
  spec.speedDeviation = 0.5;
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasBirth> births;
  birthsAlive(spec, path, 1, births);
  for (const GasBirth& b : births) EXPECT_NEAR(b.pathSeconds, 1.5 / b.speedFactor, 1e-9);
}

TEST(GasDeviations, components_are_chosen_evenly_and_speedlines_take_their_share) {
  GasSpec spec = crowdSpec();
  spec.speedlineShare = 0.25;
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasParticle> out;
  particlesAt(spec, path, 5, 3, 2, 0, out);
  std::map<std::pair<bool, std::uint32_t>, int> seen;
  for (const GasParticle& p : out) ++seen[{p.speedline, p.component}];
  const double n = double(out.size());
  int speedlines = 0;
  for (const auto& [key, count] : seen) {
    if (key.first) {
      EXPECT_LT(key.second, 2u);
      speedlines += count;
      EXPECT_NEAR(count / n, 0.25 / 2, 0.03);
    } else {
      EXPECT_LT(key.second, 3u);
      EXPECT_NEAR(count / n, 0.75 / 3, 0.03);
    }
  }
  EXPECT_NEAR(speedlines / n, 0.25, 0.03);
  particlesAt(spec, path, 5, 3, 0, 0, out);
  for (const GasParticle& p : out) EXPECT_FALSE(p.speedline) << "no speedline components: none is one";
}

TEST(GasDeviations, mass_influence_drifts_heavy_particles_down_and_light_ones_up) {
  GasSpec spec = crowdSpec();
  spec.massDeviation = 0.5;
  spec.massInfluence = 400;
  const GasPath path = gas_test::plumePath(spec);
  GasSpec still = spec;
  still.massInfluence = 0;
  std::vector<GasParticle> drifting, straight;
  particlesAt(spec, path, 5, 1, 0, 0, drifting);
  particlesAt(still, path, 5, 1, 0, 0, straight);
  ASSERT_EQ(drifting.size(), straight.size());
  int down = 0, up = 0;
  double widest = 0;
  for (std::size_t i = 0; i < drifting.size(); ++i) {
    const double dy = drifting[i].position.y - straight[i].position.y;
    // Drift is 0.5 * influence * (mass - 1) * t^2, |mass - 1| <= 0.5, t < 1.5 s.
    EXPECT_LE(std::abs(dy), 0.5 * 400 * 0.5 * 1.5 * 1.5 + 1e-9);
    widest = std::max(widest, std::abs(dy));
    (dy > 0 ? down : up) += 1;
    EXPECT_EQ(drifting[i].position.x, straight[i].position.x);
  }
  EXPECT_GT(widest, 100);
  EXPECT_GT(down, 600);
  EXPECT_GT(up, 600);
}

TEST(GasDeviations, the_same_seed_gives_the_same_particles_and_another_seed_others) {
  GasSpec spec = crowdSpec();
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasParticle> a, b, c;
  particlesAt(spec, path, 3.3, 4, 0, 0, a);
  particlesAt(spec, path, 3.3, 4, 0, 0, b);
  EXPECT_EQ(a, b);
  spec.seed = 78;
  particlesAt(spec, path, 3.3, 4, 0, 0, c);
  ASSERT_EQ(a.size(), c.size());
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i].position.x == c[i].position.x;
  EXPECT_LT(same, 5);
}

TEST(GasDeviations, a_particle_keeps_its_place_across_and_its_component_for_its_whole_life) {
  GasSpec spec = crowdSpec();
  spec.speedDeviation = 0.3;
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasParticle> early, late;
  particlesAt(spec, path, 2.0, 5, 0, 0, early);
  particlesAt(spec, path, 2.4, 5, 0, 0, late);
  int matched = 0;
  for (const GasParticle& p : early) {
    const auto q = std::find_if(late.begin(), late.end(), [&](const GasParticle& x) { return x.number == p.number; });
    if (q == late.end()) continue;
    ++matched;
    EXPECT_EQ(q->component, p.component);
    EXPECT_EQ(q->roll, p.roll);
    EXPECT_NEAR(q->position.x, p.position.x, 1e-9) << "parallel boundaries: the same fraction across";
    EXPECT_LT(q->position.y, p.position.y) << "and further up";
    EXPECT_GT(q->age, p.age);
  }
  EXPECT_GT(matched, 200);
}

}  // namespace
}  // namespace ink
