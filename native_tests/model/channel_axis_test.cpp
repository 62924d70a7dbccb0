#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "core/model/channel_axis.hpp"

namespace ink {
namespace {

double weightOf(const NodeWeights& w, const ChannelAxis& axis, double value) {
  double sum = 0;
  for (auto [node, x] : w)
    if (axis.distance(axis.value(node), value) < 1e-9) sum += x;
  return sum;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

// Angles where the turn arithmetic has edges: whole turns either side, one ulp off them, -0,
// huge values, infinities, NaN; and random ones.
std::vector<double> edgeAngles() {
  std::vector<double> out = {0.0, -0.0, 1e-300, -1e-300, 1e9, -1e9, 1e300, -1e300,
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()};
  for (double turn = -4; turn <= 4; ++turn)
    for (double offset : {0.0, 30.0, 90.0, 180.0, 270.0}) {
      const double v = turn * 360 + offset;
      out.insert(out.end(), {v, std::nextafter(v, -INFINITY), std::nextafter(v, INFINITY)});
    }
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> any(-2000, 2000);
  for (int k = 0; k < 2000; ++k) out.push_back(any(rng));
  return out;
}

NodeWeights linearAt(const ChannelAxis& axis, double q) {
  NodeWeights w;
  axis.linear(q, w);
  return w;
}

TEST(ChannelAxis, yaw_going_round_the_circle_wraps) {
  ChannelAxis axis = ChannelAxis::make({0, 90, 180, 270}, true);
  EXPECT_TRUE(axis.wraps());
  NodeWeights w = linearAt(axis, 315);
  EXPECT_NEAR(weightOf(w, axis, 270), 0.5, 1e-12);
  EXPECT_NEAR(weightOf(w, axis, 0), 0.5, 1e-12);
  w = linearAt(axis, 360 + 45);
  EXPECT_NEAR(weightOf(w, axis, 0), 0.5, 1e-12);
  EXPECT_NEAR(weightOf(w, axis, 90), 0.5, 1e-12);
  w = linearAt(axis, -30);
  EXPECT_NEAR(weightOf(w, axis, 0), 2.0 / 3.0, 1e-12);
}

TEST(ChannelAxis, yaw_within_a_half_circle_clamps_at_its_ends) {
  ChannelAxis axis = ChannelAxis::make({0, 45, 90}, true);
  EXPECT_FALSE(axis.wraps());
  EXPECT_EQ(weightOf(linearAt(axis, 120), axis, 90), 1.0);
  EXPECT_EQ(weightOf(linearAt(axis, 300), axis, 0), 1.0);  // nearer 0 (60 deg) than 90 (150)
  EXPECT_EQ(weightOf(linearAt(axis, 200), axis, 90), 1.0);  // nearer 90 (110) than 0 (160)
}

TEST(ChannelAxis, the_wrap_rule_does_not_depend_on_where_zero_is) {
  ChannelAxis axis = ChannelAxis::make({350, 10}, true);  // -10..10 across the seam
  EXPECT_FALSE(axis.wraps());
  NodeWeights w = linearAt(axis, 0);
  EXPECT_NEAR(weightOf(w, axis, 350), 0.5, 1e-12);
  EXPECT_NEAR(weightOf(w, axis, 10), 0.5, 1e-12);
  EXPECT_NEAR(weightOf(linearAt(axis, 5), axis, 10), 0.75, 1e-12);
  EXPECT_EQ(weightOf(linearAt(axis, 100), axis, 10), 1.0);
  EXPECT_EQ(weightOf(linearAt(axis, 260), axis, 350), 1.0);
}

TEST(ChannelAxis, non_periodic_channels_clamp) {
  ChannelAxis axis = ChannelAxis::make({-30, 30}, false);
  EXPECT_EQ(weightOf(linearAt(axis, 80), axis, 30), 1.0);
  EXPECT_EQ(weightOf(linearAt(axis, -90), axis, -30), 1.0);
  EXPECT_NEAR(weightOf(linearAt(axis, 15), axis, 30), 0.75, 1e-12);
}

TEST(ChannelAxis, equal_values_are_one_node) {
  ChannelAxis axis = ChannelAxis::make({0, 360, 0.0, 720, 90}, true);
  EXPECT_EQ(axis.size(), 2u);
}

TEST(ChannelAxis, smooth_weights_sum_to_one_and_pass_through_the_nodes) {
  for (bool periodic : {false, true}) {
    ChannelAxis axis = ChannelAxis::make({0, 30, 90, 200}, periodic);
    for (double q = -20; q < 380; q += 7.3) {
      NodeWeights w;
      axis.smooth(q, w);
      double sum = 0;
      for (auto [n, x] : w) sum += x;
      EXPECT_NEAR(sum, 1.0, 1e-12) << q;
    }
    NodeWeights at;
    axis.smooth(90, at);
    ASSERT_EQ(at.size(), 1u);
    EXPECT_EQ(at[0].second, 1.0);
  }
}

TEST(ChannelAxis, smooth_with_two_nodes_is_linear) {
  ChannelAxis axis = ChannelAxis::make({10, 50}, false);
  NodeWeights s, l;
  axis.smooth(20, s);
  axis.linear(20, l);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(weightOf(s, axis, 50), weightOf(l, axis, 50), 1e-12);
}

TEST(ChannelAxis, unrolling_gives_what_two_fmods_gave_bit_for_bit) {
  // unroll skips std::fmod where its result is known exactly; this is the formula it replaced.
  for (const std::vector<double>& values : std::vector<std::vector<double>>{
           {0, 90, 180, 270}, {0, 90}, {30, 45, 300}, {0, 45, 90, 135}, {10}, {-170, 170}, {359.5, 0.25}}) {
    const ChannelAxis axis = ChannelAxis::make(values, true);
    double u0 = INFINITY, last = -INFINITY;
    for (std::size_t n = 0; n < axis.size(); ++n)
      u0 = std::min(u0, axis.unrolledValue(n)), last = std::max(last, axis.unrolledValue(n));
    for (double q : edgeAngles()) {
      double x = u0 + std::fmod(std::fmod(q - u0, 360.0) + 360.0, 360.0);
      if (x >= u0 + 360) x -= 360;
      if (!axis.wraps() && x > last && x - last > u0 + 360 - x) x -= 360;
      EXPECT_TRUE(sameBits(axis.unroll(q), x)) << q << " on an axis from " << values[0] << ": " << axis.unroll(q)
                                              << " against " << x;
    }
  }
}

}  // namespace
}  // namespace ink
