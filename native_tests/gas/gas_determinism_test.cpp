// Scrub determinism (issue 16): a frame's particles are a pure function of the project and the
// time. Frame N asked cold equals frame N reached by playing every frame before it, exactly;
// and the path bending (its in-between changing with age or view) moves particles without
// reshuffling who they are.
#include <gtest/gtest.h>

#include "core/gas/gas_particles.hpp"
#include "native_tests/gas/gas_path_fixtures.hpp"

namespace ink {
namespace {

GasSpec lively(GasEmission emission) {
  GasSpec spec;
  spec.isGas = true;
  spec.emission = emission;
  spec.rate = 60;
  spec.count = 80;
  spec.speedDeviation = 0.4;
  spec.massDeviation = 0.3;
  spec.massInfluence = 50;
  spec.speedlineShare = 0.1;
  spec.physics.enabled = true;
  spec.physics.groundY = 40;
  spec.physics.seconds = 0.8;
  spec.seed = 2026;
  return spec;
}

TEST(GasDeterminism, frame_n_cold_equals_frame_n_played_exactly_for_rate_and_count) {
  for (GasEmission emission : {GasEmission::Rate, GasEmission::Count}) {
    const GasSpec spec = lively(emission);
    const Stroke acc = gas_test::strokeThrough({{0, 0}, {50, -30}, {100, 10}});
    const GasPath path = gas_test::plumePath(spec, &acc);
    std::vector<GasParticle> played, cold;
    for (int frame = 0; frame <= 96; ++frame) particlesAt(spec, path, frame / 24.0, 3, 2, 1, played);
    GasPath fresh = gas_test::plumePath(spec, &acc);
    particlesAt(spec, fresh, 96 / 24.0, 3, 2, 1, cold);
    ASSERT_FALSE(cold.empty());
    EXPECT_EQ(cold, played);
    int physics = 0;
    for (const GasParticle& p : cold) physics += p.phase == GasPhase::Physics;
    EXPECT_GT(physics, 0) << "the check covers particles in physics too";
  }
}

TEST(GasDeterminism, a_bending_path_moves_the_particles_but_keeps_who_they_are) {
  const GasSpec spec = lively(GasEmission::Rate);
  const GasPath straight = gas_test::plumePath(spec);
  const Stroke a = gas_test::strokeThrough({{0, 0}, {40, -150}, {0, -300}});
  const Stroke b = gas_test::strokeThrough({{100, 0}, {140, -150}, {100, -300}});
  const GasPath bent = GasPath::make(a, b, nullptr, spec).value();
  std::vector<GasParticle> one, other;
  particlesAt(spec, straight, 2, 3, 2, 1, one);
  particlesAt(spec, bent, 2, 3, 2, 1, other);
  std::size_t same = 0, moved = 0;
  for (const GasParticle& p : one)
    for (const GasParticle& q : other)
      if (q.number == p.number && q.phase == p.phase) {  // (the bent path is longer: some are still on it)
        ++same;
        EXPECT_EQ(q.component, p.component);
        EXPECT_EQ(q.roll, p.roll);
        EXPECT_EQ(q.speedline, p.speedline);
        moved += q.position.x != p.position.x;
      }
  EXPECT_GT(same, 50u);
  EXPECT_GT(moved, same / 2);
}

}  // namespace
}  // namespace ink
