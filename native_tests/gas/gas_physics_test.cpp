// Physics take-over (dissertation 9.4): ballistic flight from the exit, bounces on the ground
// line keeping `bounce` of the vertical speed (so each apex is bounce^2 of the one before) and
// `friction` of the horizontal speed, checked against the closed form of a bouncing ball.
#include <gtest/gtest.h>

#include <cmath>

#include "core/gas/gas_particles.hpp"
#include "core/gas/gas_physics.hpp"
#include "native_tests/gas/gas_path_fixtures.hpp"

namespace ink {
namespace {

GasPhysics ball(double bounce, double friction) {
  GasPhysics p;
  p.enabled = true;
  p.gravity = 1000;
  p.groundY = 0;
  p.bounce = bounce;
  p.friction = friction;
  p.seconds = 10;
  return p;
}

TEST(GasPhysics, a_dropped_particle_lands_after_sqrt_2h_over_g_and_bounces_to_bounce_squared_heights) {
  const GasPhysics p = ball(0.6, 1);
  const double h = 250, g = 1000;
  const double t1 = std::sqrt(2 * h / g);
  const GasPoint3 start{0, -h, 0};
  EXPECT_NEAR(flightAfter(p, start, {}, t1 / 2).position.y, -h + g * t1 * t1 / 8, 1e-9);
  EXPECT_NEAR(flightAfter(p, start, {}, t1).position.y, 0, 1e-9);
  double impact = t1, w = g * t1;
  for (int k = 1; k <= 4; ++k) {
    const double up = w * std::pow(0.6, k);  // leaving the ground after impact k
    const double apexTime = impact + up / g;
    const GasFlight top = flightAfter(p, start, {}, apexTime);
    EXPECT_NEAR(-top.position.y, h * std::pow(0.6, 2 * k), 1e-6) << "apex " << k;
    EXPECT_NEAR(top.velocity.y, 0, 1e-6);
    EXPECT_EQ(top.bounces, k);
    impact += 2 * up / g;
  }
  // All bounces take t1 * 2b / (1 - b) after the first impact; then it lies on the ground.
  const GasFlight after = flightAfter(p, start, {}, t1 + t1 * 2 * 0.6 / 0.4 + 0.01);
  EXPECT_TRUE(after.resting);
  EXPECT_EQ(after.position.y, 0);
}

TEST(GasPhysics, friction_takes_its_share_of_the_horizontal_speed_at_every_bounce) {
  const GasPhysics p = ball(0.5, 0.8);
  const double g = 1000, h = 100;
  const double t1 = std::sqrt(2 * h / g), w = g * t1;
  const GasPoint3 start{0, -h, 0};
  const GasPoint3 v{50, 0, -20};
  EXPECT_NEAR(flightAfter(p, start, v, t1).position.x, 50 * t1, 1e-9);
  const double flight1 = 2 * w * 0.5 / g;  // the first rebound
  const GasFlight mid = flightAfter(p, start, v, t1 + flight1 / 2);
  EXPECT_NEAR(mid.velocity.x, 50 * 0.8, 1e-9);
  EXPECT_NEAR(mid.velocity.z, -20 * 0.8, 1e-9);
  EXPECT_NEAR(mid.position.x, 50 * t1 + 40 * flight1 / 2, 1e-9);
  // At rest: it has slid sum_j v f^j * P b^j (P = 2 w / g) and stops, friction < 1.
  const double P = 2 * w / g, fb = 0.4;
  const GasFlight rest = flightAfter(p, start, v, 5);
  EXPECT_TRUE(rest.resting);
  EXPECT_NEAR(rest.position.x, 50 * t1 + 50 * P * fb / (1 - fb), 1e-9);
  EXPECT_EQ(rest.velocity.x, 0);
  EXPECT_EQ(flightAfter(p, start, v, 9).position.x, rest.position.x);
}

TEST(GasPhysics, full_bounce_goes_on_forever_and_no_bounce_stops_dead) {
  const GasPhysics elastic = ball(1, 1);
  const double t1 = std::sqrt(2 * 100 / 1000.0);
  const GasPoint3 start{0, -100, 0};
  EXPECT_NEAR(flightAfter(elastic, start, {}, t1 + 7 * 2 * t1 + t1).position.y, -100, 1e-6) << "the eighth apex as high as the drop";
  const GasFlight dead = flightAfter(ball(0, 0.9), start, {10, 0, 0}, t1 + 0.5);
  EXPECT_TRUE(dead.resting);
  EXPECT_NEAR(dead.position.x, 10 * t1, 1e-9);
}

TEST(GasPhysics, without_gravity_towards_the_ground_it_flies_straight_and_below_it_starts_on_it) {
  GasPhysics p = ball(0.5, 0.5);
  p.gravity = 0;
  const GasFlight line = flightAfter(p, {1, 2, 3}, {10, 20, 30}, 2);
  EXPECT_EQ(line.position, (GasPoint3{21, 42, 63}));
  p.gravity = -100;  // upward: free flight, no ground
  EXPECT_NEAR(flightAfter(p, {0, 0, 0}, {}, 2).position.y, -200, 1e-9);
  p.gravity = 1000;
  const GasFlight lifted = flightAfter(p, {0, 50, 0}, {}, 0);
  EXPECT_EQ(lifted.position.y, 0) << "left its path under the ground: starts on it";
  const GasFlight nan = flightAfter(p, {std::nan(""), 0, 0}, {0, std::nan(""), 0}, std::nan(""));
  EXPECT_TRUE(std::isfinite(nan.position.x) && std::isfinite(nan.position.y));
}

TEST(GasPhysics, a_particle_is_taken_over_where_its_path_ends_with_its_exit_velocity_and_swaps_to_foam) {
  GasSpec spec = gas_test::steadySpec();
  spec.orientationDeviation = 0;
  spec.emission = GasEmission::Count;
  spec.count = 1;
  spec.physics = ball(0.5, 0.8);
  spec.physics.seconds = 1;
  spec.physics.groundY = 1000;  // far below: no bounce within the half second looked at
  spec.stopSeconds = 0;  // one life
  // A jet from the left going right (300 px at 200 px/s, 1.5 s on the path).
  const Stroke a = gas_test::strokeThrough({{0, 0}, {300, 0}});
  const Stroke b = gas_test::strokeThrough({{0, 10}, {300, 10}});
  const GasPath path = GasPath::make(a, b, nullptr, spec).value();
  std::vector<GasParticle> before, after;
  particlesAt(spec, path, 1.5 - 1e-6, 1, 0, 2, before);
  particlesAt(spec, path, 1.5 + 1e-6, 1, 0, 2, after);
  ASSERT_EQ(before.size(), 1u);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(before[0].phase, GasPhase::OnPath);
  EXPECT_EQ(after[0].phase, GasPhase::Physics);
  EXPECT_NEAR(after[0].position.x, before[0].position.x, 1e-3) << "no jump at the take-over";
  EXPECT_NEAR(after[0].position.y, before[0].position.y, 1e-3);
  EXPECT_NEAR(after[0].direction.x, 1, 1e-6) << "leaves along its path";
  EXPECT_TRUE(after[0].afterPhysics);
  EXPECT_LT(after[0].component, 2u);
  EXPECT_NEAR(after[0].age, 0, 1e-5) << "its age restarts over physics.seconds";
  // Half a second later: 200 px/s on, falling under gravity from the exit.
  particlesAt(spec, path, 2.0, 1, 0, 2, after);
  const double y0 = before[0].position.y;
  EXPECT_NEAR(after[0].position.x, 300 + 200 * 0.5, 1e-3);
  EXPECT_NEAR(after[0].position.y, y0 + 1000 * 0.25 / 2, 1e-3);
  EXPECT_NEAR(after[0].age, 0.5, 1e-9);
  particlesAt(spec, path, 2.6, 1, 0, 2, after);
  EXPECT_TRUE(after.empty()) << "physics.seconds after the exit it is gone";
  // Without after-physics components it keeps its own.
  particlesAt(spec, path, 2.0, 1, 0, 0, after);
  EXPECT_FALSE(after[0].afterPhysics);
}

}  // namespace
}  // namespace ink
