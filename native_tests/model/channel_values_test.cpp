// Channel values on the file's 4-decimal grid: what counts as one place, and a valid range.
#include <gtest/gtest.h>

#include "core/model/channel_values.hpp"
#include "core/model/model.hpp"

namespace ink {

TEST(ChannelValues, yaw_places_wrap_after_snapping) {
  const Model m = makeModel("m", "walker");
  const Channel& yaw = m.channels[0];
  EXPECT_EQ(coordinateStep(yaw, 359.99996), 0);
  EXPECT_EQ(coordinateStep(yaw, -0.00001), 0);
  EXPECT_EQ(coordinateStep(yaw, 720), 0);
  EXPECT_EQ(coordinateStep(yaw, -90), coordinateStep(yaw, 270));
  EXPECT_NE(coordinateStep(yaw, 359.9999), 0);
  EXPECT_TRUE(sameChannelCoords(m.channels, {359.99996, 10}, {0, 10.00004}));
  EXPECT_FALSE(sameChannelCoords(m.channels, {0, 10}, {0, 10.0001}));
  EXPECT_FALSE(sameChannelCoords(m.channels, {0, 10}, {0})) << "a missing channel is not the same place";
}

TEST(ChannelValues, ranges_are_checked_on_the_grid) {
  Channel c{"c", "smile", ChannelKind::Custom, 0, 0.00004, 0};
  EXPECT_EQ(channelRangeProblem(c), ChannelRangeProblem::MinNotBelowMax);
  c.max = 0.0001;
  EXPECT_EQ(channelRangeProblem(c), ChannelRangeProblem::None);
  c.defaultValue = 0.0002;
  EXPECT_EQ(channelRangeProblem(c), ChannelRangeProblem::DefaultOutside);
  EXPECT_FALSE(describe(ChannelRangeProblem::DefaultOutside, c).empty());
  c = {"yaw", "Y rotation", ChannelKind::Yaw, 0, 180, 0};
  EXPECT_EQ(channelRangeProblem(c), ChannelRangeProblem::Yaw);
  c = {"c", "huge", ChannelKind::Custom, -2e6, 1, 0};
  EXPECT_EQ(channelRangeProblem(c), ChannelRangeProblem::NotFinite);
  EXPECT_EQ(snapChannelValue(1.23456), 1.2346);
  EXPECT_EQ(snapChannelValue(-1.23454), -1.2345);
}

}  // namespace ink
