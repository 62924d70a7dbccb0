// Opening, saving and starting projects through the studio.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "native_tests/studio/studio_script.hpp"

namespace ink {

TEST(StudioFiles, a_saved_project_opens_as_it_was_saved) {
  Studio a;
  test::makeTwoExtremes(a);
  const std::string text = a.saveProject();
  Studio b;
  ASSERT_TRUE(b.openProject(text).ok());
  EXPECT_EQ(b.saveProject(), text);
  EXPECT_EQ(b.shown(), Shown::Sketch) << "opened with no model selected";
  EXPECT_EQ(b.selectedModel(), "");
}

TEST(StudioFiles, opening_a_project_over_the_same_ids_selects_no_model_and_edits_the_sketch) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_EQ(s.shown(), Shown::Extreme);
  const std::string text = s.saveProject();
  ASSERT_TRUE(s.openProject(text).ok());
  EXPECT_EQ(s.selectedModel(), "");
  EXPECT_EQ(s.shown(), Shown::Sketch);
  EXPECT_EQ(s.sliders().editing, "");
}

TEST(StudioFiles, a_broken_file_is_refused_with_its_reason_and_the_open_project_stays) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.setChannel("yaw", 30).ok());
  const std::string before = s.saveProject();
  const std::uint64_t revision = s.documentRevision();
  for (const char* text : {"", "{", "[1,2]", R"({"format":"svg","version":1})",
                           R"({"format":"inkbetween","version":999999,"strokes":[]})",
                           R"({"format":"inkbetween","version":4,"strokes":"many"})"}) {
    Result<> r = s.openProject(text);
    EXPECT_FALSE(r.ok()) << text;
    EXPECT_FALSE(r.error().empty()) << text;
  }
  EXPECT_EQ(s.saveProject(), before);
  EXPECT_EQ(s.documentRevision(), revision);
  EXPECT_EQ(s.shown(), Shown::Inbetween) << "what was shown stays";
  EXPECT_EQ(s.sliders().coords.at(0), 30);
}

TEST(StudioFiles, an_animation_without_a_sketch_opens_on_the_cameras_picture) {
  Studio s;
  ASSERT_TRUE(s.openProject(test::exampleText("house")).ok());
  EXPECT_EQ(s.shown(), Shown::Camera);
  EXPECT_EQ(s.currentFrame(), 0);
  s.frame();
  EXPECT_GT(s.shownStrokeCount(), 0u);
  Studio sketch;
  ASSERT_TRUE(sketch.openProject(test::sketchOnlyText()).ok());
  EXPECT_EQ(sketch.shown(), Shown::Sketch);
}

TEST(StudioFiles, new_and_open_forget_the_view_state_of_the_project_before) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.addInstance("").ok());
  s.goToFrame(12);
  s.setCameraView(true);
  s.newProject();
  EXPECT_EQ(s.selectedModel(), "");
  EXPECT_EQ(s.currentFrame(), 0);
  EXPECT_FALSE(s.cameraView());
  EXPECT_EQ(s.timelineInstance(), "");
  EXPECT_TRUE(s.document().models.empty());
  EXPECT_FALSE(s.canUndo());
}

}  // namespace ink

namespace ink {

TEST(StudioFiles, a_brush_tip_taken_away_by_undo_or_a_new_project_leaves_the_brush_on_the_round_tip) {
  std::ifstream in(std::string(INK_SOURCE_DIR) + "/native_tests/data/tips/grey1.png", std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(png.empty());
  Studio s;
  Result<std::string> tip = s.addBrushTip("grain", png);
  ASSERT_TRUE(tip.ok()) << tip.error();
  ASSERT_TRUE(s.setBrushStyle({"paint", 0.5, 0.25, 20, 0, tip.value()}).ok());
  EXPECT_EQ(s.brushStyle().tipId, tip.value());
  ASSERT_TRUE(s.undo().ok());  // the tip is gone from the project
  EXPECT_EQ(s.brushStyle().tipId, "");
  ASSERT_TRUE(s.redo().ok());
  ASSERT_TRUE(s.setBrushStyle({"paint", 0.5, 0.25, 20, 0, tip.value()}).ok());
  s.newProject();
  EXPECT_EQ(s.brushStyle().tipId, "");
}

}  // namespace ink
