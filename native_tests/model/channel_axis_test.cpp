#include <gtest/gtest.h>

#include "core/model/channel_axis.hpp"

namespace ink {
namespace {

double weightOf(const NodeWeights& w, const ChannelAxis& axis, double value) {
  double sum = 0;
  for (auto [node, x] : w)
    if (axis.distance(axis.value(node), value) < 1e-9) sum += x;
  return sum;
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

}  // namespace
}  // namespace ink
