// Which channels are a part's emotion channels, which parts have any, and which extremes show a
// part as drawn (core/face/emotion_channels.hpp).
#include <gtest/gtest.h>

#include "core/face/emotion_channels.hpp"
#include "face_models.hpp"

namespace ink {

using test::face;

TEST(EmotionChannels, a_parts_emotion_channels_are_those_that_list_it_in_channel_order) {
  Model m = face();
  EXPECT_EQ(emotionChannelsOf(m, "mouth"), (std::vector<std::size_t>{test::kSmile, test::kFrown}));
  EXPECT_EQ(emotionChannelsOf(m, "eyes"), (std::vector<std::size_t>{test::kSquint}));
  EXPECT_TRUE(emotionChannelsOf(m, "nose").empty());
  EXPECT_TRUE(emotionChannelsOf(m, "").empty());
  // One channel may hold several parts (eyes and brows together).
  m.channels[test::kSquint].partIds = {"eyes", "mouth"};
  EXPECT_EQ(emotionChannelsOf(m, "mouth"), (std::vector<std::size_t>{test::kSmile, test::kFrown, test::kSquint}));
}

TEST(EmotionChannels, model_wide_channels_belong_to_no_part) {
  Model m = face();
  m.channels.push_back({"jaw", "jaw", ChannelKind::Custom, 0, 1, 0, {}});
  EXPECT_FALSE(m.channels.back().emotion());
  EXPECT_EQ(emotionChannelsOf(m, "mouth").size(), 2u);
}

TEST(EmotionChannels, parts_with_emotions_come_in_part_order_and_unknown_ids_are_skipped) {
  Model m = face();
  EXPECT_EQ(partsWithEmotions(m), (std::vector<std::string>{"mouth", "eyes"}));
  std::swap(m.parts[0], m.parts[1]);
  EXPECT_EQ(partsWithEmotions(m), (std::vector<std::string>{"eyes", "mouth"}));
  m.channels[test::kSquint].partIds = {"ghost"};
  EXPECT_EQ(partsWithEmotions(m), (std::vector<std::string>{"mouth"}));
  EXPECT_TRUE(partsWithEmotions(makeModel("m", "plain")).empty());
}

TEST(EmotionChannels, an_extreme_shows_a_part_where_every_other_emotion_is_neutral) {
  const Model m = face();
  const Extreme& neutral = test::extremeAt(m, 0, 0, 0, 0);
  const Extreme& smile = test::extremeAt(m, 0, 100, 0, 0);
  const Extreme& squint = test::extremeAt(m, 90, 0, 0, 100);
  for (const char* part : {"mouth", "eyes", ""}) EXPECT_TRUE(extremeShowsPart(m, neutral, part)) << part;
  EXPECT_TRUE(extremeShowsPart(m, smile, "mouth"));
  EXPECT_FALSE(extremeShowsPart(m, smile, "eyes")) << "a smile says nothing about the eyes";
  EXPECT_FALSE(extremeShowsPart(m, smile, "")) << "nor about curves outside every part";
  EXPECT_TRUE(extremeShowsPart(m, squint, "eyes"));
  EXPECT_FALSE(extremeShowsPart(m, squint, "mouth"));
}

TEST(EmotionChannels, missing_coords_count_as_the_channels_default) {
  const Model m = face();
  Extreme shortOne = test::extremeAt(m, 0, 100, 0, 0);
  shortOne.coords.resize(3);  // smile 100, frown and squint missing: their default 0
  EXPECT_TRUE(extremeShowsPart(m, shortOne, "mouth"));
  EXPECT_FALSE(extremeShowsPart(m, shortOne, "eyes"));
  shortOne.coords.resize(2);
  EXPECT_TRUE(extremeShowsPart(m, shortOne, "eyes"));
}

}  // namespace ink
