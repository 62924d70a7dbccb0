// Emotion groups through the studio, as the Models section drives them: a face with three
// emotion channels on three parts, its instance's values set at a frame, a group made from
// them, renamed, applied at another frame with an amount, undone, deleted, saved and opened.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "native_tests/studio/studio_script.hpp"

namespace ink {

namespace {

std::string threeEmotionsText() {
  std::ifstream in(std::string(INK_SOURCE_DIR) + "/native_tests/data/faces/three-emotions.inkbetween.json");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The face open, its instance smiling 70 %, brows up 40 %, squinting 30 % at frame 0.
void openCheeky(Studio& s) {
  Result<> r = s.openProject(threeEmotionsText());
  ASSERT_TRUE(r) << r.error();
  for (auto [channel, value] : {std::pair{"c11", 70.0}, {"c12", 40.0}, {"c13", 30.0}})
    ASSERT_TRUE(s.setValue("i18", std::string("channel:") + channel, value, true));
}

double valueAt(Studio& s, const std::string& channel, double frame) {
  s.goToFrame(frame);
  return s.propertyValue("i18", "channel:" + channel).value();
}

}  // namespace

TEST(StudioFacesGroups, new_from_current_reads_the_instance_at_the_playhead) {
  Studio s;
  openCheeky(s);
  Result<std::string> g = s.newEmotionGroup("", "cheeky");
  ASSERT_TRUE(g) << g.error();
  const std::vector<EmotionGroup> groups = s.emotionGroups("m7").value();
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].id, g.value());
  EXPECT_EQ(groups[0].members, (std::vector<EmotionDegree>{{"c11", 70}, {"c12", 40}, {"c13", 30}}));
  EXPECT_EQ(s.modelInfo("m7")->emotionGroups, groups) << "the panels see them in the model's info";
  EXPECT_FALSE(s.emotionGroups("m99"));
}

TEST(StudioFacesGroups, new_from_current_is_refused_with_a_reason_when_the_face_is_neutral) {
  Studio s;
  ASSERT_TRUE(s.openProject(threeEmotionsText()));
  const std::uint64_t revision = s.documentRevision();
  Result<std::string> g = s.newEmotionGroup("i18", "blank");
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().find("above 0 %"), std::string::npos) << g.error();
  EXPECT_EQ(s.documentRevision(), revision);
  Studio empty;
  EXPECT_NE(empty.newEmotionGroup("", "x").error().find("no instance"), std::string::npos);
}

TEST(StudioFacesGroups, apply_at_half_keys_half_the_degrees_at_the_playhead_and_undo_takes_it_back) {
  Studio s;
  openCheeky(s);
  const std::string g = s.newEmotionGroup("", "cheeky").value();
  ASSERT_TRUE(s.renameEmotionGroup("m7", g, "impish"));
  EXPECT_EQ(s.emotionGroups("m7").value()[0].name, "impish");
  s.goToFrame(24);
  ASSERT_TRUE(s.applyEmotionGroup("i18", g, 50));
  EXPECT_TRUE(s.cameraView()) << "the camera's picture shows the keys";
  EXPECT_EQ(valueAt(s, "c11", 24), 35);
  EXPECT_EQ(valueAt(s, "c12", 24), 20);
  EXPECT_EQ(valueAt(s, "c13", 24), 15);
  EXPECT_EQ(valueAt(s, "c11", 12), 52.5) << "in between the keys, linearly";
  s.goToFrame(24);
  ASSERT_TRUE(s.applyEmotionGroup("", g, 100));  // the timeline's instance; replaces the keys
  EXPECT_EQ(valueAt(s, "c11", 24), 70);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(valueAt(s, "c11", 24), 35);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(valueAt(s, "c11", 24), 70) << "back to the single key at frame 0";
  EXPECT_EQ(s.applyEmotionGroup("i18", g, 150).error(), "the amount is 0 to 100 %");
  EXPECT_FALSE(s.applyEmotionGroup("i18", "g404", 50));
}

TEST(StudioFacesGroups, groups_survive_save_and_open_and_delete_is_undoable) {
  Studio s;
  openCheeky(s);
  const std::string g = s.newEmotionGroup("", "cheeky").value();
  Studio reopened;
  Result<> r = reopened.openProject(s.saveProject());
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(reopened.emotionGroups("m7").value(), s.emotionGroups("m7").value());
  ASSERT_TRUE(reopened.deleteEmotionGroup("m7", g));
  EXPECT_TRUE(reopened.emotionGroups("m7").value().empty());
  EXPECT_FALSE(reopened.deleteEmotionGroup("m7", g));
  ASSERT_TRUE(reopened.undo());
  EXPECT_EQ(reopened.emotionGroups("m7").value().size(), 1u);
}

}  // namespace ink
