// Facial emotion channels through the studio: added for some parts (0..100 %, every extreme at
// its neutral 0), their parts changed, each one undo step; bad parts refused with the reason and
// nothing changed.
#include <gtest/gtest.h>

#include "native_tests/studio/studio_script.hpp"

namespace ink {

TEST(StudioFacesBlend, an_emotion_channel_of_some_parts_runs_0_to_100_with_every_extreme_at_0) {
  Studio s;
  const test::TwoExtremes box = test::makeTwoExtremes(s);
  Result<std::string> mouth = s.addPart(box.model, "Mouth");
  Result<std::string> eyes = s.addPart(box.model, "Eyes");
  ASSERT_TRUE(mouth.ok() && eyes.ok());
  Result<std::string> smile = s.addEmotionChannel(box.model, "smile", {mouth.value()});
  ASSERT_TRUE(smile.ok()) << smile.error();
  const ModelInfo info = *s.modelInfo(box.model);
  ASSERT_EQ(info.channels.size(), 3u);
  const ChannelInfo& c = info.channels[2];
  EXPECT_EQ(c.id, smile.value());
  EXPECT_EQ(c.parts, std::vector<std::string>{mouth.value()});
  EXPECT_EQ(c.min, 0);
  EXPECT_EQ(c.max, 100);
  EXPECT_EQ(c.defaultValue, 0);
  for (const ExtremeInfo& e : info.extremes) EXPECT_EQ(e.coords.at(2), 0) << e.id;

  ASSERT_TRUE(s.setEmotionChannelParts(box.model, smile.value(), {mouth.value(), eyes.value()}).ok());
  EXPECT_EQ(s.modelInfo(box.model)->channels[2].parts, (std::vector<std::string>{mouth.value(), eyes.value()}));
  EXPECT_TRUE(s.undo().ok());
  EXPECT_EQ(s.modelInfo(box.model)->channels[2].parts, std::vector<std::string>{mouth.value()});
  EXPECT_TRUE(s.undo().ok());
  EXPECT_EQ(s.modelInfo(box.model)->channels.size(), 2u) << "adding it was one undo step";
}

TEST(StudioFacesBlend, bad_parts_and_built_in_channels_are_refused_and_change_nothing) {
  Studio s;
  const test::TwoExtremes box = test::makeTwoExtremes(s);
  const std::string mouth = s.addPart(box.model, "Mouth").value();
  const std::string project = s.saveProject();
  struct Case {
    std::vector<std::string> parts;
    const char* error;
  };
  for (const Case& c : {Case{{}, "an emotion channel needs at least one part"},
                        Case{{"p404"}, "no part p404 in this model"},
                        Case{{mouth, mouth}, ""}}) {
    Result<std::string> r = s.addEmotionChannel(box.model, "smile", c.parts);
    ASSERT_FALSE(r.ok());
    if (*c.error) EXPECT_EQ(r.error(), c.error);
    else EXPECT_EQ(r.error(), "part " + mouth + " is listed twice");
  }
  Result<> yaw = s.setEmotionChannelParts(box.model, "yaw", {mouth});
  ASSERT_FALSE(yaw.ok());
  EXPECT_EQ(yaw.error(), "the Y rotation channel is built in: it cannot be an emotion channel");
  Result<std::string> jaw = s.addChannel(box.model, "jaw", 0, 1, 0);
  ASSERT_TRUE(jaw.ok());
  Result<> wide = s.setEmotionChannelParts(box.model, jaw.value(), {mouth});
  ASSERT_FALSE(wide.ok());
  EXPECT_EQ(wide.error(), "jaw runs 0..1: an emotion channel runs 0..100 % from 0; add a new emotion channel instead");
  EXPECT_TRUE(s.undo().ok());
  EXPECT_EQ(s.saveProject(), project);
  EXPECT_FALSE(s.addEmotionChannel("m404", "smile", {mouth}).ok());
}

}  // namespace ink
