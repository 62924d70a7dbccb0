// The Pose tool's body drag: a press on a bone's body (near its segment, away from its tail)
// turns the bone out of the picture plane as a trackball, 0.5 degree per CSS px, about its head;
// one undo step per drag, limits respected. And the tool's screen bones are kept between App
// frames (figures printed: the overlay with its rig built, then kept).
#include <chrono>
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "core/rig/rigged_model.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/editor/editor.hpp"
#include "core/editor/pose_tool.hpp"
#include "native_tests/frame/rig_fixtures.hpp"
#include "native_tests/editor/pointer_script.hpp"
#include "native_tests/editor/screen_bones.hpp"

namespace ink {

using namespace ink::test;

namespace {

// The test character (torso bone (0,0)-(100,0), arm bone in front, parts bound to each, whole
// extremes at yaw 0 and 90), its instance at the origin before a camera at rest.
struct Posing {
  Editor ed;
  Posing() {
    Document doc;
    doc.models = {character()};
    doc.scene.instances = {instanceOf("m")};
    ed.replaceDocument(doc);
    ed.setPoseContext("i1", 0);
    ed.setTool(Tool::Pose);
  }
  PartView torso() const {
    const Document& d = ed.document();
    Scene s = sceneAtFrame(d.scene, d.timeline, 0);
    RiggedModel rig;
    rig.build(d.models.at(0), d.models.at(0).skeleton);
    std::vector<PartView> views;
    rig.partViews(s.instances.at(0), s.camera, views);
    for (const PartView& v : views)
      if (v.partId == "torso") return v;
    ADD_FAILURE() << "no torso view";
    return {};
  }
  ScreenBone bone(const std::string& id) const { return screenBoneAt(ed.document(), id, 0); }
};

TEST(PoseBodyDrag, sixty_css_px_across_turns_the_bone_thirty_degrees_about_the_cameras_vertical_axis_about_its_head) {
  Posing p;
  const ScreenBone was = p.bone("b1");
  const double yawWas = p.torso().coords.at(0);
  const Document before = p.ed.document();
  const Vec2 body = (was.head + was.tail) * 0.5;
  drag(p.ed, body, body + Vec2(60, 0));
  const ScreenBone now = p.bone("b1");
  double turned = p.torso().coords.at(0) - yawWas;
  turned -= 360 * std::round(turned / 360);  // the yaw channel wraps
  EXPECT_NEAR(std::abs(turned), 30, 0.5) << "the part is seen turned by 30 degrees";
  EXPECT_NEAR(glm::distance(now.head, was.head), 0, 1e-6) << "it turns about its head";
  EXPECT_LT(glm::distance(now.tail, was.tail), 20) << "and does not follow the pointer in the picture plane";
  EXPECT_GT(now.depth, was.depth) << "its near side went right: the tail on the right went away";
  auto pose = p.ed.bonePoseAt("i1", "b1", 0);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->yaw, -30, 1e-6);
  EXPECT_NEAR(pose->pitch, 0, 1e-6);
  EXPECT_NEAR(pose->roll, 0, 1e-6);
  ASSERT_TRUE(p.ed.undo());
  EXPECT_EQ(p.ed.document(), before) << "the whole drag was one step";
}

TEST(PoseBodyDrag, vertical_motion_turns_it_about_the_cameras_horizontal_axis) {
  Posing p;
  const ScreenBone was = p.bone("b1");
  const Vec2 body = (was.head + was.tail) * 0.5;
  drag(p.ed, body, body + Vec2(0, 40));
  // 20 degrees about the screen's x axis, its near side going down: for a bone along x at rest,
  // a pitch, about the bone's own line, so the bone stays where it is on the screen.
  auto pose = p.ed.bonePoseAt("i1", "b1", 0);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->pitch, 20, 1e-6);
  EXPECT_NEAR(pose->yaw, 0, 1e-6);
  EXPECT_NEAR(pose->roll, 0, 1e-6);
  EXPECT_NEAR(glm::distance(p.bone("b1").tail, was.tail), 0, 1e-6);
}

TEST(PoseBodyDrag, the_joint_limits_hold) {
  Posing p;
  JointLimits limits;
  limits.on = true;
  limits.minYaw = -10, limits.maxYaw = 10;
  ASSERT_TRUE(p.ed.setBoneLimits("m", "b1", limits).ok());
  const ScreenBone was = p.bone("b1");
  const Vec2 body = (was.head + was.tail) * 0.5;
  drag(p.ed, body, body + Vec2(60, 0));
  auto pose = p.ed.bonePoseAt("i1", "b1", 0);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->yaw, -10, 1e-6);
}

TEST(PoseBodyDrag, a_turn_past_pitch_90_is_keyed_as_the_limits_allow_it) {
  // 200 px down turns the torso 100 degrees about the screen's horizontal axis, its own length:
  // pitch 100, which the limits allow with yaw and roll held near 0. Keyed in the |pitch| <= 90
  // form (180, 80, 180) the keys' clamp would make it (30, 80, 30) and swing the bone away.
  Posing p;
  ASSERT_TRUE(p.ed.setBoneLimits("m", "b1", JointLimits{true, -30, 30, -120, 120, -30, 30}).ok());
  const ScreenBone was = p.bone("b1");
  const Vec2 body = (was.head + was.tail) * 0.5;
  drag(p.ed, body, body + Vec2(0, 200));
  auto pose = p.ed.bonePoseAt("i1", "b1", 0);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(std::abs(pose->pitch), 100, 0.01);
  EXPECT_NEAR(pose->yaw, 0, 1e-6);
  EXPECT_NEAR(pose->roll, 0, 1e-6);
  EXPECT_NEAR(glm::distance(p.bone("b1").tail, was.tail), 0, 1e-6);
}

TEST(PoseBodyDrag, a_press_near_the_tail_still_turns_the_bone_in_the_picture_plane) {
  Posing p;
  const ScreenBone was = p.bone("b1");
  drag(p.ed, was.tail, was.head + Vec2(0, 100));
  auto pose = p.ed.bonePoseAt("i1", "b1", 0);
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->roll, 90, 0.01);
  EXPECT_NEAR(pose->yaw, 0, 1e-6);
}

// 30 bones side by side, each carrying a part of 10 curves; whole extremes at four views.
DocumentModel thirtyBoneCharacter() {
  DocumentModel m = makeDocumentModel("m", "character");
  std::vector<Stroke> curves;
  for (int b = 0; b < 30; ++b) {
    const std::string id = "b" + std::to_string(b + 1);
    m.skeleton.bones.push_back(test::bone(id, {b * 12.0, 0, 0}, 40));
    Part part{"p" + std::to_string(b), "p" + std::to_string(b), {}};
    for (int c = 0; c < 10; ++c) {
      curves.push_back(segment("c" + std::to_string(b * 10 + c), {b * 12.0, c * 3.0}, {b * 12.0 + 30, c * 3.0 + 5}));
      part.curveIds.push_back(curves.back().id);
    }
    m.parts.push_back(part);
    m.skeleton.bindings.push_back(bindPart(part.id, id));
  }
  for (double yaw : {0.0, 90.0, 180.0, 270.0}) {
    Extreme e;
    e.id = "e" + std::to_string(int(yaw));
    e.coords = {yaw, 0};
    e.curves = curves;
    m.extremes.push_back(e);
  }
  return m;
}

std::vector<std::vector<Vec2>> linesOf(const Overlay& o) {
  std::vector<std::vector<Vec2>> out;
  for (const OverlayLine& l : o.lines) out.push_back(l.points);
  return out;
}

TEST(PoseOverlay, the_bones_shown_follow_each_pose_edit_and_undo_and_are_kept_between_frames) {
  Editor ed;
  Document doc;
  doc.models = {thirtyBoneCharacter()};
  doc.scene.instances = {instanceOf("m")};
  ed.replaceDocument(doc);
  ed.setPoseContext("i1", 0);
  ed.setTool(Tool::Pose);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const std::vector<std::vector<Vec2>> rest = linesOf(ed.overlay());  // builds the rig
  const auto t1 = Clock::now();
  constexpr int kFrames = 50;
  for (int k = 0; k < kFrames; ++k) ASSERT_EQ(linesOf(ed.overlay()), rest);
  const auto t2 = Clock::now();
  const double cold = std::chrono::duration<double, std::micro>(t1 - t0).count();
  const double warm = std::chrono::duration<double, std::micro>(t2 - t1).count() / kFrames;
  std::cout << "[ figures  ] Pose overlay, 30 bones / 300 curves: first frame (rig built, as every frame before) "
            << cold << " us, next frames " << warm << " us\n";
  RecordProperty("pose_overlay_cold_us", std::to_string(cold));
  RecordProperty("pose_overlay_warm_us", std::to_string(warm));

  ASSERT_TRUE(ed.poseBone("i1", "b1", {0, 0, 90}, 0).ok());
  EXPECT_NE(linesOf(ed.overlay()), rest) << "a pose edit shows at once";
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(linesOf(ed.overlay()), rest) << "and so does its undo";
}

}  // namespace
}  // namespace ink
