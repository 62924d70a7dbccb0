#include "core/studio/channel_sliders.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ink {

TEST(ChannelSliders, start_at_the_defaults_and_are_kept_per_model) {
  Model a = makeModel("m1", "a"), b = makeModel("m2", "b");
  ChannelSliders sliders;
  EXPECT_EQ(sliders.valuesOf(a), a.defaultCoords());
  ASSERT_TRUE(sliders.set(a, "yaw", 30).ok());
  EXPECT_EQ(sliders.valuesOf(a)[0], 30);
  EXPECT_EQ(sliders.valuesOf(b)[0], 0);
  sliders.forget("m1");
  EXPECT_EQ(sliders.peek(a), a.defaultCoords());
}

TEST(ChannelSliders, yaw_wraps_round_and_other_channels_are_clamped) {
  Model m = makeModel("m1", "a");
  ChannelSliders sliders;
  EXPECT_EQ(sliders.set(m, "yaw", 370).value(), 10);
  EXPECT_EQ(sliders.set(m, "yaw", -30).value(), 330);
  EXPECT_EQ(sliders.set(m, "pitch", 200).value(), 90);
  EXPECT_EQ(sliders.set(m, "pitch", -200).value(), -90);
}

TEST(ChannelSliders, refuse_an_unknown_channel_and_what_is_not_a_number) {
  Model m = makeModel("m1", "a");
  ChannelSliders sliders;
  EXPECT_FALSE(sliders.set(m, "smile", 1).ok());
  EXPECT_FALSE(sliders.set(m, "yaw", NAN).ok());
  EXPECT_FALSE(sliders.set(m, "yaw", INFINITY).ok());
  EXPECT_EQ(sliders.valuesOf(m), m.defaultCoords());
}

TEST(ChannelSliders, a_channel_added_since_starts_every_slider_again_from_the_defaults) {
  Model m = makeModel("m1", "a");
  ChannelSliders sliders;
  ASSERT_TRUE(sliders.set(m, "yaw", 45).ok());
  Channel smile;
  smile.id = "c9";
  smile.kind = ChannelKind::Custom;
  smile.min = 0;
  smile.max = 100;
  smile.defaultValue = 20;
  m.channels.push_back(smile);
  EXPECT_EQ(sliders.valuesOf(m), m.defaultCoords());
}

}  // namespace ink
