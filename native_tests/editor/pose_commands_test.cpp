// Posing through the Editor's commands: keys per bone at a frame read back, limits clamp,
// poses copy and paste between frames, IK reaches, extremes drawn for a bound part. Each one
// undo step back to the exact document.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"
#include "native_tests/editor/screen_bones.hpp"

namespace ink {

using namespace ink::test;

namespace {

/// A two-bone arm (shoulder at (100,100), upper arm 100 px right, forearm 80 px down) on a
/// model with one part bound to the forearm, and an instance at the scene origin seen by the
/// camera at rest (model px = scene px on the screen).
struct Posed {
  Editor ed;
  std::string model, part, upper, fore, instance;
  Posed() {
    model = ed.createModel("arm", false).value();
    draw(ed, line({200, 100}, {200, 180}));
    part = ed.addPart(model, "forearm").value();
    ed.selectAll();
    EXPECT_TRUE(ed.assignSelectionToPart(part).ok());
    upper = ed.addBone(model, "", {100, 100}, {200, 100}, "upper").value();
    fore = ed.addBone(model, upper, {0, 0}, {200, 180}, "fore").value();
    EXPECT_TRUE(ed.bindToBone(model, part, "", fore).ok());
    instance = ed.addInstance(model, {0, 0, 0}, {}).value();
  }
  /// Where the frame evaluation puts the bone's tail on the screen at `frame`.
  Vec2 tailOf(const std::string& bone, double frame) const { return screenBoneAt(ed.document(), bone, frame).tail; }
};

}  // namespace

TEST(PoseCommands, pose_bone_keys_the_three_angles_at_the_frame_and_reads_them_back) {
  Posed p;
  Document before = p.ed.document();
  auto r = p.ed.poseBone(p.instance, p.fore, {20, -10, 35}, 12, KeyInterpolation::EaseInOut);
  ASSERT_TRUE(r.ok()) << r.error();
  const Timeline& tl = p.ed.document().timeline;
  for (const char* axis : {"yaw", "pitch", "roll"}) {
    const Track* t = tl.find({p.instance, "bone:" + p.fore + "." + axis});
    ASSERT_NE(t, nullptr) << axis;
    ASSERT_EQ(t->keys.size(), 1u);
    EXPECT_EQ(t->keys[0].frame, 12);
    EXPECT_EQ(t->keys[0].interpolation, KeyInterpolation::EaseInOut);
  }
  auto a = p.ed.bonePoseAt(p.instance, p.fore, 12);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->yaw, 20);
  EXPECT_EQ(a->pitch, -10);
  EXPECT_EQ(a->roll, 35);
  auto rest = p.ed.bonePoseAt(p.instance, p.upper, 12);
  ASSERT_TRUE(rest);
  EXPECT_EQ(rest->roll, 0);
  EXPECT_FALSE(p.ed.bonePoseAt(p.instance, "b999", 12));
  EXPECT_FALSE(p.ed.bonePoseAt("i999", p.fore, 12));
  EXPECT_EQ(p.ed.undoLabel(), "Pose bone");
  ASSERT_TRUE(p.ed.undo());
  EXPECT_EQ(p.ed.document(), before);
}

TEST(PoseCommands, posing_is_clamped_to_the_joint_limits) {
  Posed p;
  JointLimits elbow;
  elbow.on = true;
  elbow.minRoll = 0, elbow.maxRoll = 120;
  elbow.minYaw = -10, elbow.maxYaw = 10;
  ASSERT_TRUE(p.ed.setBoneLimits(p.model, p.fore, elbow).ok());
  ASSERT_TRUE(p.ed.poseBone(p.instance, p.fore, {45, 0, -30}, 0).ok());
  auto a = p.ed.bonePoseAt(p.instance, p.fore, 0);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->yaw, 10);
  EXPECT_EQ(a->roll, 0);
}

TEST(PoseCommands, refusals_change_nothing) {
  Posed p;
  Document before = p.ed.document();
  EXPECT_FALSE(p.ed.poseBone(p.instance, "b999", {}, 0).ok());
  EXPECT_FALSE(p.ed.poseBone("i999", p.fore, {}, 0).ok());
  EXPECT_FALSE(p.ed.poseBone(p.instance, p.fore, {NAN, 0, 0}, 0).ok());
  EXPECT_FALSE(p.ed.poseBone(p.instance, p.fore, {}, -1).ok());
  EXPECT_FALSE(p.ed.pastePose(p.instance, {{"b999", 1, 2, 3}}, 0).ok());
  EXPECT_FALSE(p.ed.reachFor(p.instance, "b999", 2, {0, 0}, 0).ok());
  EXPECT_EQ(p.ed.document(), before);
}

TEST(PoseCommands, a_pose_copied_at_one_frame_pastes_at_another_in_one_step) {
  Posed p;
  ASSERT_TRUE(p.ed.poseBone(p.instance, p.upper, {0, 0, -20}, 5).ok());
  ASSERT_TRUE(p.ed.poseBone(p.instance, p.fore, {30, 0, 60}, 5).ok());
  std::vector<BonePose> copied = p.ed.poseAt(p.instance, 5);
  ASSERT_EQ(copied.size(), 2u);
  EXPECT_EQ(copied[1], (BonePose{p.fore, 30, 0, 60}));
  ASSERT_TRUE(p.ed.poseBone(p.instance, p.fore, {0, 0, 0}, 30).ok());
  Document before = p.ed.document();
  ASSERT_TRUE(p.ed.pastePose(p.instance, copied, 30).ok());
  EXPECT_EQ(p.ed.poseAt(p.instance, 30), copied);
  EXPECT_EQ(p.ed.undoLabel(), "Paste pose");
  ASSERT_TRUE(p.ed.undo());
  EXPECT_EQ(p.ed.document(), before);
}

TEST(PoseCommands, reach_for_brings_the_two_bone_chains_end_to_the_target) {
  Posed p;
  const Vec2 target{150, 200};  // reachable: 112 px from the shoulder, the arm spans 180
  Document before = p.ed.document();
  auto r = p.ed.reachFor(p.instance, p.fore, 2, target, 0);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_LT(glm::distance(p.tailOf(p.fore, 0), target), 0.05);
  ASSERT_TRUE(p.ed.undo());
  EXPECT_EQ(p.ed.document(), before);
}

TEST(PoseCommands, reach_for_a_point_out_of_reach_points_the_chain_at_it) {
  Posed p;
  ASSERT_TRUE(p.ed.reachFor(p.instance, p.fore, 2, {100, 500}, 0).ok());
  const Vec2 tail = p.tailOf(p.fore, 0);
  EXPECT_NEAR(glm::distance(tail, Vec2(100, 100)), 180, 0.05);  // straight
  EXPECT_NEAR(tail.x, 100, 0.05);                                // towards the target
}

TEST(PoseCommands, flip_bend_turns_the_elbow_round_and_keeps_the_hand_where_it_is) {
  Posed p;
  // The elbow at (200, 100) is above the shoulder-hand line, (100,100) to (200,180).
  auto side = [&](double frame) {  // > 0: the elbow right of the line from shoulder to hand
    const Vec2 shoulder{100, 100}, elbow = p.tailOf(p.upper, frame), hand = p.tailOf(p.fore, frame);
    const Vec2 d = hand - shoulder, e = elbow - shoulder;
    return d.x * e.y - d.y * e.x;
  };
  const double before = side(4);
  const Vec2 hand = p.tailOf(p.fore, 4);
  Document doc = p.ed.document();
  auto r = p.ed.flipBend(p.instance, p.fore, 4);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_LT(glm::distance(p.tailOf(p.fore, 4), hand), 0.01) << "the hand stays";
  EXPECT_LT(before * side(4), 0) << "the elbow is on the other side of the line";
  EXPECT_NEAR(std::abs(side(4)), std::abs(before), 0.05) << "mirrored, as far from the line";
  EXPECT_EQ(p.ed.undoLabel(), "Flip bend");
  // Flipped again it bends as it did.
  ASSERT_TRUE(p.ed.flipBend(p.instance, p.fore, 4).ok());
  EXPECT_NEAR(side(4), before, 0.05);
  ASSERT_TRUE(p.ed.undo());
  ASSERT_TRUE(p.ed.undo());
  EXPECT_EQ(p.ed.document(), doc);
  // A root bone has no limb to bend; nothing changes.
  auto root = p.ed.flipBend(p.instance, p.upper, 4);
  EXPECT_FALSE(root.ok());
  EXPECT_NE(root.error().find("no parent"), std::string::npos) << root.error();
  EXPECT_FALSE(p.ed.flipBend(p.instance, "b999", 4).ok());
  EXPECT_FALSE(p.ed.flipBend("i999", p.fore, 4).ok());
  EXPECT_EQ(p.ed.document(), doc);
}

TEST(PoseCommands, a_part_extreme_is_drawn_at_the_coords_its_bone_gives_the_part) {
  Posed p;
  ASSERT_TRUE(p.ed.poseBone(p.instance, p.fore, {40, 0, 0}, 0).ok());
  Document before = p.ed.document();
  auto r = p.ed.createPartExtreme(p.instance, p.part, 0);
  ASSERT_TRUE(r.ok()) << r.error();
  const DocumentModel& m = p.ed.document().models.at(0);
  ASSERT_EQ(m.extremes.size(), 2u);
  const Extreme& e = m.extremes[1];
  EXPECT_EQ(e.id, r.value());
  ASSERT_EQ(e.partCoords.size(), 1u);
  EXPECT_EQ(e.partCoords[0].partId, p.part);
  EXPECT_EQ(e.partCoords[0].coords, e.coords);
  EXPECT_NE(e.coords, m.extremes[0].coords);  // the bone turned the part away from the front view
  EXPECT_EQ(e.curves, m.extremes[0].curves);
  EXPECT_EQ(p.ed.target(), (DrawingRef{m.id, e.id}));
  Document made = p.ed.document();
  EXPECT_FALSE(p.ed.createPartExtreme(p.instance, p.part, 0).ok());  // already one there
  EXPECT_FALSE(p.ed.createPartExtreme(p.instance, "p999", 0).ok());
  EXPECT_EQ(p.ed.document(), made);
  ASSERT_TRUE(p.ed.undo());
  EXPECT_EQ(p.ed.document(), before);
}

}  // namespace ink
