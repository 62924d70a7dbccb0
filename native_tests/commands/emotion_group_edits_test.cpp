// Emotion groups as commands: made from an instance's values at a frame, renamed, deleted and
// applied with an amount, each one undo step that reverts exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/anim/track_property.hpp"
#include "core/commands/channel_ops.hpp"
#include "core/commands/emotion_group_edits.hpp"
#include "core/commands/scene_edits.hpp"
#include "core/doc/history.hpp"
#include "native_tests/support/three_emotion_face.hpp"

namespace ink {

namespace {

/// Keys `channelId` of i1 at `frame` to `value` (committed).
void key(Document& doc, History& h, const std::string& channelId, double frame, double value,
         KeyInterpolation kind = KeyInterpolation::Linear) {
  Key k;
  k.frame = frame;
  k.value = value;
  k.interpolation = kind;
  EditPlan p = planSetKey(doc, TrackTarget{"i1", channelProperty(channelId)}, k);
  ASSERT_TRUE(p) << p.error();
  h.commit(doc, std::move(p.value().edit));
}

const Key* keyAt(const Document& doc, const std::string& channelId, double frame) {
  const Track* t = doc.timeline.find(TrackTarget{"i1", channelProperty(channelId)});
  if (!t) return nullptr;
  for (const Key& k : t->keys)
    if (k.frame == frame) return &k;
  return nullptr;
}

/// A face whose instance smiles 70 %, raises its brows 40 % and squints 30 % at frame 0.
Document cheekyAtZero(History& h) {
  Document doc = test::threeEmotionFaceScene();
  key(doc, h, "c1", 0, 70);
  key(doc, h, "c2", 0, 40);
  key(doc, h, "c3", 0, 30);
  return doc;
}

std::string commitNew(Document& doc, History& h, double frame, const std::string& name) {
  EditPlan p = planNewEmotionGroup(doc, "i1", frame, name);
  EXPECT_TRUE(p) << p.error();
  if (!p) return {};
  h.commit(doc, std::move(p.value().edit));
  return p.value().id;
}

}  // namespace

TEST(EmotionGroupEdits, a_new_group_holds_the_instances_emotion_values_at_the_frame) {
  History h;
  Document doc = cheekyAtZero(h);
  key(doc, h, "c4", 0, 1);  // the jaw, a channel of the whole model, is no emotion
  key(doc, h, "c2", 10, 0);
  const Document before = doc;
  const std::string id = commitNew(doc, h, 5, "cheeky");
  ASSERT_EQ(doc.models[0].emotionGroups.size(), 1u);
  const EmotionGroup& g = doc.models[0].emotionGroups[0];
  EXPECT_EQ(g.id, id);
  EXPECT_EQ(g.name, "cheeky");
  // At frame 5 the brows are half way down from 40 % to 0 %.
  ASSERT_EQ(g.members.size(), 3u);
  EXPECT_EQ(g.members[0], (EmotionDegree{"c1", 70}));
  EXPECT_EQ(g.members[1], (EmotionDegree{"c2", 20}));
  EXPECT_EQ(g.members[2], (EmotionDegree{"c3", 30}));
  EXPECT_EQ(h.undoLabel(), "New emotion group");
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, before);
}

TEST(EmotionGroupEdits, values_of_an_unkeyed_instance_count_too_and_neutral_ones_stay_out) {
  History h;
  Document doc = test::threeEmotionFaceScene();
  writeProperty(doc.scene.instances[0], TrackProperty{PropertyKind::Channel, "c3"}, 55);
  commitNew(doc, h, 0, "squinty");
  ASSERT_EQ(doc.models[0].emotionGroups.size(), 1u);
  EXPECT_EQ(doc.models[0].emotionGroups[0].members, (std::vector<EmotionDegree>{{"c3", 55}}));
}

TEST(EmotionGroupEdits, a_new_group_is_refused_when_no_emotion_channel_is_above_0) {
  History h;
  Document doc = test::threeEmotionFaceScene();
  key(doc, h, "c4", 0, 1);
  const Document before = doc;
  EditPlan p = planNewEmotionGroup(doc, "i1", 0, "blank");
  ASSERT_FALSE(p);
  EXPECT_NE(p.error().find("no emotion channel of i1 is above 0 % at frame 0"), std::string::npos) << p.error();
  EXPECT_EQ(doc, before);
}

TEST(EmotionGroupEdits, a_new_group_is_refused_on_a_model_without_emotion_channels) {
  Document doc;
  doc.models.push_back(makeDocumentModel("m1", "ball"));
  doc.scene.instances.push_back(Instance{});
  doc.scene.instances[0].id = "i1";
  doc.scene.instances[0].modelId = "m1";
  EditPlan p = planNewEmotionGroup(doc, "i1", 0, "x");
  ASSERT_FALSE(p);
  EXPECT_NE(p.error().find("has no emotion channels"), std::string::npos) << p.error();
}

TEST(EmotionGroupEdits, bad_instances_frames_and_names_are_refused) {
  History h;
  Document doc = cheekyAtZero(h);
  EXPECT_NE(planNewEmotionGroup(doc, "i9", 0, "x").error().find("no instance i9"), std::string::npos);
  EXPECT_NE(planNewEmotionGroup(doc, "i1", std::nan(""), "x").error().find("frame"), std::string::npos);
  EXPECT_NE(planNewEmotionGroup(doc, "i1", -1, "x").error().find("frame"), std::string::npos);
  EXPECT_EQ(planNewEmotionGroup(doc, "i1", 0, "").error(), "an emotion group needs a name");
  EXPECT_NE(planNewEmotionGroup(doc, "i1", 0, std::string(5000, 'x')).error().find("at most"), std::string::npos);
}

TEST(EmotionGroupEdits, rename_and_delete_are_one_undo_step_each) {
  History h;
  Document doc = cheekyAtZero(h);
  const std::string id = commitNew(doc, h, 0, "cheeky");
  const Document made = doc;
  EditPlan r = planRenameEmotionGroup(doc, "m1", id, "impish");
  ASSERT_TRUE(r) << r.error();
  h.commit(doc, std::move(r.value().edit));
  EXPECT_EQ(doc.models[0].emotionGroups[0].name, "impish");
  EXPECT_EQ(doc.models[0].emotionGroups[0].members, made.models[0].emotionGroups[0].members);
  const Document renamed = doc;
  EditPlan d = planDeleteEmotionGroup(doc, "m1", id);
  ASSERT_TRUE(d) << d.error();
  h.commit(doc, std::move(d.value().edit));
  EXPECT_TRUE(doc.models[0].emotionGroups.empty());
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, renamed);
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, made);
}

TEST(EmotionGroupEdits, rename_and_delete_refuse_what_is_not_there) {
  History h;
  Document doc = cheekyAtZero(h);
  const std::string id = commitNew(doc, h, 0, "cheeky");
  EXPECT_EQ(planRenameEmotionGroup(doc, "m1", id, "").error(), "an emotion group needs a name");
  EXPECT_NE(planRenameEmotionGroup(doc, "m1", "g99", "x").error().find("no emotion group g99"), std::string::npos);
  EXPECT_NE(planRenameEmotionGroup(doc, "m7", id, "x").error().find("no model m7"), std::string::npos);
  EXPECT_NE(planDeleteEmotionGroup(doc, "m1", "g99").error().find("no emotion group g99"), std::string::npos);
}

TEST(EmotionGroupEdits, applying_keys_every_member_at_degree_times_amount) {
  History h;
  Document doc = cheekyAtZero(h);
  const std::string id = commitNew(doc, h, 0, "cheeky");
  key(doc, h, "c4", 0, 1);
  const Document before = doc;
  EditPlan p = planApplyEmotionGroup(doc, "i1", id, 12, 50);
  ASSERT_TRUE(p) << p.error();
  h.commit(doc, std::move(p.value().edit));
  EXPECT_EQ(h.undoLabel(), "Apply emotion group");
  ASSERT_TRUE(keyAt(doc, "c1", 12) && keyAt(doc, "c2", 12) && keyAt(doc, "c3", 12));
  EXPECT_EQ(keyAt(doc, "c1", 12)->value, 35);
  EXPECT_EQ(keyAt(doc, "c2", 12)->value, 20);
  EXPECT_EQ(keyAt(doc, "c3", 12)->value, 15);
  EXPECT_EQ(keyAt(doc, "c4", 12), nullptr);  // not a member: left as it was
  EXPECT_EQ(keyAt(doc, "c1", 0)->value, 70);  // the other keys stay
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, before);
}

TEST(EmotionGroupEdits, applying_again_replaces_those_keys_and_keeps_their_interpolation) {
  History h;
  Document doc = cheekyAtZero(h);
  const std::string id = commitNew(doc, h, 0, "cheeky");
  key(doc, h, "c1", 12, 5, KeyInterpolation::EaseInOut);
  for (double amount : {50.0, 100.0, 0.0}) {
    EditPlan p = planApplyEmotionGroup(doc, "i1", id, 12, amount);
    ASSERT_TRUE(p) << p.error();
    h.commit(doc, std::move(p.value().edit));
  }
  const Track* smile = doc.timeline.find(TrackTarget{"i1", channelProperty("c1")});
  ASSERT_NE(smile, nullptr);
  EXPECT_EQ(smile->keys.size(), 2u);  // frames 0 and 12, never two at 12
  EXPECT_EQ(keyAt(doc, "c1", 12)->value, 0);
  EXPECT_EQ(keyAt(doc, "c1", 12)->interpolation, KeyInterpolation::EaseInOut);
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(keyAt(doc, "c1", 12)->value, 70);
  EXPECT_EQ(keyAt(doc, "c3", 12)->value, 30);
}

TEST(EmotionGroupEdits, applying_on_an_instance_without_keys_makes_its_tracks) {
  History h;
  Document doc = test::threeEmotionFaceScene();
  doc.models[0].emotionGroups.push_back({"g1", "sulky", {{"c2", 80}}});
  EditPlan p = planApplyEmotionGroup(doc, "i1", "g1", 3, 25);
  ASSERT_TRUE(p) << p.error();
  h.commit(doc, std::move(p.value().edit));
  ASSERT_EQ(doc.timeline.tracks.size(), 1u);
  EXPECT_EQ(doc.timeline.tracks[0].target, (TrackTarget{"i1", "channel:c2"}));
  EXPECT_EQ(keyAt(doc, "c2", 3)->value, 20);
}

TEST(EmotionGroupEdits, applying_refuses_bad_amounts_frames_groups_and_empty_groups) {
  Document doc = test::threeEmotionFaceScene();
  doc.models[0].emotionGroups.push_back({"g1", "sulky", {{"c2", 80}}});
  doc.models[0].emotionGroups.push_back({"g2", "emptied", {}});
  for (double bad : {-1.0, 100.5, std::nan(""), std::numeric_limits<double>::infinity()})
    EXPECT_EQ(planApplyEmotionGroup(doc, "i1", "g1", 0, bad).error(), "the amount is 0 to 100 %") << bad;
  EXPECT_NE(planApplyEmotionGroup(doc, "i1", "g1", -3, 50).error().find("frame"), std::string::npos);
  EXPECT_NE(planApplyEmotionGroup(doc, "i1", "g7", 0, 50).error().find("no emotion group g7"), std::string::npos);
  EXPECT_NE(planApplyEmotionGroup(doc, "i4", "g1", 0, 50).error().find("no instance i4"), std::string::npos);
  EXPECT_NE(planApplyEmotionGroup(doc, "i1", "g2", 0, 50).error().find("no channels left"), std::string::npos);
}

TEST(EmotionGroupEdits, removing_a_channel_takes_it_out_of_the_groups) {
  Document doc = test::threeEmotionFaceScene();
  doc.models[0].emotionGroups.push_back({"g1", "cheeky", {{"c1", 70}, {"c2", 40}}});
  StepsPlan p = planRemoveChannel(doc.models[0], "c2");
  ASSERT_TRUE(p) << p.error();
  ASSERT_TRUE(applySteps(doc.models, p.value()));
  EXPECT_EQ(doc.models[0].emotionGroups[0].members, (std::vector<EmotionDegree>{{"c1", 70}}));
}

}  // namespace ink
