#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "core/editor/stroke_geometry.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {
double totalLength(const Document& d) {
  double len = 0;
  for (const Stroke& s : d.strokes) len += pathLength(s.path);
  return len;
}

class Eraser : public ::testing::Test {
 protected:
  void SetUp() override {
    draw(ed, line({100, 100}, {500, 100}));  // s1
    draw(ed, line({100, 300}, {500, 300}));  // s2
    ASSERT_EQ(ed.document().strokes.size(), 2u);
    before = ed.document();
    ed.setTool(Tool::Eraser);
  }
  Editor ed;
  Document before;
};

}  // namespace

TEST_F(Eraser, whole_stroke_mode_deletes_every_stroke_the_eraser_touches) {
  ed.setEraser(EraserMode::WholeStroke, 5);
  drag(ed, {300, 80}, {300, 120});
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_EQ(ed.document().strokes[0], before.strokes[1]);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
}

TEST_F(Eraser, whole_stroke_reach_includes_half_the_stroke_width) {
  ed.setEraser(EraserMode::WholeStroke, 5);
  double halfWidth = 0.5 * maxWidth(before.strokes[0].path);
  tap(ed, {300, 100 + 5 + halfWidth - 0.5});
  EXPECT_EQ(ed.document().strokes.size(), 1u);
  tap(ed, {300, 300 + 5 + halfWidth + 1.5});
  EXPECT_EQ(ed.document().strokes.size(), 1u);
}

TEST_F(Eraser, one_gesture_across_two_strokes_is_one_undo) {
  ed.setEraser(EraserMode::WholeStroke, 5);
  drag(ed, {300, 50}, {300, 350});
  EXPECT_TRUE(ed.document().strokes.empty());
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  EXPECT_FALSE(ed.canUndo() && ed.undoLabel() == "Erase");
}

TEST_F(Eraser, partial_mode_splits_a_stroke_in_two_and_it_gets_shorter) {
  ed.setEraser(EraserMode::Partial, 10);
  drag(ed, {300, 80}, {300, 120});
  ASSERT_EQ(ed.document().strokes.size(), 3u);
  const Stroke& left = ed.document().strokes[0];
  const Stroke& right = ed.document().strokes[1];
  EXPECT_NE(left.id, before.strokes[0].id);
  EXPECT_NE(right.id, before.strokes[0].id);
  EXPECT_NE(left.id, right.id);
  EXPECT_EQ(left.style, before.strokes[0].style);
  EXPECT_NEAR(left.path.points.back().x, 290.0, 0.5);
  EXPECT_NEAR(right.path.points.front().x, 310.0, 0.5);
  double removed = pathLength(before.strokes[0].path) - pathLength(left.path) - pathLength(right.path);
  EXPECT_NEAR(removed, 20.0, 1.0);
  EXPECT_LT(totalLength(ed.document()), totalLength(before));
  // Raw samples go with the piece they lie in.
  EXPECT_FALSE(left.samples.empty());
  EXPECT_FALSE(right.samples.empty());
  for (const Sample& s : left.samples) EXPECT_LE(s.x, 291.0);
  for (const Sample& s : right.samples) EXPECT_GE(s.x, 309.0);
  EXPECT_EQ(right.samples.front().time, 0.0);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
}

TEST_F(Eraser, partial_mode_erasing_an_end_shortens_the_stroke) {
  ed.setEraser(EraserMode::Partial, 10);
  drag(ed, {500, 80}, {500, 120});
  ASSERT_EQ(ed.document().strokes.size(), 2u);
  EXPECT_NEAR(ed.document().strokes[0].path.points.back().x, 490.0, 0.5);
}

TEST_F(Eraser, pieces_shorter_than_a_pixel_vanish) {
  ed.setEraser(EraserMode::Partial, 10);
  drag(ed, {100.5 + 10, 80}, {100.5 + 10, 120});  // leaves only 0.5 px at the start
  ASSERT_EQ(ed.document().strokes.size(), 2u);
  EXPECT_GT(ed.document().strokes[0].path.points.front().x, 115.0);
}

TEST_F(Eraser, the_pens_eraser_end_erases_whatever_the_tool) {
  ed.setTool(Tool::Pen);
  ed.setEraser(EraserMode::WholeStroke, 5);
  std::vector<Record> r = strokeRecords(line({300, 80}, {300, 120}));
  for (Record& x : r) x.flags = pointer_record::kFlagEraserEnd;
  send(ed, r);
  EXPECT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_EQ(ed.tool(), Tool::Pen);
}

TEST_F(Eraser, the_overlay_shows_the_eraser_circle_at_the_pointer) {
  ed.setEraser(EraserMode::WholeStroke, 12);
  send(ed, {{pointer_record::Move, Device::Pen, 0, 250, 250, 0, 0, 0, 0}});
  const Overlay& o = ed.overlay();
  ASSERT_EQ(o.lines.size(), 1u);
  EXPECT_TRUE(o.lines[0].closed);
  for (Vec2 p : o.lines[0].points) EXPECT_NEAR(glm::distance(p, Vec2(250, 250)), 12.0, 1e-9);
}

TEST_F(Eraser, cancel_puts_everything_back) {
  ed.setEraser(EraserMode::Partial, 10);
  std::vector<Record> r = strokeRecords(line({300, 80}, {300, 120}));
  r.back().phase = pointer_record::Cancel;
  send(ed, r);
  EXPECT_EQ(ed.document(), before);
}

}  // namespace ink
