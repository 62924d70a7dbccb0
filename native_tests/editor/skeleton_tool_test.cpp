// The Bone tool on the canvas: bones dragged out of empty paper and out of joints, selected by
// a click, turned by their tail; each one undo step; nothing without a model extreme.
#include <algorithm>

#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "core/rig/forward_kinematics.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

constexpr double kTol = 1e-9;

const Skeleton& skeletonOf(const Editor& ed) { return ed.document().models.at(0).skeleton; }

Vec2 xy(const glm::dvec3& v) { return {v.x, v.y}; }

/// An editor with an empty model whose first extreme is the target, and the Bone tool on.
struct WithModel : Editor {
  WithModel() {
    EXPECT_TRUE(createModel("arm", false).ok());
    setTool(Tool::Bone);
  }
};

}  // namespace

TEST(BoneTool, drags_build_a_two_bone_arm_with_the_child_at_the_parents_tail) {
  WithModel ed;
  drag(ed, {100, 100}, {220, 100});   // upper arm, from empty paper
  drag(ed, {221, 102}, {220, 190});   // forearm, from the upper arm's tail (within 10 px)
  const Skeleton& sk = skeletonOf(ed);
  ASSERT_EQ(sk.bones.size(), 2u);
  const Bone& upper = sk.bones[0];
  const Bone& fore = sk.bones[1];
  EXPECT_EQ(upper.parentId, "");
  EXPECT_EQ(fore.parentId, upper.id);
  EXPECT_NEAR(upper.length, 120, kTol);
  EXPECT_NEAR(fore.length, 90, kTol);
  EXPECT_EQ(fore.head, (glm::dvec3{upper.length, 0, 0}));
  std::vector<BoneFrame> f = restFrames(sk);
  EXPECT_NEAR(glm::distance(xy(f[0].head), Vec2(100, 100)), 0, kTol);
  EXPECT_NEAR(glm::distance(xy(f[0].tail), Vec2(220, 100)), 0, kTol);
  EXPECT_NEAR(glm::distance(xy(f[1].head), xy(f[0].tail)), 0, kTol);
  EXPECT_NEAR(glm::distance(xy(f[1].tail), Vec2(220, 190)), 0, kTol);  // points straight down
  EXPECT_EQ(ed.selectedBone(), fore.id);
  EXPECT_EQ(ed.undoLabel(), "Add bone");
}

TEST(BoneTool, a_click_on_a_bone_selects_it_and_a_click_on_empty_paper_clears_it) {
  WithModel ed;
  drag(ed, {100, 100}, {300, 100});
  drag(ed, {100, 300}, {300, 300});
  const std::string first = skeletonOf(ed).bones[0].id;
  Document before = ed.document();
  tap(ed, {200, 104});  // 4 px off the first bone's middle
  EXPECT_EQ(ed.selectedBone(), first);
  tap(ed, {200, 200});
  EXPECT_EQ(ed.selectedBone(), "");
  EXPECT_EQ(ed.document(), before);  // selecting is not an edit
}

TEST(BoneTool, dragging_the_clicked_bones_tail_turns_it_sets_its_length_and_carries_its_child) {
  WithModel ed;
  drag(ed, {100, 100}, {200, 100});
  drag(ed, {200, 100}, {300, 100});
  tap(ed, {150, 100});  // choose the upper bone
  Document before = ed.document();
  const std::string upper = skeletonOf(ed).bones[0].id;
  ASSERT_EQ(ed.selectedBone(), upper);
  drag(ed, {200, 100}, {100, 250});  // its tail, to straight below the head, 150 px away
  const Skeleton& sk = skeletonOf(ed);
  ASSERT_EQ(sk.bones.size(), 2u);
  EXPECT_NEAR(sk.bones[0].length, 150, kTol);
  std::vector<BoneFrame> f = restFrames(sk);
  EXPECT_NEAR(glm::distance(xy(f[0].tail), Vec2(100, 250)), 0, kTol);
  EXPECT_NEAR(glm::distance(xy(f[1].head), xy(f[0].tail)), 0, kTol);  // the child rides along
  EXPECT_NEAR(glm::distance(xy(f[1].tail), Vec2(100, 350)), 0, 1e-6);  // turned with it
  EXPECT_EQ(ed.undoLabel(), "Turn bone");
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
}

TEST(BoneTool, a_drag_from_a_roots_head_starts_another_root_there) {
  WithModel ed;
  drag(ed, {100, 100}, {200, 100});
  drag(ed, {102, 99}, {100, 20});
  const Skeleton& sk = skeletonOf(ed);
  ASSERT_EQ(sk.bones.size(), 2u);
  EXPECT_EQ(sk.bones[1].parentId, "");
  EXPECT_EQ(sk.bones[1].head, (glm::dvec3{100, 100, 0}));
  EXPECT_NEAR(sk.bones[1].length, 80, kTol);
}

TEST(BoneTool, each_bone_is_one_undo_step_and_a_slip_adds_none) {
  WithModel ed;
  Document empty = ed.document();
  drag(ed, {100, 100}, {200, 100});
  Document one = ed.document();
  drag(ed, {200, 100}, {200, 200});
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), one);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), empty);
  ASSERT_TRUE(ed.redo());
  EXPECT_EQ(ed.document(), one);
  tap(ed, {400, 400});  // a tap on empty paper is no bone
  EXPECT_EQ(ed.document(), one);
}

TEST(BoneTool, on_the_sketch_layer_it_builds_nothing_and_says_why) {
  Editor ed;
  ed.setTool(Tool::Bone);
  Document before = ed.document();
  drag(ed, {100, 100}, {200, 100});
  EXPECT_EQ(ed.document(), before);
  EXPECT_NE(ed.lastToolMessage(), "");
}

TEST(BoneTool, the_overlay_shows_every_bone_and_its_joints_with_the_selected_one_highlighted) {
  WithModel ed;
  drag(ed, {100, 100}, {200, 100});
  drag(ed, {200, 100}, {200, 200});
  const Overlay& o = ed.overlay();
  // Each bone: a dark, wider outline of its tapered shape under the light shape itself.
  ASSERT_EQ(o.lines.size(), 4u);
  auto brightness = [](Rgba c) { return c.r + c.g + c.b; };
  for (std::size_t b = 0; b < 2; ++b) {
    const OverlayLine &outline = o.lines[2 * b], &bone = o.lines[2 * b + 1];
    EXPECT_EQ(outline.points, bone.points);
    EXPECT_EQ(bone.points.size(), 4u) << "a tapered diamond from head to tail";
    EXPECT_TRUE(bone.closed);
    EXPECT_GE(outline.widthPx, bone.widthPx + 4.0f);
    EXPECT_LT(brightness(outline.color), 0.5f);
    EXPECT_GT(brightness(bone.color), brightness(outline.color) + 1.2f);
  }
  // Joints: a coloured ring on a larger dark disc at each head and tail.
  std::size_t rings = 0, discs = 0;
  for (const OverlayHandle& h : o.handles) {
    if (h.shape != HandleShape::Circle) continue;
    (brightness(h.color) < 0.5f ? discs : rings) += 1;
  }
  EXPECT_EQ(rings, 4u);
  EXPECT_EQ(discs, 4u);
  EXPECT_FALSE(o.lines[1].color == o.lines[3].color);  // the new (selected) bone stands out
  EXPECT_GT(o.lines[3].widthPx, o.lines[1].widthPx);
}

TEST(BoneTool, show_weights_colours_each_bound_control_point_by_its_second_bone) {
  WithModel ed;
  ed.setTool(Tool::Pen);
  draw(ed, line({100, 100}, {300, 100}));
  const std::string model = ed.target().modelId;
  const std::string part = ed.addPart(model, "arm").value();
  ed.selectAll();
  ASSERT_TRUE(ed.assignSelectionToPart(part).ok());
  const std::string upper = ed.addBone(model, "", {100, 100}, {200, 100}, "upper").value();
  const std::string fore = ed.addBone(model, upper, {0, 0}, {300, 100}, "fore").value();
  ASSERT_TRUE(ed.bindToBone(model, part, "", upper).ok());
  // All on the upper bone at its head, all on the forearm from its tail on.
  ASSERT_TRUE(ed.setBindingWeights(model, part, "", fore, {{0, 1, 0}, {1, 0, 1}}).ok());
  ed.setTool(Tool::Bone);
  std::size_t bare = ed.overlay().handles.size();
  ed.setShowWeights(true);
  ASSERT_TRUE(ed.showWeights());
  const Overlay& o = ed.overlay();
  const std::vector<Vec2>& points = ed.targetCurves().at(0).path.points;
  ASSERT_EQ(o.handles.size(), bare + points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const OverlayHandle& h = o.handles[k];
    EXPECT_EQ(h.at, points[k]);
    const double second = std::clamp((points[k].x - 100) / 100, 0.0, 1.0);
    EXPECT_NEAR(h.color.r - h.color.b, -0.9 + 1.75 * second, 1e-5) << k;  // blue -> red
  }
}

}  // namespace ink
