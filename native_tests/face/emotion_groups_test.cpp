// The rules of an emotion group, a group made from current values, and its degrees scaled.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/face/emotion_groups.hpp"
#include "native_tests/support/three_emotion_face.hpp"

namespace ink {

namespace {
EmotionGroup cheeky() { return {"g1", "cheeky", {{"c1", 70}, {"c2", 40}, {"c3", 30}}}; }
constexpr std::size_t kLimit = 4096;
}  // namespace

TEST(EmotionGroupRules, a_group_of_emotion_channels_with_degrees_in_range_is_sound) {
  EXPECT_EQ(emotionGroupProblem(test::threeEmotionFace(), cheeky(), kLimit), "");
  EmotionGroup edges{"g1", "edges", {{"c1", 0}, {"c2", 100}}};
  EXPECT_EQ(emotionGroupProblem(test::threeEmotionFace(), edges, kLimit), "");
}

TEST(EmotionGroupRules, a_group_whose_channels_were_all_removed_is_still_sound) {
  EXPECT_EQ(emotionGroupProblem(test::threeEmotionFace(), EmotionGroup{"g1", "left over", {}}, kLimit), "");
}

TEST(EmotionGroupRules, a_member_must_be_an_emotion_channel_of_the_model_listed_once) {
  const DocumentModel face = test::threeEmotionFace();
  EmotionGroup g = cheeky();
  g.members[1].channelId = "c9";
  EXPECT_NE(emotionGroupProblem(face, g, kLimit).find("no channel of the model: c9"), std::string::npos);
  g.members[1].channelId = "c4";  // the jaw is a channel of the whole model
  EXPECT_NE(emotionGroupProblem(face, g, kLimit).find("jaw open is not an emotion channel"), std::string::npos);
  g.members[1].channelId = "yaw";
  EXPECT_NE(emotionGroupProblem(face, g, kLimit).find("not an emotion channel"), std::string::npos);
  g.members[1].channelId = "c1";
  EXPECT_NE(emotionGroupProblem(face, g, kLimit).find("lists smile twice"), std::string::npos);
}

TEST(EmotionGroupRules, degrees_are_finite_and_0_to_100) {
  const DocumentModel face = test::threeEmotionFace();
  for (double bad : {-0.5, 100.01, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EmotionGroup g = cheeky();
    g.members[2].degree = bad;
    EXPECT_NE(emotionGroupProblem(face, g, kLimit).find("squint is 0 to 100 %"), std::string::npos) << bad;
  }
}

TEST(EmotionGroupRules, the_name_is_not_empty_and_within_the_limit) {
  const DocumentModel face = test::threeEmotionFace();
  EmotionGroup g = cheeky();
  g.name = "";
  EXPECT_EQ(emotionGroupProblem(face, g, kLimit), "an emotion group needs a name");
  g.name = std::string(kLimit, 'x');
  EXPECT_EQ(emotionGroupProblem(face, g, kLimit), "");
  g.name += "x";
  EXPECT_NE(emotionGroupProblem(face, g, kLimit).find("at most 4096 bytes"), std::string::npos);
}

TEST(EmotionGroupFromValues, every_emotion_channel_above_neutral_joins_in_channel_order) {
  // yaw, pitch, smile, brows up, squint, jaw open
  const std::vector<EmotionDegree> d = degreesFromValues(test::threeEmotionFace(), {45, 10, 70, 0, 30, 1});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0], (EmotionDegree{"c1", 70}));
  EXPECT_EQ(d[1], (EmotionDegree{"c3", 30}));
}

TEST(EmotionGroupFromValues, nothing_above_neutral_gives_no_members) {
  EXPECT_TRUE(degreesFromValues(test::threeEmotionFace(), {90, 0, 0, 0, 0, 1}).empty());
  EXPECT_TRUE(degreesFromValues(test::threeEmotionFace(), {}).empty());
}

TEST(EmotionGroupFromValues, values_are_clamped_snapped_and_non_numbers_are_neutral) {
  const std::vector<EmotionDegree> d =
      degreesFromValues(test::threeEmotionFace(), {0, 0, 250, std::nan(""), 12.345678, 0});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].degree, 100);
  EXPECT_DOUBLE_EQ(d[1].degree, 12.3457);
  EXPECT_TRUE(degreesFromValues(test::threeEmotionFace(), {0, 0, -std::numeric_limits<double>::infinity(), 1e-9, 0, 0})
                  .empty());
}

TEST(EmotionGroupScaled, the_amount_scales_every_degree) {
  const std::vector<EmotionDegree> half = scaledDegrees(cheeky(), 50);
  ASSERT_EQ(half.size(), 3u);
  EXPECT_EQ(half[0], (EmotionDegree{"c1", 35}));
  EXPECT_EQ(half[1], (EmotionDegree{"c2", 20}));
  EXPECT_EQ(half[2], (EmotionDegree{"c3", 15}));
  EXPECT_EQ(scaledDegrees(cheeky(), 100), cheeky().members);
  for (const EmotionDegree& d : scaledDegrees(cheeky(), 0)) EXPECT_EQ(d.degree, 0);
}

TEST(EmotionGroupScaled, an_amount_outside_0_to_100_is_clamped_and_a_non_number_is_none) {
  EXPECT_EQ(scaledDegrees(cheeky(), 250), cheeky().members);
  for (double bad : {-20.0, std::nan("")})
    for (const EmotionDegree& d : scaledDegrees(cheeky(), bad)) EXPECT_EQ(d.degree, 0) << bad;
  // On the file's grid: 70 % of 33 % is 23.1, not 23.099999999999998.
  EmotionGroup g{"g1", "odd", {{"c1", 33}}};
  EXPECT_EQ(scaledDegrees(g, 70)[0].degree, 23.1);
}

TEST(EmotionGroupFind, by_id) {
  std::vector<EmotionGroup> groups{cheeky(), {"g2", "sulky", {}}};
  ASSERT_NE(findEmotionGroup(groups, "g2"), nullptr);
  EXPECT_EQ(findEmotionGroup(groups, "g2")->name, "sulky");
  EXPECT_EQ(findEmotionGroup(groups, "g3"), nullptr);
}

}  // namespace ink
