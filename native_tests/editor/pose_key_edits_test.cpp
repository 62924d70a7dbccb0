// A bone's pose key on the timeline (its yaw, pitch and roll keys at one frame) is moved,
// deleted and re-eased as one edit: one undo restores all three tracks exactly, and a refusal
// leaves the document as it was.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

/// A one-bone model, an instance of it, and the bone posed at frames 0 and 10 with different
/// angles on each axis (so a track mixed up with another shows).
struct Keyed {
  Editor ed;
  std::string model, bone, instance;
  Keyed() {
    model = ed.createModel("arm", false).value();
    bone = ed.addBone(model, "", {100, 100}, {200, 100}, "upper").value();
    instance = ed.addInstance(model, {0, 0, 0}, {}).value();
    EXPECT_TRUE(ed.poseBone(instance, bone, {10, -20, 30}, 0).ok());
    EXPECT_TRUE(ed.poseBone(instance, bone, {40, 5, -60}, 10).ok());
  }
  const Track* track(const char* axis) const {
    return ed.document().timeline.find({instance, "bone:" + bone + "." + axis});
  }
  std::vector<double> framesOf(const char* axis) const {
    std::vector<double> f;
    if (const Track* t = track(axis))
      for (const Key& k : t->keys) f.push_back(k.frame);
    return f;
  }
};

constexpr const char* kAxes[] = {"yaw", "pitch", "roll"};

}  // namespace

TEST(PoseKeyEdits, moving_a_pose_key_retimes_all_three_tracks_and_one_undo_takes_it_back) {
  Keyed k;
  const Document before = k.ed.document();
  auto r = k.ed.moveBoneKey(k.instance, k.bone, 10, 24);
  ASSERT_TRUE(r.ok()) << r.error();
  for (const char* axis : kAxes) EXPECT_EQ(k.framesOf(axis), (std::vector<double>{0, 24})) << axis;
  auto moved = k.ed.bonePoseAt(k.instance, k.bone, 24);
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->yaw, 40);
  EXPECT_EQ(moved->pitch, 5);
  EXPECT_EQ(moved->roll, -60);
  EXPECT_EQ(k.ed.undoLabel(), "Move pose key");
  ASSERT_TRUE(k.ed.undo());
  EXPECT_EQ(k.ed.document(), before) << "one undo restores the three tracks";
  ASSERT_TRUE(k.ed.redo());
  EXPECT_EQ(k.framesOf("roll"), (std::vector<double>{0, 24}));
}

TEST(PoseKeyEdits, a_pose_key_keyed_on_some_tracks_only_moves_those) {
  Keyed k;
  ASSERT_TRUE(k.ed.setKey({k.instance, "bone:" + k.bone + ".yaw"}, Key{5, 22}).ok());
  ASSERT_TRUE(k.ed.moveBoneKey(k.instance, k.bone, 5, 7).ok());
  EXPECT_EQ(k.framesOf("yaw"), (std::vector<double>{0, 7, 10}));
  EXPECT_EQ(k.framesOf("pitch"), (std::vector<double>{0, 10}));
}

TEST(PoseKeyEdits, moving_onto_a_frame_where_any_track_has_a_key_is_refused_and_changes_nothing) {
  Keyed k;
  // Only the roll track is keyed at 15: the bone's row shows a diamond there already.
  ASSERT_TRUE(k.ed.setKey({k.instance, "bone:" + k.bone + ".roll"}, Key{15, 1}).ok());
  const Document before = k.ed.document();
  for (double to : {0.0, 15.0}) {
    auto r = k.ed.moveBoneKey(k.instance, k.bone, 10, to);
    EXPECT_FALSE(r.ok()) << to;
    EXPECT_NE(r.error().find("already has a pose key"), std::string::npos) << r.error();
    const std::string named = to == 0 ? " at frame 0" : " at frame 15";  // not "15.000000"
    EXPECT_TRUE(r.error().ends_with(named)) << r.error();
    EXPECT_EQ(k.ed.document(), before);
  }
  EXPECT_EQ(k.ed.moveBoneKey(k.instance, k.bone, 2.5, 4).error(), "bone " + k.bone + " has no pose key at frame 2.5");
  for (Result<> r : {k.ed.moveBoneKey(k.instance, k.bone, 3, 4), k.ed.moveBoneKey(k.instance, k.bone, 10, -1),
                       k.ed.moveBoneKey(k.instance, "b999", 10, 12), k.ed.moveBoneKey("i999", k.bone, 10, 12)}) {
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.error().empty());
  }
  EXPECT_EQ(k.ed.document(), before);
  EXPECT_EQ(k.ed.undoLabel(), "Key") << "refusals leave the undo history alone";
}

TEST(PoseKeyEdits, deleting_a_pose_key_removes_its_three_keys_in_one_undo_step) {
  Keyed k;
  const Document before = k.ed.document();
  ASSERT_TRUE(k.ed.deleteBoneKey(k.instance, k.bone, 10).ok());
  for (const char* axis : kAxes) EXPECT_EQ(k.framesOf(axis), (std::vector<double>{0})) << axis;
  ASSERT_TRUE(k.ed.deleteBoneKey(k.instance, k.bone, 0).ok());
  for (const char* axis : kAxes) EXPECT_EQ(k.track(axis), nullptr) << "a track without keys goes: " << axis;
  ASSERT_TRUE(k.ed.undo());
  ASSERT_TRUE(k.ed.undo());
  EXPECT_EQ(k.ed.document(), before);
  const Document kept = k.ed.document();
  EXPECT_FALSE(k.ed.deleteBoneKey(k.instance, k.bone, 5).ok());
  EXPECT_FALSE(k.ed.deleteBoneKey(k.instance, "b999", 10).ok());
  EXPECT_EQ(k.ed.document(), kept);
}

TEST(PoseKeyEdits, re_easing_a_pose_key_sets_all_three_keys_and_keeps_their_values) {
  Keyed k;
  const Document before = k.ed.document();
  ASSERT_TRUE(k.ed.setBoneKeyInterpolation(k.instance, k.bone, 10, KeyInterpolation::KochanekBartels, 0.5, -0.25, 1)
                  .ok());
  const double values[] = {40, 5, -60};
  for (int a = 0; a < 3; ++a) {
    const Key& key = k.track(kAxes[a])->keys.at(1);
    EXPECT_EQ(key.interpolation, KeyInterpolation::KochanekBartels) << kAxes[a];
    EXPECT_EQ(key.tension, 0.5);
    EXPECT_EQ(key.continuity, -0.25);
    EXPECT_EQ(key.bias, 1);
    EXPECT_EQ(key.value, values[a]);
    EXPECT_EQ(k.track(kAxes[a])->keys.at(0).interpolation, KeyInterpolation::Linear) << "the other key stays";
  }
  ASSERT_TRUE(k.ed.undo());
  EXPECT_EQ(k.ed.document(), before);
  EXPECT_FALSE(k.ed.setBoneKeyInterpolation(k.instance, k.bone, 10, KeyInterpolation::Hold, 2, 0, 0).ok());
  EXPECT_FALSE(k.ed.setBoneKeyInterpolation(k.instance, k.bone, 4, KeyInterpolation::Hold, 0, 0, 0).ok());
  EXPECT_EQ(k.ed.document(), before);
}

}  // namespace ink
