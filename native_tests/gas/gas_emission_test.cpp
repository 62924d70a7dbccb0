// Emission (docs/gas.md, "Emission"): Rate births particle k at start + k / rate; Count keeps N
// slots spread over one life and reborn as each life ends. Counts are checked against the
// closed-form rules; the bound of 100,000 alive cuts deterministically and says how many.
#include <gtest/gtest.h>

#include <cmath>

#include "core/gas/gas_emission.hpp"
#include "core/gas/gas_particles.hpp"
#include "native_tests/gas/gas_path_fixtures.hpp"

namespace ink {
namespace {

using gas_test::steadySpec;

/// Births k with k / rate in (t - life, t] (and k / rate <= stop - start): the rule counted by hand.
std::uint64_t rateAliveByHand(double rate, double life, double since, double lastBirth) {
  std::uint64_t n = 0;
  for (int k = 0; k / rate <= lastBirth + 1e-12; ++k)
    if (k / rate <= since && since - k / rate < life) ++n;
  return n;
}

TEST(GasEmission, rate_gives_the_births_of_the_last_life) {
  GasSpec spec = steadySpec();
  spec.rate = 24;
  spec.startSeconds = 0.5;
  const GasPath path = gas_test::plumePath(spec);  // 300 px at 200 px/s: a life of 1.5 s
  std::vector<GasBirth> births;
  for (double t : {0.0, 0.5, 0.51, 1.2, 2.0, 2.01, 7.3}) {
    const std::uint64_t alive = birthsAlive(spec, path, t, births);
    const double since = t - 0.5;
    EXPECT_EQ(alive, since < 0 ? 0u : rateAliveByHand(24, 1.5, since, since)) << t;
    EXPECT_EQ(births.size(), alive);
    for (std::size_t i = 1; i < births.size(); ++i) EXPECT_EQ(births[i].number, births[i - 1].number + 1) << "emission order";
  }
  EXPECT_EQ(birthsAlive(spec, path, 7.3, births), 36u) << "1.5 s of 24 per second";
}

TEST(GasEmission, rate_stops_at_stop_seconds_and_the_last_ones_finish_their_lives) {
  GasSpec spec = steadySpec();
  spec.rate = 10;
  spec.stopSeconds = 2;
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasBirth> births;
  EXPECT_EQ(birthsAlive(spec, path, 2.5, births), rateAliveByHand(10, 1.5, 2.5, 2.0));
  EXPECT_EQ(births.back().number, 20u) << "born at 2.0 exactly, the last";
  EXPECT_EQ(birthsAlive(spec, path, 3.6, births), 0u);
  spec.stopSeconds = -1;
  EXPECT_EQ(birthsAlive(spec, path, 3.6, births), 15u) << "forever";
}

TEST(GasEmission, count_keeps_n_alive_spread_over_one_life_when_finished_ones_are_replaced) {
  GasSpec spec = steadySpec();
  spec.emission = GasEmission::Count;
  spec.count = 30;
  const GasPath path = gas_test::plumePath(spec);  // L = 1.5 s
  std::vector<GasBirth> births;
  EXPECT_EQ(birthsAlive(spec, path, 0.0, births), 1u) << "slot 0 at the start";
  EXPECT_EQ(birthsAlive(spec, path, 0.74, births), 15u) << "slot i first born at i * 1.5 / 30";
  for (double t : {1.5, 2.2, 9.99, 100.0}) {
    EXPECT_EQ(birthsAlive(spec, path, t, births), 30u) << t;
    for (const GasBirth& b : births) {
      EXPECT_LT(b.seconds, 1.5);
      EXPECT_GE(b.seconds, 0);
    }
  }
  birthsAlive(spec, path, 3.76, births);
  // 3.76 s: slot 0 is in its third life (born at 3.0), slot 29 (first born at 1.45) in its second.
  EXPECT_EQ(births.front().number, (2ull << kGasSlotBits) | 0);
  EXPECT_EQ(births.back().number, (1ull << kGasSlotBits) | 29);
}

TEST(GasEmission, count_without_replacing_lives_once_and_stop_ends_the_rebirths) {
  GasSpec spec = steadySpec();
  spec.emission = GasEmission::Count;
  spec.count = 10;
  spec.replaceFinished = false;
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasBirth> births;
  EXPECT_EQ(birthsAlive(spec, path, 1.4, births), 10u);
  EXPECT_EQ(birthsAlive(spec, path, 2.0, births), 6u) << "slots 0..3 (born before 0.5 s) finished";
  EXPECT_EQ(birthsAlive(spec, path, 3.0, births), 0u);
  spec.replaceFinished = true;
  spec.stopSeconds = 2.0;
  // Slot i's first life ends at 0.15 i + 1.5: slots 0..3 are reborn by the stop, the rest are not.
  EXPECT_EQ(birthsAlive(spec, path, 2.9, births), 4u);
}

TEST(GasEmission, nan_and_absurd_specs_emit_nothing_rather_than_fail) {
  const GasPath path = gas_test::plumePath(steadySpec());
  std::vector<GasBirth> births;
  for (double rate : {0.0, -3.0, std::nan(""), double(INFINITY)}) {
    GasSpec spec = steadySpec();
    spec.rate = rate;
    EXPECT_EQ(birthsAlive(spec, path, 5, births), 0u) << rate;
  }
  GasSpec spec = steadySpec();
  EXPECT_EQ(birthsAlive(spec, path, std::nan(""), births), 0u);
  EXPECT_EQ(birthsAlive(spec, path, -2, births), 0u);
  spec.startSeconds = std::nan("");
  EXPECT_GT(birthsAlive(spec, path, 1, births), 0u) << "a start that is not a number is 0";
  spec.emission = GasEmission::Count;
  spec.count = -5;
  EXPECT_EQ(birthsAlive(spec, path, 1, births), 0u);
}

TEST(GasEmission, more_than_100000_alive_keeps_the_newest_and_says_how_many_there_were) {
  GasSpec spec = steadySpec();
  spec.rate = 1000;
  spec.speed = 1;  // 300 s on the path
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasParticle> out;
  std::uint64_t alive = 0;
  particlesAt(spec, path, 150, 1, 0, 0, out, &alive);
  EXPECT_EQ(alive, 150'001u);
  ASSERT_EQ(out.size(), kGasMaxParticles);
  EXPECT_EQ(out.back().number, 150'000u);
  EXPECT_EQ(out.front().number, 50'001u);
  std::vector<GasParticle> again;
  particlesAt(spec, path, 150, 1, 0, 0, again);
  EXPECT_EQ(out, again) << "the cut is deterministic";
}

TEST(GasEmission, speed_zero_keeps_every_particle_ever_born_at_its_birth_place) {
  GasSpec spec = steadySpec();
  spec.speed = 0;
  spec.rate = 5;
  const GasPath path = gas_test::plumePath(spec);
  std::vector<GasParticle> out;
  particlesAt(spec, path, 10, 1, 0, 0, out);
  EXPECT_EQ(out.size(), 51u);
  for (const GasParticle& p : out) EXPECT_NEAR(p.position.y, 0, 1e-9);
  spec.emission = GasEmission::Count;
  particlesAt(spec, path, 10, 1, 0, 0, out);
  EXPECT_EQ(out.size(), std::size_t(spec.count)) << "every slot born at the start, none finishes";
}

}  // namespace
}  // namespace ink
