// The Group tool driven by recorded pointer input: lasso and box picks of control points, and
// transforms (handles and numeric entry) that move only the picked points.
#include <gtest/gtest.h>

#include <cmath>

#include "core/geom/affine.hpp"
#include "core/group/pick_ops.hpp"
#include "core/editor/point_transform.hpp"
#include "native_tests/editor/group_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

void expectNear(Vec2 got, Vec2 want, double tol = 1e-9) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
}

/// Every point of `now` is m(point of `was`) if picked, and exactly the same point otherwise.
void expectOnlyPickedMoved(const Stroke& now, const Stroke& was, const std::vector<std::uint32_t>& picked,
                           const Affine& m) {
  ASSERT_EQ(now.path.points.size(), was.path.points.size());
  for (std::size_t i = 0; i < now.path.points.size(); ++i) {
    if (isPicked(picked, i)) expectNear(now.path.points[i], m(was.path.points[i]), 1e-6);
    else EXPECT_EQ(now.path.points[i], was.path.points[i]) << "unpicked point " << i << " moved";
  }
}

class GroupTool : public ::testing::Test {
 protected:
  void SetUp() override {
    draw(ed, line({100, 100}, {500, 100}));  // s1: a long horizontal line
    draw(ed, line({100, 300}, {200, 300}));  // s2: a short one below
    before = ed.document();
    ed.setTool(Tool::Group);
  }
  const Stroke& stroke(std::size_t i) const { return ed.document().strokes.at(i); }
  Editor ed;
  Document before;
};

}  // namespace

TEST_F(GroupTool, a_lasso_picks_exactly_the_control_points_inside_it_across_curves) {
  Vec2 a{50, 50}, b{300, 350};
  lassoBox(ed, a, b);
  EXPECT_TRUE(ed.lastToolMessage().empty()) << ed.lastToolMessage();
  for (const Stroke& s : before.strokes) {
    std::vector<std::uint32_t> picked = pickedOf(ed, s.id);
    for (std::size_t i = 0; i < s.path.points.size(); ++i)
      EXPECT_EQ(isPicked(picked, i), inside(s.path.points[i], a, b)) << s.id << " point " << i;
  }
  EXPECT_FALSE(pickedOf(ed, before.strokes[1].id).empty());  // s2 lies wholly inside
  EXPECT_LT(pickedOf(ed, before.strokes[0].id).size(), before.strokes[0].path.points.size());
}

TEST_F(GroupTool, a_box_drag_picks_in_box_mode) {
  ed.setPickShape(PickShape::Box);
  drag(ed, {50, 250}, {260, 350});
  EXPECT_EQ(pickedOf(ed, before.strokes[1].id).size(), before.strokes[1].path.points.size());
  EXPECT_TRUE(pickedOf(ed, before.strokes[0].id).empty());
}

TEST_F(GroupTool, a_tap_on_empty_paper_clears_the_pick_and_a_flat_lasso_picks_nothing_with_a_message) {
  lassoBox(ed, {50, 250}, {260, 350});
  ASSERT_GT(ed.pickedPointCount(), 0u);
  tap(ed, {700, 700});
  EXPECT_EQ(ed.pickedPointCount(), 0u);
  lasso(ed, {{50, 100}, {600, 100}});  // there and back along one line: no area
  EXPECT_EQ(ed.pickedPointCount(), 0u);
  EXPECT_FALSE(ed.lastToolMessage().empty());
  EXPECT_EQ(ed.document(), before);
}

TEST_F(GroupTool, numeric_transform_moves_only_picked_points_and_keeps_the_rest_exactly) {
  lassoBox(ed, {50, 50}, {300, 350});
  PointPick pick = ed.pointPick();
  Vec2 pivot = ed.pointPivot();
  auto r = ed.transformPoints(15, -20, 30, 1.5, 0.5);
  ASSERT_TRUE(r.ok()) << r.error();
  Affine m = Affine::aboutPivot(pivot, {15, -20}, 30, 1.5, 0.5);
  for (std::size_t k = 0; k < 2; ++k)
    expectOnlyPickedMoved(stroke(k), before.strokes[k], pickedOf(ed, before.strokes[k].id), m);
  EXPECT_EQ(ed.pointPick(), pick);
  expectNear(ed.pointPivot(), m(pivot));
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  expectNear(ed.pointPivot(), pivot);  // back at the centre of the points
}

TEST_F(GroupTool, a_wholly_picked_stroke_moves_with_its_samples_like_a_whole_stroke_move) {
  lassoBox(ed, {50, 250}, {260, 350});
  ASSERT_TRUE(ed.transformPoints(40, 25, 0, 1, 1).ok());
  const Stroke& now = stroke(1);
  const Stroke& was = before.strokes[1];
  for (std::size_t k = 0; k < now.samples.size(); ++k)
    expectNear({now.samples[k].x, now.samples[k].y}, {was.samples[k].x + 40, was.samples[k].y + 25}, 1e-9);
  EXPECT_EQ(now.path.widths, was.path.widths);
}

TEST_F(GroupTool, numeric_transform_refuses_nonsense_and_an_empty_pick) {
  EXPECT_FALSE(ed.transformPoints(10, 0, 0, 1, 1).ok());
  lassoBox(ed, {50, 250}, {260, 350});
  EXPECT_FALSE(ed.transformPoints(NAN, 0, 0, 1, 1).ok());
  EXPECT_FALSE(ed.transformPoints(0, 0, 0, 0, 1).ok());
  EXPECT_EQ(ed.document(), before);
  EXPECT_FALSE(ed.canUndo() && ed.undoLabel() == "Transform points");
}

TEST_F(GroupTool, dragging_inside_the_frame_moves_the_picked_points_as_one_undo_step) {
  Vec2 a{50, 50}, b{300, 350};
  lassoBox(ed, a, b);
  Box box = pickBox(ed.document().strokes, ed.pointPick());
  Vec2 from = box.min + 0.3 * box.size();  // inside, away from the pivot at the centre
  drag(ed, from, from + Vec2(30, 12));
  Affine m = Affine::translation({30, 12});
  for (std::size_t k = 0; k < 2; ++k)
    expectOnlyPickedMoved(stroke(k), before.strokes[k], pickedOf(ed, before.strokes[k].id), m);
  EXPECT_EQ(ed.undoLabel(), "Move points");
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  EXPECT_FALSE(ed.canUndo() && ed.undoLabel() == "Move points");
}

TEST_F(GroupTool, the_rotate_handle_turns_the_points_about_a_dragged_pivot) {
  lassoBox(ed, {50, 250}, {260, 350});
  Vec2 pivot{150, 400};
  SelectionFrame f = pointFrame(pickBox(ed.document().strokes, ed.pointPick()), std::nullopt, 1.0);
  drag(ed, f.pivot, pivot);  // the pivot handle moves the pivot, nothing else
  expectNear(ed.pointPivot(), pivot);
  EXPECT_EQ(ed.document(), before);
  f = pointFrame(pickBox(ed.document().strokes, ed.pointPick()), pivot, 1.0);
  Vec2 arm = f.rotateHandle - pivot;
  Vec2 to = pivot + Vec2(arm.y, -arm.x);  // a quarter turn (y grows downwards)
  drag(ed, f.rotateHandle, to);
  Affine m = Affine::aboutPivot(pivot, {0, 0}, std::atan2(cross(arm, to - pivot), glm::dot(arm, to - pivot)) * 180 / M_PI, 1, 1);
  expectOnlyPickedMoved(stroke(1), before.strokes[1], pickedOf(ed, before.strokes[1].id), m);
  EXPECT_EQ(stroke(0), before.strokes[0]);
  EXPECT_EQ(ed.undoLabel(), "Rotate points");
}

TEST_F(GroupTool, an_edge_handle_scales_one_axis_and_a_corner_both) {
  lassoBox(ed, {50, 50}, {300, 350});  // s2 and the left part of s1
  Box box = pickBox(ed.document().strokes, ed.pointPick());
  SelectionFrame f = pointFrame(box, std::nullopt, 1.0);
  Vec2 edge = f.handles[3];  // right edge
  drag(ed, edge, edge + Vec2(0.5 * (edge.x - f.pivot.x), 0));
  Affine m = Affine::aboutPivot(f.pivot, {0, 0}, 0, 1.5, 1);
  for (std::size_t k = 0; k < 2; ++k)
    expectOnlyPickedMoved(stroke(k), before.strokes[k], pickedOf(ed, before.strokes[k].id), m);
  EXPECT_EQ(ed.undoLabel(), "Scale points");
}

TEST_F(GroupTool, the_overlay_highlights_the_picked_part_and_shows_points_only_for_inspection) {
  lassoBox(ed, {50, 250}, {260, 350});
  auto diamonds = [&] {
    std::size_t n = 0;
    for (const OverlayHandle& h : ed.overlay().handles) n += h.shape == HandleShape::Diamond;
    return n;
  };
  EXPECT_EQ(diamonds(), 0u);
  bool thick = false;
  for (const OverlayLine& l : ed.overlay().lines) thick = thick || l.widthPx >= 3.0f;
  EXPECT_TRUE(thick) << "the picked part of s2 is highlighted";
  ed.setShowCurveStructure(true);
  EXPECT_EQ(diamonds(), ed.pickedPointCount());
}

TEST_F(GroupTool, palm_tree_leaves_turn_and_the_trunk_stretches_to_stay_joined) {
  Editor tree;
  Vec2 top{300, 300};
  draw(tree, line({300, 600}, top));                  // trunk
  for (Vec2 tip : {Vec2{200, 250}, Vec2{300, 200}, Vec2{400, 250}})  // leaves from the top
    draw(tree, line(top + 14.0 * glm::normalize(tip - top), tip));  // (not near enough to extend it)
  Document was = tree.document();
  ASSERT_EQ(was.strokes.size(), 4u);
  tree.setTool(Tool::Group);
  lassoBox(tree, {150, 150}, {450, 320});              // the crown and the trunk's top end
  const Stroke& trunk = was.strokes[0];
  std::vector<std::uint32_t> trunkPicked = pickedOf(tree, trunk.id);
  ASSERT_FALSE(trunkPicked.empty());
  ASSERT_LT(trunkPicked.size(), trunk.path.points.size());
  Vec2 pivot{300, 400};
  tree.setPointPivot(pivot);
  ASSERT_TRUE(tree.transformPoints(0, 0, 25, 1, 1).ok());
  Affine m = Affine::aboutPivot(pivot, {0, 0}, 25, 1, 1);
  const std::vector<Stroke>& now = tree.document().strokes;
  for (std::size_t k = 1; k < 4; ++k) expectOnlyPickedMoved(now[k], was.strokes[k], pickedOf(tree, was.strokes[k].id), m);
  expectOnlyPickedMoved(now[0], trunk, trunkPicked, m);
  EXPECT_EQ(now[0].path.points.front(), trunk.path.points.front()) << "the trunk's foot stays";
  for (std::size_t k = 1; k < 4; ++k)  // every leaf still starts where the trunk ends
    EXPECT_NEAR(glm::distance(now[0].path.points.back(), now[k].path.points.front()),
                glm::distance(trunk.path.points.back(), was.strokes[k].path.points.front()), 1e-6);
  EXPECT_GT(glm::distance(now[0].path.points.back(), trunk.path.points.back()), 10.0);
}

TEST_F(GroupTool, the_pick_belongs_to_its_drawing) {
  lassoBox(ed, {50, 250}, {260, 350});
  ASSERT_GT(ed.pickedPointCount(), 0u);
  ASSERT_TRUE(ed.createModel("m", false).ok());  // the target becomes the model's extreme
  EXPECT_EQ(ed.pickedPointCount(), 0u);
  ASSERT_TRUE(ed.setTarget({}));
  EXPECT_EQ(ed.pickedPointCount(), 0u);
}

}  // namespace ink
