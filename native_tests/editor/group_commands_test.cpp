// Named groups through the Editor: saving a pick, restoring it (in any extreme of a model),
// exclusive membership, the hierarchy (a parent's transform carries its children; no loops),
// every change one undo step.
#include <gtest/gtest.h>

#include "core/geom/affine.hpp"
#include "native_tests/editor/group_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

/// An arm drawn as three strokes with gaps at the joints: upper arm, forearm, hand.
class Arm : public ::testing::Test {
 protected:
  void SetUp() override {
    draw(ed, line({100, 100}, {190, 100}));
    draw(ed, line({210, 100}, {290, 100}));
    draw(ed, line({310, 100}, {350, 100}));
    ASSERT_EQ(ed.document().strokes.size(), 3u);
    ed.setTool(Tool::Group);
    upper = saved("upper arm", {90, 80}, {195, 120}, {100, 100});
    fore = saved("forearm", {205, 80}, {295, 120}, {200, 100});
    hand = saved("hand", {305, 80}, {360, 120}, {300, 100});
    before = ed.document();
  }
  std::string saved(const char* name, Vec2 a, Vec2 b, Vec2 anchor) {
    lassoBox(ed, a, b);
    ed.setPointPivot(anchor);
    auto r = ed.saveGroup(name, false);
    EXPECT_TRUE(r.ok()) << r.error();
    return r.value();
  }
  const Stroke& stroke(std::size_t i) const { return ed.document().strokes.at(i); }
  Editor ed;
  std::string upper, fore, hand;
  Document before;
};

void expectAllMoved(const Stroke& now, const Stroke& was, const Affine& m) {
  ASSERT_EQ(now.path.points.size(), was.path.points.size());
  for (std::size_t i = 0; i < now.path.points.size(); ++i) {
    Vec2 want = m(was.path.points[i]);
    EXPECT_NEAR(now.path.points[i].x, want.x, 1e-6);
    EXPECT_NEAR(now.path.points[i].y, want.y, 1e-6);
  }
}

}  // namespace

TEST_F(Arm, saved_groups_are_listed_and_restore_their_points_with_the_anchor_as_pivot) {
  ASSERT_EQ(ed.groups().size(), 3u);
  EXPECT_EQ(ed.groups()[1].name, "forearm");
  EXPECT_EQ(ed.groups()[1].anchor, Vec2(200, 100));
  ed.clearPointPick();
  ASSERT_TRUE(ed.restoreGroup(fore).ok());
  EXPECT_EQ(ed.restoredGroup(), fore);
  EXPECT_EQ(pickedOf(ed, stroke(1).id).size(), stroke(1).path.points.size());
  EXPECT_TRUE(pickedOf(ed, stroke(0).id).empty());
  EXPECT_EQ(ed.pointPivot(), Vec2(200, 100));
  EXPECT_FALSE(ed.restoreGroup("g999").ok());
}

TEST_F(Arm, turning_the_upper_arm_carries_the_forearm_and_the_hand) {
  ASSERT_TRUE(ed.setGroupParent(fore, upper).ok());
  ASSERT_TRUE(ed.setGroupParent(hand, fore).ok());
  ASSERT_TRUE(ed.restoreGroup(upper).ok());
  ASSERT_TRUE(ed.transformPoints(0, 0, 90, 1, 1).ok());
  Affine m = Affine::aboutPivot({100, 100}, {0, 0}, 90, 1, 1);
  for (std::size_t k = 0; k < 3; ++k) expectAllMoved(stroke(k), before.strokes[k], m);
  // The joints' anchors went with them, so the forearm now turns about the moved elbow.
  ASSERT_TRUE(ed.restoreGroup(fore).ok());
  EXPECT_NEAR(ed.pointPivot().x, m({200, 100}).x, 1e-9);
  EXPECT_NEAR(ed.pointPivot().y, m({200, 100}).y, 1e-9);
  Document turned = ed.document();
  ASSERT_TRUE(ed.transformPoints(0, 0, -90, 1, 1).ok());
  Affine back = Affine::aboutPivot(m({200, 100}), {0, 0}, -90, 1, 1);
  expectAllMoved(stroke(0), turned.strokes[0], Affine{});
  for (std::size_t k = 1; k < 3; ++k) expectAllMoved(stroke(k), turned.strokes[k], back);
}

TEST_F(Arm, a_transform_without_the_hierarchy_moves_only_the_group) {
  ASSERT_TRUE(ed.restoreGroup(upper).ok());
  ASSERT_TRUE(ed.transformPoints(0, 0, 90, 1, 1).ok());
  EXPECT_EQ(stroke(1), before.strokes[1]);
  EXPECT_EQ(stroke(2), before.strokes[2]);
}

TEST_F(Arm, a_hierarchy_refuses_loops_and_changes_nothing) {
  ASSERT_TRUE(ed.setGroupParent(fore, upper).ok());
  ASSERT_TRUE(ed.setGroupParent(hand, fore).ok());
  Document linked = ed.document();
  auto r = ed.setGroupParent(upper, hand);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().find("loop"), std::string::npos) << r.error();
  EXPECT_FALSE(ed.setGroupParent(upper, upper).ok());
  EXPECT_FALSE(ed.setGroupParent(upper, "g999").ok());
  EXPECT_EQ(ed.document(), linked);
}

TEST_F(Arm, deleting_a_group_hangs_its_children_from_its_parent_and_undo_brings_it_back) {
  ASSERT_TRUE(ed.setGroupParent(fore, upper).ok());
  ASSERT_TRUE(ed.setGroupParent(hand, fore).ok());
  Document linked = ed.document();
  ASSERT_TRUE(ed.deleteGroup(fore).ok());
  ASSERT_EQ(ed.groups().size(), 2u);
  EXPECT_EQ(ed.groups()[1].id, hand);
  EXPECT_EQ(ed.groups()[1].parentId, upper);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), linked);
}

TEST_F(Arm, rename_and_anchor_are_undoable_and_refuse_bad_values) {
  ASSERT_TRUE(ed.renameGroup(hand, "fist").ok());
  EXPECT_EQ(ed.groups()[2].name, "fist");
  EXPECT_EQ(ed.undoLabel(), "Rename group");
  EXPECT_FALSE(ed.renameGroup(hand, "").ok());
  ASSERT_TRUE(ed.setGroupAnchor(hand, {320, 90}).ok());
  EXPECT_EQ(ed.groups()[2].anchor, Vec2(320, 90));
  EXPECT_FALSE(ed.setGroupAnchor(hand, {NAN, 0}).ok());
  ASSERT_TRUE(ed.undo());
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(ed.undo());
  EXPECT_TRUE(ed.document().groups.empty());
}

TEST_F(Arm, an_exclusive_group_takes_its_points_out_of_the_others) {
  // The forearm and the hand picked again together, exclusively: the old groups lose them.
  lassoBox(ed, {205, 80}, {360, 120});
  std::size_t picked = ed.pickedPointCount();
  auto r = ed.saveGroup("lower arm", true);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_FALSE(ed.restoreGroup(fore).ok()) << "the forearm has no point left";
  EXPECT_TRUE(ed.restoreGroup(upper).ok());
  ASSERT_TRUE(ed.restoreGroup(r.value()).ok());
  EXPECT_EQ(ed.pickedPointCount(), picked);
}

TEST_F(Arm, saving_needs_a_pick_and_a_name) {
  ed.clearPointPick();
  EXPECT_FALSE(ed.saveGroup("empty", false).ok());
  lassoBox(ed, {90, 80}, {195, 120});
  EXPECT_FALSE(ed.saveGroup("", false).ok());
  EXPECT_EQ(ed.document(), before);
}

TEST(GroupsInModels, a_group_saved_in_one_extreme_restores_in_another_and_edits_only_that_one) {
  Editor ed;
  auto m = ed.createModel("arm", false);
  ASSERT_TRUE(m.ok()) << m.error();
  std::string first = ed.target().extremeId;
  draw(ed, line({100, 100}, {190, 100}));
  draw(ed, line({210, 100}, {290, 100}));
  ed.setTool(Tool::Group);
  lassoBox(ed, {205, 80}, {295, 120});
  PointPick pick = ed.pointPick();
  auto g = ed.saveGroup("forearm", false);
  ASSERT_TRUE(g.ok()) << g.error();
  EXPECT_TRUE(ed.document().groups.empty()) << "model groups live in the model";
  ASSERT_EQ(ed.document().models[0].groups.size(), 1u);
  EXPECT_EQ(ed.undoLabel(), "Save group");

  auto e = ed.createExtreme(m.value(), {90, 0});
  ASSERT_TRUE(e.ok()) << e.error();
  EXPECT_EQ(ed.pickedPointCount(), 0u) << "a new target starts with no pick";
  ASSERT_EQ(ed.groups().size(), 1u);
  ASSERT_TRUE(ed.restoreGroup(g.value()).ok());
  EXPECT_EQ(ed.pointPick(), pick);
  const DocumentModel& model = ed.document().models[0];
  std::vector<Stroke> firstBefore = model.extremes[*model.extremeIndex(first)].curves;
  ASSERT_TRUE(ed.transformPoints(0, 40, 0, 1, 1).ok());
  const DocumentModel& after = ed.document().models[0];
  EXPECT_EQ(after.extremes[*after.extremeIndex(first)].curves, firstBefore);
  const std::vector<Stroke>& second = after.extremes[*after.extremeIndex(e.value())].curves;
  EXPECT_NEAR(second[1].path.points.front().y, 140, 1e-9);
  EXPECT_EQ(second[0].path.points, firstBefore[0].path.points);
}

}  // namespace ink
