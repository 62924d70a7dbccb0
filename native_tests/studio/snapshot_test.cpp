// The panels' snapshot: one revision, three parts, each stamped when what it shows moves.
#include <gtest/gtest.h>

#include "native_tests/studio/studio_script.hpp"

namespace ink {

TEST(StudioSnapshot, nothing_changed_nothing_moves) {
  Studio s;
  const std::uint64_t r = s.revision();
  const StudioSnapshot& a = s.snapshot();
  EXPECT_EQ(a.revision, r);
  s.frame();
  EXPECT_EQ(s.revision(), r) << "a frame with nothing new changes nothing the panels show";
  s.setShowCurveStructure(true);  // touches the studio, but no part shows it
  EXPECT_EQ(s.revision(), r);
}

TEST(StudioSnapshot, a_stroke_moves_the_document_and_the_session_but_not_the_frame) {
  Studio s;
  s.resize(800, 600, 1);
  const StudioSnapshot before = s.snapshot();
  EXPECT_TRUE(test::drawLine(s, {10, 10}, {200, 50}).ok());
  const StudioSnapshot& after = s.snapshot();
  EXPECT_GT(after.revision, before.revision);
  EXPECT_GT(after.documentStamp, before.documentStamp);
  EXPECT_GT(after.sessionStamp, before.sessionStamp) << "undo became possible";
  EXPECT_TRUE(after.session.canUndo);
  EXPECT_EQ(after.session.undoLabel, "Draw");
  EXPECT_EQ(after.frameStamp, before.frameStamp);
}

TEST(StudioSnapshot, a_slider_moves_the_session_only) {
  Studio s;
  test::makeTwoExtremes(s);
  const StudioSnapshot before = s.snapshot();
  ASSERT_TRUE(s.setChannel("yaw", 45).ok());
  const StudioSnapshot& after = s.snapshot();
  EXPECT_GT(after.sessionStamp, before.sessionStamp);
  EXPECT_EQ(after.session.shown, "inbetween");
  EXPECT_EQ(after.session.sliders.coords.at(0), 45);
  EXPECT_FALSE(after.session.canDraw);
  // The drawing edited went from the extreme to none: the drawing order part moves with it.
  EXPECT_FALSE(after.document.sortingOrder.has_value());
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
  EXPECT_GT(after.frameStamp, before.frameStamp);
  EXPECT_EQ(after.documentStamp, before.documentStamp);
  EXPECT_EQ(after.atFrame.instance, inst);
  bool found = false;
  for (const PropertyValue& v : after.atFrame.values) {
    if (v.object == inst && v.property == "position.x") {
      EXPECT_NEAR(v.value, 50, 1e-9);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(StudioSnapshot, the_document_part_lists_models_with_their_details) {
  Studio s;
  test::TwoExtremes t = test::makeTwoExtremes(s);
  const DocumentState& d = s.snapshot().document;
  ASSERT_EQ(d.models.size(), 1u);
  EXPECT_EQ(d.models[0].id, t.model);
  EXPECT_EQ(d.models[0].extremes.size(), 2u);
  ASSERT_TRUE(d.sortingOrder.has_value());
  EXPECT_EQ(d.sortingOrder->extreme, t.side);
  EXPECT_EQ(d.sortingOrder->curves.size(), 2u);
}

}  // namespace ink
