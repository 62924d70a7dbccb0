// The Pose tool in the camera view: a bone's tail dragged turns it about its head (FK) or
// makes its chain reach for the pointer (IK); one undo step per drag; keys at the context frame.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/trigonometric.hpp>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"
#include "native_tests/editor/screen_bones.hpp"

namespace ink {

using namespace ink::test;

namespace {

/// Upper arm (100,100) -> (200,100), forearm down to (200,180); an instance at the origin,
/// the camera at rest, so the model's bones show where they were drawn.
struct Rig {
  Editor ed;
  std::string model, upper, fore, instance;
  Rig() {
    model = ed.createModel("arm", false).value();
    upper = ed.addBone(model, "", {100, 100}, {200, 100}, "upper").value();
    fore = ed.addBone(model, upper, {0, 0}, {200, 180}, "fore").value();
    instance = ed.addInstance(model, {0, 0, 0}, {}).value();
    ed.setPoseContext(instance, 6);
    ed.setTool(Tool::Pose);
  }
  ScreenBone bone(const std::string& id, double frame) const { return screenBoneAt(ed.document(), id, frame); }
};

double screenAngle(const ScreenBone& b) { return glm::degrees(std::atan2(b.tail.y - b.head.y, b.tail.x - b.head.x)); }

}  // namespace

TEST(PoseTool, dragging_a_tail_in_fk_turns_the_bone_by_the_dragged_angle_about_its_head) {
  Rig r;
  const ScreenBone was = r.bone(r.upper, 6);
  Document before = r.ed.document();
  const double turn = 30;  // clockwise on screen
  const Vec2 to = was.head + 100.0 * Vec2(std::cos(glm::radians(turn)), std::sin(glm::radians(turn)));
  drag(r.ed, was.tail, to);
  const ScreenBone now = r.bone(r.upper, 6);
  EXPECT_NEAR(screenAngle(now) - screenAngle(was), turn, 0.01);
  EXPECT_NEAR(glm::distance(now.head, was.head), 0, 1e-6);
  auto pose = r.ed.bonePoseAt(r.instance, r.upper, 6);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->roll, turn, 0.01);  // in the picture plane of a camera at rest: a roll
  EXPECT_NEAR(pose->yaw, 0, 1e-6);
  EXPECT_NEAR(pose->pitch, 0, 1e-6);
  // The child rides along: its screen angle turned as much.
  EXPECT_NEAR(screenAngle(r.bone(r.fore, 6)), 90 + turn, 0.01);
  ASSERT_TRUE(r.ed.undo());
  EXPECT_EQ(r.ed.document(), before);  // the whole drag was one step
}

TEST(PoseTool, keys_go_to_the_pose_contexts_frame) {
  Rig r;
  const ScreenBone was = r.bone(r.fore, 6);
  drag(r.ed, was.tail, was.head + Vec2(80, 0));  // forearm turned from down to right: -90
  const Track* t = r.ed.document().timeline.find({r.instance, "bone:" + r.fore + ".roll"});
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->keys.size(), 1u);
  EXPECT_EQ(t->keys[0].frame, 6);
  EXPECT_NEAR(t->keys[0].value, -90, 0.01);
}

TEST(PoseTool, dragging_the_chain_end_in_ik_brings_it_to_the_pointer) {
  Rig r;
  r.ed.setIkChainLength(2);
  EXPECT_EQ(r.ed.ikChainLength(), 2u);
  const ScreenBone was = r.bone(r.fore, 6);
  Document before = r.ed.document();
  const Vec2 target{140, 210};
  drag(r.ed, was.tail, target);
  EXPECT_LT(glm::distance(r.bone(r.fore, 6).tail, target), 0.05);
  EXPECT_NEAR(glm::distance(r.bone(r.upper, 6).head, Vec2(100, 100)), 0, 1e-6);  // the shoulder stays
  ASSERT_TRUE(r.ed.undo());
  EXPECT_EQ(r.ed.document(), before);
}

TEST(PoseTool, fk_and_ik_follow_the_pointer_for_a_turned_instance_and_a_moved_camera) {
  Rig r;
  ASSERT_TRUE(r.ed.placeInstance(r.instance, {40, -30, 200}, {35, -20, 10}).ok());
  Camera cam;
  cam.position = {-150, 60, -900};
  cam.orientation = {8, 5, -4};
  cam.zoom = 1.4;
  ASSERT_TRUE(r.ed.setCamera(cam).ok());
  const ScreenBone upper = r.bone(r.upper, 6);
  const Vec2 along = upper.tail - upper.head;
  const double c = std::cos(glm::radians(-25.0)), s = std::sin(glm::radians(-25.0));
  drag(r.ed, upper.tail, upper.head + Vec2(c * along.x - s * along.y, s * along.x + c * along.y));
  EXPECT_NEAR(screenAngle(r.bone(r.upper, 6)) - screenAngle(upper), -25, 0.01);
  r.ed.setIkChainLength(2);
  const ScreenBone fore = r.bone(r.fore, 6);
  const Vec2 target = fore.tail + Vec2(-40, 25);
  drag(r.ed, fore.tail, target);
  EXPECT_LT(glm::distance(r.bone(r.fore, 6).tail, target), 0.05);
}

TEST(PoseTool, a_press_away_from_every_tail_poses_nothing) {
  Rig r;
  Document before = r.ed.document();
  drag(r.ed, {400, 400}, {450, 450});
  EXPECT_EQ(r.ed.document(), before);
}

TEST(PoseTool, without_a_pose_context_it_poses_nothing_and_says_why) {
  Rig r;
  r.ed.setPoseContext("", 0);
  Document before = r.ed.document();
  drag(r.ed, {200, 100}, {150, 150});
  EXPECT_EQ(r.ed.document(), before);
  EXPECT_NE(r.ed.lastToolMessage(), "");
}

TEST(PoseTool, the_overlay_shows_the_posed_bones_on_the_screen) {
  Rig r;
  const Overlay& o = r.ed.overlay();
  EXPECT_EQ(o.lines.size(), 4u) << "two bones, each a dark outline under a light shape";
}

}  // namespace ink
