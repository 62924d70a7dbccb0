// The panels' snapshot: one revision, five parts, each stamped when what it shows moves.
#include <gtest/gtest.h>

#include "native_tests/studio/studio_script.hpp"

namespace ink {

TEST(StudioSnapshot, nothing_changed_nothing_moves) {
  Studio s;
  const std::uint64_t r = s.snapshotRevision();
  const StudioSnapshot& a = s.snapshot();
  EXPECT_EQ(a.revision, r);
  s.frame();
  EXPECT_EQ(s.snapshotRevision(), r) << "a frame with nothing new changes nothing the panels show";
  s.setShowCurveStructure(true);  // touches the studio, but no part shows it
  EXPECT_EQ(s.snapshotRevision(), r);
}

TEST(StudioSnapshot, a_sketch_stroke_moves_the_tools_only_the_document_part_shows_no_sketch) {
  Studio s;
  (void)s.resize(800, 600, 1);
  const StudioSnapshot before = s.snapshot();
  EXPECT_TRUE(test::drawLine(s, {10, 10}, {200, 50}).ok());
  const StudioSnapshot& after = s.snapshot();
  EXPECT_GT(after.revision, before.revision);
  EXPECT_EQ(after.document.stamp(), before.document.stamp()) << "models, scene, timeline as they were: kept";
  EXPECT_GT(after.tools.stamp, before.tools.stamp) << "undo became possible";
  EXPECT_TRUE(after.tools.value.canUndo);
  EXPECT_EQ(after.tools.value.undoLabel, "Draw");
  EXPECT_EQ(after.playhead.stamp, before.playhead.stamp);
  EXPECT_EQ(after.selection.stamp, before.selection.stamp);
  EXPECT_EQ(after.atFrame.stamp, before.atFrame.stamp);
}

TEST(StudioSnapshot, a_pen_moving_without_a_change_to_show_moves_nothing) {
  Studio s;
  (void)s.resize(800, 600, 1);
  const std::uint64_t before = s.snapshotRevision();
  const double down[] = {0, 1, 0, 10, 10, 0.5, 0, 0, 0};
  ASSERT_TRUE(s.pointer(down, 1).ok());
  s.frame();
  EXPECT_EQ(s.snapshotRevision(), before) << "a stroke begun changes no panel";
}

TEST(StudioSnapshot, a_slider_moves_the_selection_and_the_tools_not_the_playhead) {
  Studio s;
  test::makeTwoExtremes(s);
  const StudioSnapshot before = s.snapshot();
  ASSERT_TRUE(s.setChannel("yaw", 45).ok());
  const StudioSnapshot& after = s.snapshot();
  EXPECT_GT(after.selection.stamp, before.selection.stamp);
  EXPECT_EQ(after.selection.value.sliders.coords.at(0), 45);
  EXPECT_EQ(after.tools.value.shown, "inbetween");
  EXPECT_TRUE(after.tools.value.canDraw) << "drawing on it makes an extreme there";
  EXPECT_EQ(after.playhead.stamp, before.playhead.stamp);
  // The drawing order part shows the in-between's, as the sliders move.
  ASSERT_TRUE(after.document.sortingOrder.value.has_value());
  const std::uint64_t orderStamp = after.document.sortingOrder.stamp;
  ASSERT_TRUE(s.setChannel("yaw", 0).ok());
  EXPECT_GT(s.snapshot().document.sortingOrder.stamp, orderStamp) << "the extreme's order now";
}

TEST(StudioSnapshot, playback_moves_the_playhead_and_the_frame_only) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.addInstance("").ok());
  s.play(0);
  const StudioSnapshot before = s.snapshot();
  s.tick(500);
  const StudioSnapshot& after = s.snapshot();
  EXPECT_GT(after.playhead.stamp, before.playhead.stamp);
  EXPECT_EQ(after.playhead.value.frame, 12);
  EXPECT_GT(after.atFrame.stamp, before.atFrame.stamp);
  EXPECT_EQ(after.tools.stamp, before.tools.stamp);
  EXPECT_EQ(after.selection.stamp, before.selection.stamp);
  EXPECT_EQ(after.document.stamp(), before.document.stamp());
}

TEST(StudioSnapshot, the_frame_part_moves_with_the_playhead_and_holds_the_values_there) {
  Studio s;
  test::makeTwoExtremes(s);
  const std::string inst = s.addInstance("").value();
  ASSERT_TRUE(s.setKey(inst, "position.x", 0, 0, "linear", 0, 0, 0).ok());
  ASSERT_TRUE(s.setKey(inst, "position.x", 10, 100, "linear", 0, 0, 0).ok());
  const StudioSnapshot before = s.snapshot();
  s.goToFrame(5);
  const StudioSnapshot& after = s.snapshot();
  EXPECT_GT(after.atFrame.stamp, before.atFrame.stamp);
  EXPECT_EQ(after.document.stamp(), before.document.stamp());
  EXPECT_EQ(after.atFrame.value.instance, inst);
  bool found = false;
  for (const PropertyValue& v : after.atFrame.value.values) {
    if (v.object == inst && v.property == "position.x") {
      EXPECT_NEAR(v.value, 50, 1e-9);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(StudioSnapshot, a_drag_previewed_on_the_document_keeps_its_part_until_what_it_shows_changes) {
  Studio s;
  test::TwoExtremes t = test::makeTwoExtremes(s);
  ASSERT_TRUE(s.selectAll().ok());
  const StudioSnapshot before = s.snapshot();
  // A select-tool drag moves the curves every frame (the document's revision moves with it).
  const std::uint64_t revision = s.documentRevision();
  ASSERT_TRUE(test::drag(s, {200, 100}, {260, 140}).ok());
  EXPECT_GT(s.documentRevision(), revision);
  EXPECT_EQ(s.snapshot().document.stamp(), before.document.stamp()) << "the same models, order and scene";
  ASSERT_TRUE(s.setKey("camera", "zoom", 2, 1.5, "linear", 0, 0, 0).ok());
  const StudioSnapshot& after = s.snapshot();
  EXPECT_GT(after.document.scene.stamp, before.document.scene.stamp) << "a key is shown: the scene part moves";
  EXPECT_EQ(after.document.models.stamp, before.document.models.stamp) << "the models' part stays";
  (void)t;
}

TEST(StudioSnapshot, a_slider_crossing_an_extreme_moves_the_drawing_order_alone) {
  Studio s;
  test::makeTwoExtremes(s);  // the side extreme edited
  const StudioSnapshot before = s.snapshot();
  ASSERT_TRUE(s.setChannel("yaw", 45).ok());  // no extreme edited: no drawing order
  const StudioSnapshot& after = s.snapshot();
  EXPECT_GT(after.document.sortingOrder.stamp, before.document.sortingOrder.stamp);
  EXPECT_EQ(after.document.models.stamp, before.document.models.stamp);
  EXPECT_EQ(after.document.scene.stamp, before.document.scene.stamp);
  EXPECT_EQ(after.document.groups.stamp, before.document.groups.stamp);
}

TEST(StudioSnapshot, the_document_part_lists_models_with_their_details) {
  Studio s;
  test::TwoExtremes t = test::makeTwoExtremes(s);
  const DocumentParts& d = s.snapshot().document;
  ASSERT_EQ(d.models.value.size(), 1u);
  EXPECT_EQ(d.models.value[0].id, t.model);
  EXPECT_EQ(d.models.value[0].extremes.size(), 2u);
  ASSERT_TRUE(d.sortingOrder.value.has_value());
  EXPECT_EQ(d.sortingOrder.value->extreme, t.side);
  EXPECT_EQ(d.sortingOrder.value->curves.size(), 2u);
}

}  // namespace ink
