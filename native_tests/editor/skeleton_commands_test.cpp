// The Editor's rest-skeleton commands: rename, delete (children keep their place), re-parent
// (cycles refused), bindings, weights, order overrides. Each undoes to the exact document;
// refusals change nothing.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "core/rig/forward_kinematics.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

const Skeleton& skeletonOf(const Editor& ed) { return ed.document().models.at(0).skeleton; }

/// A model with a part (two curves) and a chain of three bones: shoulder -> elbow -> wrist,
/// the forearm bent down and the hand bent back.
struct Arm {
  Editor ed;
  std::string model, part, upper, fore, hand, instance;
  Arm() {
    model = ed.createModel("arm", false).value();
    draw(ed, line({100, 100}, {200, 100}));
    draw(ed, line({200, 100}, {200, 200}));
    part = ed.addPart(model, "sleeve").value();
    ed.selectAll();
    EXPECT_TRUE(ed.assignSelectionToPart(part).ok());
    upper = ed.addBone(model, "", {100, 100}, {200, 100}, "upper").value();
    fore = ed.addBone(model, upper, {0, 0}, {200, 200}, "fore").value();
    hand = ed.addBone(model, fore, {0, 0}, {250, 230}, "hand").value();
    instance = ed.addInstance(model, {0, 0, 0}, {}).value();
  }
};

void expectSameWorld(const BoneFrame& a, const BoneFrame& b) {
  EXPECT_NEAR(glm::distance(a.head, b.head), 0, 1e-9);
  EXPECT_NEAR(glm::distance(a.tail, b.tail), 0, 1e-9);
  EXPECT_NEAR(std::abs(glm::dot(a.rotation, b.rotation)), 1, 1e-12);
}

}  // namespace

TEST(SkeletonCommands, add_bone_puts_a_child_at_its_parents_tail_whatever_head_is_given) {
  Arm a;
  const Skeleton& sk = skeletonOf(a.ed);
  ASSERT_EQ(sk.bones.size(), 3u);
  std::vector<BoneFrame> f = restFrames(sk);
  EXPECT_NEAR(glm::distance(f[1].head, f[0].tail), 0, 1e-9);
  EXPECT_NEAR(glm::distance(f[2].tail, glm::dvec3(250, 230, 0)), 0, 1e-9);
  EXPECT_NEAR(sk.bones[2].length, std::hypot(50, 30), 1e-9);
  EXPECT_EQ(a.ed.selectedBone(), a.hand);
}

TEST(SkeletonCommands, add_bone_refuses_a_missing_parent_and_a_bone_under_one_px) {
  Arm a;
  Document before = a.ed.document();
  EXPECT_FALSE(a.ed.addBone(a.model, "b999", {0, 0}, {10, 10}, "x").ok());
  auto tiny = a.ed.addBone(a.model, "", {5, 5}, {5.5, 5}, "x");
  EXPECT_FALSE(tiny.ok());
  EXPECT_NE(tiny.error(), "");
  EXPECT_FALSE(a.ed.addBone("m999", "", {0, 0}, {10, 10}, "x").ok());
  EXPECT_EQ(a.ed.document(), before);
}

TEST(SkeletonCommands, rename_checks_the_name_and_undoes_exactly) {
  Arm a;
  Document before = a.ed.document();
  ASSERT_TRUE(a.ed.renameBone(a.model, a.fore, "forearm").ok());
  EXPECT_EQ(skeletonOf(a.ed).bones[1].name, "forearm");
  ASSERT_TRUE(a.ed.undo());
  EXPECT_EQ(a.ed.document(), before);
  EXPECT_FALSE(a.ed.renameBone(a.model, a.fore, "").ok());
  EXPECT_FALSE(a.ed.renameBone(a.model, a.fore, std::string(5000, 'n')).ok());
  EXPECT_EQ(a.ed.document(), before);
}

TEST(SkeletonCommands, deleting_a_bone_rehangs_its_children_in_their_world_place_and_drops_its_keys) {
  Arm a;
  ASSERT_TRUE(a.ed.bindToBone(a.model, a.part, "", a.fore).ok());
  ASSERT_TRUE(a.ed.poseBone(a.instance, a.fore, {10, 0, 20}, 5).ok());
  ASSERT_TRUE(a.ed.poseBone(a.instance, a.hand, {0, 0, 15}, 5).ok());
  Document before = a.ed.document();
  std::vector<BoneFrame> was = restFrames(skeletonOf(a.ed));
  ASSERT_TRUE(a.ed.deleteBone(a.model, a.fore).ok());
  const Skeleton& sk = skeletonOf(a.ed);
  ASSERT_EQ(sk.bones.size(), 2u);
  EXPECT_EQ(sk.bones[1].id, a.hand);
  EXPECT_EQ(sk.bones[1].parentId, a.upper);
  std::vector<BoneFrame> now = restFrames(sk);
  expectSameWorld(now[0], was[0]);
  expectSameWorld(now[1], was[2]);
  EXPECT_TRUE(sk.bindings.empty());
  for (const Track& t : a.ed.document().timeline.tracks)
    EXPECT_EQ(t.target.property.find("bone:" + a.fore + "."), std::string::npos) << t.target.property;
  EXPECT_EQ(a.ed.document().timeline.tracks.size(), 3u);  // the hand's keys stay
  ASSERT_TRUE(a.ed.undo());
  EXPECT_EQ(a.ed.document(), before);
}

TEST(SkeletonCommands, reparenting_keeps_the_world_rest_place_and_refuses_a_cycle) {
  Arm a;
  std::vector<BoneFrame> was = restFrames(skeletonOf(a.ed));
  Document before = a.ed.document();
  auto cycle = a.ed.setBoneParent(a.model, a.upper, a.hand);
  EXPECT_FALSE(cycle.ok());
  EXPECT_NE(cycle.error(), "");
  EXPECT_FALSE(a.ed.setBoneParent(a.model, a.upper, a.upper).ok());
  EXPECT_EQ(a.ed.document(), before);
  ASSERT_TRUE(a.ed.setBoneParent(a.model, a.hand, "").ok());  // the hand becomes a root
  const Skeleton& sk = skeletonOf(a.ed);
  std::size_t h = sk.boneIndex(a.hand);
  EXPECT_EQ(sk.bones[h].parentId, "");
  expectSameWorld(restFrames(sk)[h], was[2]);
  ASSERT_TRUE(a.ed.setBoneParent(a.model, a.hand, a.upper).ok());
  expectSameWorld(restFrames(skeletonOf(a.ed))[skeletonOf(a.ed).boneIndex(a.hand)], was[2]);
  ASSERT_TRUE(a.ed.undo());
  ASSERT_TRUE(a.ed.undo());
  EXPECT_EQ(a.ed.document(), before);
}

TEST(SkeletonCommands, reparenting_under_a_later_bone_keeps_parents_first) {
  Arm a;
  std::string other = a.ed.addBone(a.model, "", {400, 100}, {500, 100}, "prop").value();
  ASSERT_TRUE(a.ed.setBoneParent(a.model, a.upper, other).ok());
  const Skeleton& sk = skeletonOf(a.ed);
  for (std::size_t i = 0; i < sk.bones.size(); ++i)
    if (!sk.bones[i].parentId.empty()) EXPECT_LT(sk.boneIndex(sk.bones[i].parentId), i) << sk.bones[i].id;
}

TEST(SkeletonCommands, rest_and_limits_are_set_and_bad_values_refused) {
  Arm a;
  Document before = a.ed.document();
  ASSERT_TRUE(a.ed.setBoneRest(a.model, a.upper, 80, {0, 0, 90}).ok());
  std::vector<BoneFrame> f = restFrames(skeletonOf(a.ed));
  EXPECT_NEAR(glm::distance(f[0].tail, glm::dvec3(100, 180, 0)), 0, 1e-9);
  EXPECT_NEAR(glm::distance(f[1].head, f[0].tail), 0, 1e-9);  // the elbow follows the tail
  EXPECT_FALSE(a.ed.setBoneRest(a.model, a.upper, 0, {}).ok());
  EXPECT_FALSE(a.ed.setBoneRest(a.model, a.upper, 50, {NAN, 0, 0}).ok());
  JointLimits bad;
  bad.on = true;
  bad.minRoll = 10, bad.maxRoll = -10;
  EXPECT_FALSE(a.ed.setBoneLimits(a.model, a.fore, bad).ok());
  JointLimits ok;
  ok.on = true;
  ok.minRoll = -30, ok.maxRoll = 30;
  ASSERT_TRUE(a.ed.setBoneLimits(a.model, a.fore, ok).ok());
  EXPECT_EQ(skeletonOf(a.ed).bones[1].limits, ok);
  ASSERT_TRUE(a.ed.undo());
  ASSERT_TRUE(a.ed.undo());
  EXPECT_EQ(a.ed.document(), before);
}

TEST(SkeletonCommands, parts_and_curves_bind_rebind_and_unbind) {
  Arm a;
  Document before = a.ed.document();
  const std::string curve = a.ed.document().models[0].extremes[0].curves[0].id;
  ASSERT_TRUE(a.ed.bindToBone(a.model, a.part, "", a.upper).ok());
  ASSERT_TRUE(a.ed.bindToBone(a.model, a.part, "", a.fore).ok());  // replaces
  ASSERT_TRUE(a.ed.bindToBone(a.model, "", curve, a.hand).ok());
  const Skeleton& sk = skeletonOf(a.ed);
  ASSERT_EQ(sk.bindings.size(), 2u);
  EXPECT_EQ(sk.bindings[0].boneId, a.fore);
  EXPECT_EQ(sk.bindings[1].curveId, curve);
  Document bound = a.ed.document();
  EXPECT_FALSE(a.ed.bindToBone(a.model, a.part, curve, a.fore).ok());  // both
  EXPECT_FALSE(a.ed.bindToBone(a.model, "", "", a.fore).ok());         // neither
  EXPECT_FALSE(a.ed.bindToBone(a.model, "p999", "", a.fore).ok());     // missing part
  EXPECT_FALSE(a.ed.bindToBone(a.model, a.part, "", "b999").ok());     // missing bone
  EXPECT_EQ(a.ed.document(), bound);
  ASSERT_TRUE(a.ed.unbind(a.model, "", curve).ok());
  ASSERT_TRUE(a.ed.unbind(a.model, a.part, "").ok());
  EXPECT_FALSE(a.ed.unbind(a.model, a.part, "").ok());
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(a.ed.undo());
  EXPECT_EQ(a.ed.document(), before);
}

TEST(SkeletonCommands, weights_across_a_joint_are_checked_before_they_are_kept) {
  Arm a;
  ASSERT_TRUE(a.ed.bindToBone(a.model, a.part, "", a.fore).ok());
  Document bound = a.ed.document();
  std::vector<WeightKnot> elbow{{0, 0.5, 0.5}, {0.3, 1, 0}};
  ASSERT_TRUE(a.ed.setBindingWeights(a.model, a.part, "", a.upper, elbow).ok());
  EXPECT_EQ(skeletonOf(a.ed).bindings[0].weights, elbow);
  EXPECT_EQ(skeletonOf(a.ed).bindings[0].secondBoneId, a.upper);
  Document weighted = a.ed.document();
  EXPECT_FALSE(a.ed.setBindingWeights(a.model, a.part, "", a.upper, {{0, 0.7, 0.7}}).ok());   // sum 1.4
  EXPECT_FALSE(a.ed.setBindingWeights(a.model, a.part, "", a.upper, {{0, 1.5, -0.5}}).ok());  // negative
  EXPECT_FALSE(a.ed.setBindingWeights(a.model, a.part, "", a.upper, {{0.5, 1, 0}, {0.1, 1, 0}}).ok());
  EXPECT_FALSE(a.ed.setBindingWeights(a.model, a.part, "", a.upper, {{0, NAN, 1}}).ok());
  EXPECT_FALSE(a.ed.setBindingWeights(a.model, a.part, "", "b999", elbow).ok());
  EXPECT_EQ(a.ed.document(), weighted);
  ASSERT_TRUE(a.ed.setBindingWeights(a.model, a.part, "", "", {}).ok());  // rigid again
  EXPECT_TRUE(skeletonOf(a.ed).bindings[0].weights.empty());
  ASSERT_TRUE(a.ed.undo());
  ASSERT_TRUE(a.ed.undo());
  EXPECT_EQ(a.ed.document(), bound);
}

TEST(SkeletonCommands, order_overrides_are_added_checked_and_removed) {
  Arm a;
  std::string front = a.part, back = a.ed.addPart(a.model, "body").value();
  Document before = a.ed.document();
  OrderOverride o;
  o.kind = OrderOverrideKind::InFront;
  o.frontPart = front, o.backPart = back, o.from = 10, o.to = 20;
  auto r = a.ed.addOrderOverride(a.model, o);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(skeletonOf(a.ed).overrides.size(), 1u);
  EXPECT_EQ(skeletonOf(a.ed).overrides[0].id, r.value());
  EXPECT_EQ(r.value()[0], 'o');
  Document added = a.ed.document();
  OrderOverride missing = o;
  missing.backPart = "p999";
  EXPECT_FALSE(a.ed.addOrderOverride(a.model, missing).ok());
  OrderOverride extreme;
  extreme.kind = OrderOverrideKind::ExtremeOrder;
  extreme.extremeId = "e999";
  EXPECT_FALSE(a.ed.addOrderOverride(a.model, extreme).ok());
  EXPECT_EQ(a.ed.document(), added);
  ASSERT_TRUE(a.ed.removeOrderOverride(a.model, r.value()).ok());
  EXPECT_TRUE(skeletonOf(a.ed).overrides.empty());
  EXPECT_FALSE(a.ed.removeOrderOverride(a.model, r.value()).ok());
  ASSERT_TRUE(a.ed.undo());
  ASSERT_TRUE(a.ed.undo());
  EXPECT_EQ(a.ed.document(), before);
}

TEST(SkeletonCommands, the_selected_bone_is_forgotten_when_its_model_loses_it) {
  Arm a;
  a.ed.selectBone(a.hand);
  ASSERT_EQ(a.ed.selectedBone(), a.hand);
  ASSERT_TRUE(a.ed.deleteBone(a.model, a.hand).ok());
  EXPECT_EQ(a.ed.selectedBone(), "");
  a.ed.selectBone("b999");
  EXPECT_EQ(a.ed.selectedBone(), "");
}

}  // namespace ink
