#include <gtest/gtest.h>

#include <cmath>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

class Select : public ::testing::Test {
 protected:
  void SetUp() override {
    draw(ed, line({100, 100}, {200, 200}));  // s1: a diagonal
    draw(ed, line({400, 100}, {500, 100}));  // s2: a horizontal line
    before = ed.document();
    ed.setTool(Tool::Select);
  }
  const Stroke& stroke(std::size_t i) const { return ed.document().strokes.at(i); }
  void expectMovedBy(const Stroke& now, const Stroke& was, std::function<Vec2(Vec2)> f) {
    ASSERT_EQ(now.path.points.size(), was.path.points.size());
    for (std::size_t k = 0; k < now.path.points.size(); ++k) {
      Vec2 want = f(was.path.points[k]);
      EXPECT_NEAR(now.path.points[k].x, want.x, 1e-6);
      EXPECT_NEAR(now.path.points[k].y, want.y, 1e-6);
    }
    for (std::size_t k = 0; k < now.samples.size(); ++k) {
      Vec2 want = f(Vec2(was.samples[k].x, was.samples[k].y));
      EXPECT_NEAR(now.samples[k].x, want.x, 1e-6);
      EXPECT_NEAR(now.samples[k].y, want.y, 1e-6);
    }
  }
  Editor ed;
  Document before;
};

}  // namespace

TEST_F(Select, a_tap_selects_the_stroke_under_the_pointer_and_empty_paper_clears) {
  tap(ed, {150, 152});
  ASSERT_EQ(ed.selection().size(), 1u);
  EXPECT_EQ(ed.selection()[0], before.strokes[0].id);
  tap(ed, {450, 101});
  ASSERT_EQ(ed.selection().size(), 1u);
  EXPECT_EQ(ed.selection()[0], before.strokes[1].id);
  tap(ed, {300, 400});
  EXPECT_TRUE(ed.selection().empty());
}

TEST_F(Select, the_topmost_stroke_wins_a_tap) {
  ed.setTool(Tool::Pen);
  draw(ed, line({150, 50}, {150, 250}));  // crosses s1 at (150, 150)
  ed.setTool(Tool::Select);
  tap(ed, {150, 150});
  ASSERT_EQ(ed.selection().size(), 1u);
  EXPECT_EQ(ed.selection()[0], ed.document().strokes.back().id);
}

TEST_F(Select, a_lasso_selects_the_strokes_mostly_inside_it) {
  send(ed, strokeRecords({Sample{350, 50}, Sample{550, 50}, Sample{550, 150}, Sample{350, 150},
                          Sample{350, 60}},
                         Device::Mouse));
  ASSERT_EQ(ed.selection().size(), 1u);
  EXPECT_EQ(ed.selection()[0], before.strokes[1].id);
  // A lasso around only a third of the diagonal leaves it out.
  send(ed, strokeRecords({Sample{90, 90}, Sample{135, 90}, Sample{135, 135}, Sample{90, 135}, Sample{90, 95}},
                         Device::Mouse));
  EXPECT_TRUE(ed.selection().empty());
}

TEST_F(Select, the_overlay_shows_box_eight_handles_rotation_handle_and_pivot) {
  ed.select({before.strokes[0].id});
  const Overlay& o = ed.overlay();
  int squares = 0, circles = 0;
  for (const auto& h : o.handles) (h.shape == HandleShape::Square ? squares : circles)++;
  EXPECT_EQ(squares, 8);
  EXPECT_EQ(circles, 2);
  EXPECT_NEAR(ed.pivot().x, 150.0, 0.5);
  EXPECT_NEAR(ed.pivot().y, 150.0, 0.5);
}

TEST_F(Select, dragging_inside_the_box_moves_the_selection_as_one_edit) {
  ed.select({before.strokes[0].id});
  drag(ed, {120, 122}, {150, 82});  // not on the pivot at the centre
  expectMovedBy(stroke(0), before.strokes[0], [](Vec2 p) { return p + Vec2(30, -40); });
  EXPECT_EQ(stroke(1), before.strokes[1]);
  EXPECT_NEAR(ed.pivot().x, 180.0, 0.5);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
}

TEST_F(Select, dragging_an_unselected_stroke_selects_and_moves_it) {
  drag(ed, {450, 100}, {450, 160});
  ASSERT_EQ(ed.selection().size(), 1u);
  expectMovedBy(stroke(1), before.strokes[1], [](Vec2 p) { return p + Vec2(0, 60); });
}

TEST_F(Select, dragging_a_corner_scales_uniformly_about_the_pivot) {
  ed.select({before.strokes[0].id});
  Vec2 corner = {ed.overlay().handles[4].at};  // bottom-right of the box (~200, 200)
  Vec2 pivot = ed.pivot();
  drag(ed, corner, pivot + 2.0 * (corner - pivot));
  expectMovedBy(stroke(0), before.strokes[0], [&](Vec2 p) { return pivot + 2.0 * (p - pivot); });
  EXPECT_NEAR(stroke(0).path.widths[0], 2.0f * before.strokes[0].path.widths[0], 1e-4);
}

TEST_F(Select, dragging_an_edge_scales_one_axis_and_widths_by_the_root_of_the_area) {
  ed.select({before.strokes[0].id});
  Vec2 right = ed.overlay().handles[3].at;  // right edge middle
  Vec2 pivot = ed.pivot();
  drag(ed, right, right + Vec2(3.0 * (right.x - pivot.x), 0));  // x scale 4
  expectMovedBy(stroke(0), before.strokes[0],
                [&](Vec2 p) { return Vec2(pivot.x + 4.0 * (p.x - pivot.x), p.y); });
  EXPECT_NEAR(stroke(0).path.widths[0], 2.0f * before.strokes[0].path.widths[0], 1e-4);
}

TEST_F(Select, dragging_the_rotation_handle_rotates_about_the_pivot) {
  ed.select({before.strokes[0].id});
  Vec2 pivot = ed.pivot();
  Vec2 handle;
  for (const auto& h : ed.overlay().handles)
    if (h.shape == HandleShape::Circle && glm::distance(h.at, pivot) > 1) handle = h.at;
  // A quarter turn clockwise on screen: from above the pivot to its right.
  double r = glm::distance(handle, pivot);
  send(ed, strokeRecords({Sample{handle.x, handle.y}, Sample{pivot.x + r * 0.7, pivot.y - r * 0.7},
                          Sample{pivot.x + r, pivot.y}},
                         Device::Mouse));
  expectMovedBy(stroke(0), before.strokes[0],
                [&](Vec2 p) { Vec2 d = p - pivot; return pivot + Vec2(-d.y, d.x); });
}

TEST_F(Select, the_pivot_can_be_dragged_and_transforms_use_it) {
  ed.select({before.strokes[1].id});
  Vec2 pivot = ed.pivot();
  drag(ed, pivot, {400, 100});
  EXPECT_NEAR(ed.pivot().x, 400.0, 1e-9);
  EXPECT_FALSE(ed.canUndo() && ed.undoLabel() != "Draw");  // moving the pivot is no edit
  ed.transformSelection(0, 0, 90, 1, 1);
  // (500, 100) turns a quarter about (400, 100) to (400, 200).
  EXPECT_NEAR(stroke(1).path.points.back().x, 400.0, 1e-6);
  EXPECT_NEAR(stroke(1).path.points.back().y, 200.0, 1e-6);
}

TEST_F(Select, numeric_transform_scales_rotates_and_moves_about_the_pivot) {
  ed.select({before.strokes[1].id});
  ed.setPivot({400, 100});
  ed.transformSelection(10, 20, 0, 2, 0.5);
  expectMovedBy(stroke(1), before.strokes[1], [](Vec2 p) {
    return Vec2(400 + 2 * (p.x - 400) + 10, 100 + 0.5 * (p.y - 100) + 20);
  });
  EXPECT_NEAR(stroke(1).path.widths[0], before.strokes[1].path.widths[0], 1e-5);  // sqrt(2*0.5)
  EXPECT_NEAR(ed.pivot().x, 410.0, 1e-9);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
}

TEST_F(Select, delete_and_duplicate_are_undoable) {
  ed.select({before.strokes[0].id});
  ed.duplicateSelection();
  ASSERT_EQ(ed.document().strokes.size(), 3u);
  const Stroke& copy = ed.document().strokes[2];
  EXPECT_NE(copy.id, before.strokes[0].id);
  ASSERT_EQ(ed.selection(), std::vector<std::string>{copy.id});
  expectMovedBy(copy, before.strokes[0], [](Vec2 p) { return p + Vec2(12, 12); });
  Document duplicated = ed.document();
  ed.deleteSelection();
  EXPECT_EQ(ed.document().strokes, before.strokes);  // ids are never reused: nextId moved on
  EXPECT_TRUE(ed.selection().empty());
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), duplicated);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
}

TEST_F(Select, colour_fill_and_width_changes_are_undoable) {
  ed.selectAll();
  ed.setSelectionColor({1, 0, 0, 1});
  ed.setSelectionFill(Rgba{0, 1, 0, 1});
  ed.scaleSelectionWidth(3);
  EXPECT_EQ(stroke(0).style.color, (Rgba{1, 0, 0, 1}));
  EXPECT_EQ(stroke(1).style.fill, (Rgba{0, 1, 0, 1}));
  EXPECT_NEAR(stroke(1).path.widths[0], 3 * before.strokes[1].path.widths[0], 1e-4);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(ed.redo());
  EXPECT_EQ(stroke(0).style.color, (Rgba{1, 0, 0, 1}));
}

TEST_F(Select, a_pen_drag_on_a_selected_stroke_moves_it_by_the_dragged_distance_and_undo_puts_it_back) {
  tap(ed, {450, 101}, Device::Pen);
  ASSERT_EQ(ed.selection().size(), 1u);
  drag(ed, {420, 100}, {455, 170}, Device::Pen);  // on the stroke, away from the pivot at (450, 100)
  expectMovedBy(stroke(1), before.strokes[1], [](Vec2 p) { return p + Vec2(35, 70); });
  EXPECT_EQ(stroke(0), before.strokes[0]);
  EXPECT_EQ(ed.undoLabel(), "Move");
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
}

TEST_F(Select, a_pen_drag_on_an_unselected_stroke_selects_it_and_moves_it_even_from_its_centre) {
  drag(ed, {450, 100}, {410, 130}, Device::Pen);  // the centre: where its pivot will be
  ASSERT_EQ(ed.selection().size(), 1u);
  EXPECT_EQ(ed.selection()[0], before.strokes[1].id);
  expectMovedBy(stroke(1), before.strokes[1], [](Vec2 p) { return p + Vec2(-40, 30); });
}

TEST_F(Select, once_selected_a_press_on_the_pivot_moves_the_pivot_and_leaves_the_strokes) {
  // Why a drag from a selected line's midpoint does not move it: the pivot sits there.
  ed.select({before.strokes[1].id});
  drag(ed, {450, 100}, {450, 160}, Device::Pen);
  EXPECT_EQ(ed.document(), before);
  EXPECT_NEAR(ed.pivot().y, 160.0, 1e-9);
}

}  // namespace ink
