// Drawing through the studio as the page does: pointer batches, a frame after each.
#include <gtest/gtest.h>

#include "native_tests/studio/studio_script.hpp"

namespace ink {

TEST(StudioDrawing, a_pen_stroke_on_the_sketch_layer_is_shown_and_undone) {
  Studio s;
  (void)s.resize(800, 600, 1);
  ASSERT_TRUE(test::drawLine(s, {50, 50}, {250, 120}).ok());
  s.frame();
  EXPECT_EQ(s.shown(), Shown::Sketch);
  EXPECT_EQ(s.document().strokes.size(), 1u);
  EXPECT_EQ(s.stats().strokes, 1);
  EXPECT_EQ(s.stats().shownStrokes, 1);
  // The sketch layer is shown where it is: no copy of the document.
  EXPECT_EQ(s.shownStroke(0), &s.document().strokes[0]);
  EXPECT_EQ(s.shownStroke(1), nullptr);
  ASSERT_TRUE(s.undo().ok());
  s.frame();
  EXPECT_EQ(s.stats().shownStrokes, 0);
  EXPECT_EQ(s.undo().error(), "there is nothing to undo");
  EXPECT_TRUE(s.redo().ok());
}

TEST(StudioDrawing, the_camera_picture_refuses_the_pen_and_says_why_for_the_bone_tool_too) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.addInstance("").ok());
  s.setCameraView(true);
  EXPECT_EQ(s.shown(), Shown::Camera);
  EXPECT_EQ(test::drawLine(s, {10, 400}, {200, 400}).error(),
            "the camera's picture is view only: leave the camera view (or pick an extreme) to draw");
  ASSERT_TRUE(s.setTool("bone").ok());
  EXPECT_EQ(test::drawLine(s, {10, 400}, {200, 400}).error(),
            "bones belong to the model: leave the camera view (Camera view) to drag them out");
  ASSERT_TRUE(s.setTool("pose").ok());
  EXPECT_TRUE(s.posing());
  EXPECT_TRUE(test::drawLine(s, {10, 400}, {200, 400}).ok()) << "the Pose tool works on the camera's picture";
}

TEST(StudioDrawing, selection_commands_refuse_where_there_is_no_drawing) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.setChannel("yaw", 30).ok());
  ASSERT_TRUE(s.addInstance("").ok());
  s.setCameraView(true);  // an in-between is drawn on (native_tests/studio/studio_inbetween_edit_test.cpp)
  for (Result<> r : {s.selectAll(), s.deleteSelection(), s.duplicateSelection(), s.scaleSelectionWidth(2),
                     s.setSelectionColour(1, 0, 0, 1), s.transformSelection(5, 0, 0, 1, 1)}) {
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error().find("no drawing to edit here"), std::string::npos) << r.error();
  }
}

TEST(StudioDrawing, selection_works_on_the_drawing_shown) {
  Studio s;
  (void)s.resize(800, 600, 1);
  EXPECT_TRUE(test::drawLine(s, {50, 50}, {250, 50}).ok());
  EXPECT_TRUE(test::drawLine(s, {50, 150}, {250, 150}).ok());
  ASSERT_TRUE(s.selectAll().ok());
  EXPECT_EQ(s.selectionCount(), 2u);
  ASSERT_TRUE(s.duplicateSelection().ok());
  EXPECT_EQ(s.document().strokes.size(), 4u);
  ASSERT_TRUE(s.deleteSelection().ok());
  EXPECT_EQ(s.document().strokes.size(), 2u);
  EXPECT_FALSE(s.transformSelection(NAN, 0, 0, 1, 1).ok());
  EXPECT_FALSE(s.scaleSelectionWidth(0).ok());
  ASSERT_TRUE(s.strokePath(0).has_value());
  EXPECT_EQ(s.strokePath(0)->points.size() % 2, 0u);
  EXPECT_FALSE(s.strokePath(2).has_value());
}

TEST(StudioDrawing, the_view_refuses_what_is_not_a_view) {
  Studio s;
  EXPECT_FALSE(s.setView(0, 0, 0, 0).ok());
  EXPECT_FALSE(s.setView(NAN, 0, 1, 0).ok());
  EXPECT_FALSE(s.setView(0, INFINITY, 1, 0).ok());
  ASSERT_TRUE(s.setView(10, 20, 2, 0).ok());
  EXPECT_EQ(s.view().zoom, 2);
  EXPECT_FALSE(s.resize(-5, 100, 1).ok());
  EXPECT_FALSE(s.resize(100, 100, NAN).ok());
  EXPECT_GT(s.view().widthCss, 0);
}

}  // namespace ink
