// What the paper shows: the sketch layer, the extreme edited, the in-between at the sliders, the
// camera's picture with onion skins.
#include <gtest/gtest.h>

#include "native_tests/studio/studio_script.hpp"

namespace ink {

TEST(StudioShown, a_new_studio_shows_the_sketch_layer) {
  Studio s;
  EXPECT_EQ(s.shown(), Shown::Sketch);
  EXPECT_TRUE(s.canDraw());
  EXPECT_FALSE(s.posing());
  s.frame();
  EXPECT_EQ(s.shownStrokeCount(), 0u);
}

TEST(StudioShown, the_extreme_edited_is_shown_where_it_is_with_hidden_curves_kept_for_drawing_faint) {
  Studio s;
  test::TwoExtremes t = test::makeTwoExtremes(s);
  EXPECT_EQ(s.shown(), Shown::Extreme);
  EXPECT_EQ(s.sliders().editing, t.side);
  const Model& m = s.document().models.at(0);
  ASSERT_TRUE(s.setCurveVisible(m.extremes[1].curves[0].id, false).ok());
  s.frame();
  ASSERT_EQ(s.shownStrokeCount(), 2u);
  const Model& now = s.document().models.at(0);
  EXPECT_EQ(s.shownStroke(0), &now.extremes[1].curves[0]) << "no copy of the extreme";
  EXPECT_FALSE(s.shownStroke(0)->visible);
}

TEST(StudioShown, a_slider_between_extremes_shows_the_inbetween_and_onto_one_edits_it) {
  Studio s;
  test::TwoExtremes t = test::makeTwoExtremes(s);
  ASSERT_TRUE(s.setChannel("yaw", 45).ok());
  EXPECT_EQ(s.shown(), Shown::Inbetween);
  EXPECT_EQ(s.sliders().editing, "");
  s.frame();
  ASSERT_EQ(s.shownStrokeCount(), 2u);
  // Halfway between x = 100 (yaw 0) and x = 140 (yaw 90).
  EXPECT_NEAR(s.shownStroke(0)->path.points.front().x, 120, 0.5);
  EXPECT_GT(s.stats().evaluateMs, 0);
  s.frame();
  EXPECT_EQ(s.stats().evaluateMs, 0) << "nothing changed: nothing evaluated";
  ASSERT_TRUE(s.setChannel("yaw", 0).ok());
  EXPECT_EQ(s.shown(), Shown::Extreme);
  EXPECT_EQ(s.sliders().editing, t.front);
}

TEST(StudioShown, the_camera_view_shows_the_frame_and_its_onion_skins_under_it) {
  Studio s;
  test::makeTwoExtremes(s);
  const std::string inst = s.addInstance("").value();
  ASSERT_TRUE(s.setKey(inst, "yaw", 0, 0, "linear", 0, 0, 0).ok());
  ASSERT_TRUE(s.setKey(inst, "yaw", 10, 90, "linear", 0, 0, 0).ok());
  s.setCameraView(true);
  s.goToFrame(5);
  s.frame();
  EXPECT_EQ(s.shown(), Shown::Camera);
  EXPECT_EQ(s.shownStrokeCount(), 2u);
  s.setOnion(2, 1, 0.5);
  s.frame();
  EXPECT_EQ(s.shownStrokeCount(), 2u * 4) << "frames 3, 4 and 6 under frame 5";
  // The frame on show is drawn last, at full opacity; onion skins are faint and tinted.
  EXPECT_EQ(s.shownStroke(7)->style.color.a, s.document().models[0].extremes[0].curves[1].style.color.a);
  EXPECT_LT(s.shownStroke(0)->style.color.a, 0.5f);
  // Ids are the curves' own (no prefixes).
  EXPECT_EQ(s.shownStroke(0)->id, s.shownStroke(6)->id);
}

TEST(StudioShown, leaving_the_camera_view_shows_the_model_again) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.addInstance("").ok());
  s.setCameraView(true);
  EXPECT_EQ(s.shown(), Shown::Camera);
  ASSERT_TRUE(s.setChannel("yaw", 0).ok()) << "a slider leaves the camera view";
  EXPECT_FALSE(s.cameraView());
  EXPECT_EQ(s.shown(), Shown::Extreme);
  ASSERT_TRUE(s.selectModel("").ok());
  EXPECT_EQ(s.shown(), Shown::Sketch);
}

TEST(StudioShown, undo_of_a_drawing_edit_in_an_extreme_shows_that_extreme) {
  Studio s;
  test::TwoExtremes t = test::makeTwoExtremes(s);
  ASSERT_TRUE(s.selectModel("").ok());
  EXPECT_EQ(s.shown(), Shown::Sketch);
  ASSERT_TRUE(s.undo().ok());  // the move in the side extreme
  EXPECT_EQ(s.selectedModel(), t.model);
  EXPECT_EQ(s.shown(), Shown::Extreme);
  EXPECT_EQ(s.sliders().editing, t.side);
  EXPECT_EQ(s.sliders().coords.at(0), 90);
}

TEST(StudioShown, selecting_another_model_while_an_extreme_is_edited_selects_that_model_at_once) {
  Studio s;
  test::TwoExtremes t = test::makeTwoExtremes(s);
  Result<std::string> other = s.createModel("other", false);
  ASSERT_TRUE(other.ok()) << other.error();
  ASSERT_TRUE(s.selectModel(t.model).ok());
  ASSERT_EQ(s.shown(), Shown::Extreme);
  ASSERT_TRUE(s.selectModel(other.value()).ok());
  EXPECT_EQ(s.selectedModel(), other.value()) << "not taken back to the model whose extreme was edited";
  EXPECT_NE(s.sliders().editing, t.side);
}

}  // namespace ink
