// The acceleration curve (dissertation 9.3.1, fig. 9.2): x is the distance travelled, height
// above its first point is speed, r(s) = max(0.05, 1 + (y(first) - y(s)) / accelerationHeight).
// The time to travel and the distance reached are checked against the analytic integrals of
// the speed profile.
#include <gtest/gtest.h>

#include <cmath>

#include "core/gas/acceleration_curve.hpp"
#include "native_tests/gas/gas_path_fixtures.hpp"

namespace ink {
namespace {

using gas_test::steadySpec;
using gas_test::strokeThrough;

TEST(GasAccelerationCurve, no_curve_or_a_flat_one_is_constant_speed) {
  GasSpec spec = steadySpec();
  spec.speed = 150;
  const Stroke flat = strokeThrough({{10, 40}, {90, 40}});
  for (const Stroke* curve : {static_cast<const Stroke*>(nullptr), &flat}) {
    const GasPath path = gas_test::plumePath(spec, curve);
    EXPECT_NEAR(path.travelSeconds(1), 300.0 / 150, 1e-12);
    EXPECT_NEAR(path.travelSeconds(2), 1.0, 1e-12) << "twice the speed, half the time";
    EXPECT_NEAR(path.distanceAfter(0.5, 1), 0.25, 1e-12);
    EXPECT_NEAR(path.speedFactorAt(0.6), 1, 1e-12);
  }
}

TEST(GasAccelerationCurve, a_rising_ramp_times_as_its_logarithmic_integral) {
  // r(s) = 1 + k s (the curve rising k * height over its width): t(s) = L / (v k) ln(1 + k s).
  GasSpec spec = steadySpec();
  spec.speed = 200;
  spec.accelerationHeight = 50;
  const double k = 3;  // rises 150 px = 3 heights
  const Stroke ramp = strokeThrough({{0, 0}, {400, -150}});
  const GasPath path = gas_test::plumePath(spec, &ramp);
  const double L = 300, v = 200;
  EXPECT_NEAR(path.travelSeconds(1), L / (v * k) * std::log(1 + k), 1e-9);
  for (double s : {0.1, 0.37, 0.5, 0.93}) {
    const double t = L / (v * k) * std::log1p(k * s);
    EXPECT_NEAR(path.distanceAfter(t, 1), s, 1e-9) << "the inverse: distance reached after t";
    EXPECT_NEAR(path.distanceAfter(t / 1.5, 1.5), s, 1e-9) << "a faster particle gets there sooner";
    EXPECT_NEAR(path.speedFactorAt(s), 1 + k * s, 1e-9);
  }
  EXPECT_EQ(path.distanceAfter(10, 1), 1.0);
  EXPECT_EQ(path.distanceAfter(-1, 1), 0.0);
}

TEST(GasAccelerationCurve, a_curve_that_slows_down_halfway_times_piece_by_piece) {
  // Up by one height over the first half (r 1 -> 2), back down to the start over the second (2 -> 1).
  GasSpec spec = steadySpec();
  spec.speed = 100;
  spec.accelerationHeight = 80;
  const Stroke hill = strokeThrough({{0, 0}, {50, -80}, {100, 0}});
  const GasPath path = gas_test::plumePath(spec, &hill);
  // Each half: 150 px, t = 150 / (v * 1) * ln 2 (the ramp's integral with k = 1 over its piece).
  // The station interval across the peak (1/63 of the path) reads the peak as its chord.
  EXPECT_NEAR(path.travelSeconds(1), 2 * 150.0 / 100 * std::log(2.0), 2e-4);
  EXPECT_NEAR(path.distanceAfter(150.0 / 100 * std::log(2.0), 1), 0.5, 1e-3);
  EXPECT_NEAR(path.speedFactorAt(0.5), 2, 0.02);
}

TEST(GasAccelerationCurve, a_curve_dipping_below_its_start_never_stops_a_particle) {
  GasSpec spec = steadySpec();
  spec.accelerationHeight = 10;
  const Stroke dip = strokeThrough({{0, 0}, {100, 500}});  // far below: r would be negative
  const GasPath path = gas_test::plumePath(spec, &dip);
  EXPECT_NEAR(path.speedFactorAt(1), kGasSlowest, 1e-12);
  EXPECT_TRUE(std::isfinite(path.travelSeconds(1)));
  EXPECT_GT(path.travelSeconds(1), 300.0 / 200) << "slower than constant speed";
}

TEST(GasAccelerationCurve, x_going_backwards_is_read_as_its_running_maximum) {
  // Rises to one height at x = 60, loops back to x = 30 lower down, then runs on flat at x > 60.
  const Stroke loop = strokeThrough({{0, 0}, {60, -100}, {30, 0}, {60, -100}, {100, -100}});
  const std::vector<double> r = speedFactorsAlong(&loop, 100, 11);
  ASSERT_EQ(r.size(), 11u);
  EXPECT_NEAR(r[0], 1, 1e-12);
  EXPECT_NEAR(r[3], 1.5, 1e-9) << "x = 30 read on the first rise, not the loop back";
  EXPECT_NEAR(r[6], 2, 1e-9);
  EXPECT_NEAR(r[10], 2, 1e-9);
  // Drawn right to left: no width in x ahead of its start, read as constant speed.
  const Stroke backwards = strokeThrough({{100, 0}, {0, -50}});
  for (double v : speedFactorsAlong(&backwards, 100, 5)) EXPECT_EQ(v, 1);
}

TEST(GasAccelerationCurve, hostile_curves_and_heights_give_constant_speed) {
  Stroke nanCurve = strokeThrough({{0, 0}, {100, -100}});
  nanCurve.path.points[1].x = std::nan("");
  Stroke dot;
  dot.path.points = {{1, 1}};
  const Stroke ramp = strokeThrough({{0, 0}, {100, -100}});
  for (const auto& [curve, height] : std::vector<std::pair<const Stroke*, double>>{
           {&nanCurve, 100}, {&dot, 100}, {&ramp, 0}, {&ramp, -5}, {&ramp, std::nan("")}, {&ramp, INFINITY}})
    for (double v : speedFactorsAlong(curve, height, 9)) EXPECT_EQ(v, 1);
}

TEST(GasAccelerationCurve, speed_zero_or_nan_leaves_the_particles_where_they_are_born) {
  for (double speed : {0.0, -4.0, std::nan("")}) {
    GasSpec spec = steadySpec();
    spec.speed = speed;
    const GasPath path = gas_test::plumePath(spec);
    EXPECT_TRUE(std::isinf(path.travelSeconds(1)));
    EXPECT_EQ(path.distanceAfter(1000, 1), 0.0);
  }
}

}  // namespace
}  // namespace ink
