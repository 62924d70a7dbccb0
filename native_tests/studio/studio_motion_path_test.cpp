// Drawn arcs of motion through the studio, as the page drives it: the Path tool in the camera
// view draws the timeline instance's path with pen records; the instance travels along it; a
// stroke along part of it corrects that part; each edit is one undo step; save and reload keep it.
#include <gtest/gtest.h>

#include <cmath>

#include "core/anim/motion_path.hpp"
#include "core/commands/motion_path_edits.hpp"
#include "core/render/view_transform.hpp"
#include "native_tests/studio/studio_script.hpp"

namespace ink {
namespace {

// The house example at frame 0 in the camera view (the camera at rest, the house at the origin),
// the Path tool in hand.
void housePath(Studio& s) {
  (void)s.resize(800, 600, 1);
  ASSERT_TRUE(s.openProject(test::exampleText("house")).ok());
  s.goToFrame(0);
  s.setCameraView(true);
  ASSERT_TRUE(s.setTool("path").ok());
  (void)s.frame();
}

// An arch drawn on the canvas from (200, 400) over (400, 200) to (600, 400), CSS px.
std::vector<Vec2> archCss(double lift = 0) {
  std::vector<Vec2> out;
  for (int k = 0; k <= 60; ++k) {
    const double a = M_PI * (1 - k / 60.0);
    out.push_back({400 + 200 * std::cos(a), 400 - 200 * std::sin(a) - lift});
  }
  return out;
}

const MotionPath& pathOf(const Studio& s, const std::string& id = "i1000") {
  const MotionPath* p = motionPathOf(s.document().timeline.motionPaths, id);
  EXPECT_NE(p, nullptr);
  static const MotionPath none;
  return p ? *p : none;
}

double offPath(const MotionPath& p, Vec2 q) {
  const ArcLength a(p.curve);
  return glm::distance(a.pointAt(a.nearest(q)), q);
}

}  // namespace

TEST(StudioMotionPath, a_path_drawn_in_camera_view_is_the_instances_and_it_travels_along_it) {
  Studio s;
  housePath(s);
  ASSERT_TRUE(test::drawThrough(s, archCss()).ok());
  ASSERT_TRUE(s.hasMotionPath("i1000"));
  EXPECT_EQ(s.undoLabel(), "Draw path");
  const MotionPath& p = pathOf(s);
  // The camera at rest sees the z = 0 plane as drawn: the path's ends are where the pen was,
  // less the drawing's anchor (the path is its origin's travel; the pen drew the house's).
  const Vec2 anchor = pathAnchor(s.document(), "i1000");
  EXPECT_GT(glm::length(anchor), 10) << "the house is drawn away from its origin";
  const Vec2 start = screenToScene(archCss().front(), s.view()) - anchor;
  const Vec2 end = screenToScene(archCss().back(), s.view()) - anchor;
  EXPECT_LT(glm::distance(p.curve.front(), start), 0.5);
  EXPECT_LT(glm::distance(p.curve.back(), end), 0.5);
  // Without position keys it was keyed at the path's ends on the first and last frame.
  const int last = s.document().timeline.frameCount - 1;
  EXPECT_LT(glm::distance(s.instancePositionAt("i1000", 0).value(), start), 0.5);
  EXPECT_LT(glm::distance(s.instancePositionAt("i1000", last).value(), end), 0.5);
  // Every frame on the path, evenly along it (linear keys): equal steps of arc length.
  const ArcLength arc(p.curve);
  double before = 0;
  for (int f = 0; f <= last; ++f) {
    const Vec2 at = s.instancePositionAt("i1000", f).value();
    EXPECT_LT(offPath(p, at), 0.01) << f;
    const double along = arc.nearest(at);
    EXPECT_NEAR(along, arc.length() * f / last, 0.5) << f;
    EXPECT_GE(along, before - 1e-9);
    before = along;
  }
  // The top of the arch at the middle frame, not the chord's middle; the timeline's rows say so.
  EXPECT_LT(s.instancePositionAt("i1000", last / 2.0).value().y, start.y - 150);
  s.goToFrame(30);
  EXPECT_DOUBLE_EQ(s.propertyValue("i1000", "position.y").value(), s.instancePositionAt("i1000", 30).value().y);
}

TEST(StudioMotionPath, ease_keys_keep_their_spacing_along_the_drawn_path) {
  Studio s;
  housePath(s);
  ASSERT_TRUE(test::drawThrough(s, archCss()).ok());
  const int last = s.document().timeline.frameCount - 1;
  for (const char* prop : {"position.x", "position.y"})
    for (const Key k : s.document().timeline.find({"i1000", prop})->keys)
      ASSERT_TRUE(s.setKey("i1000", prop, k.frame, k.value, "ease", 0, 0, 0).ok());
  const ArcLength arc(pathOf(s).curve);
  // At a quarter of the time an ease in/out has gone 0.15625 of the way.
  EXPECT_NEAR(arc.nearest(s.instancePositionAt("i1000", last / 4.0).value()), 0.15625 * arc.length(), 1.0);
}

TEST(StudioMotionPath, drawing_along_part_of_the_path_corrects_that_part_in_one_undo_step) {
  Studio s;
  housePath(s);
  ASSERT_TRUE(test::drawThrough(s, archCss()).ok());
  const MotionPath first = pathOf(s);
  // Along the arch's first third, 2 px higher.
  std::vector<Vec2> part = archCss(2.0);
  part.resize(22);
  ASSERT_TRUE(test::drawThrough(s, part).ok());
  EXPECT_EQ(s.undoLabel(), "Oversketch path");
  const MotionPath& fixed = pathOf(s);
  EXPECT_NE(fixed.curve, first.curve);
  // The corrected part moved up by about 2 px; the far end stayed.
  const Vec2 mid = screenToScene(archCss(2.0)[10], s.view()) - pathAnchor(s.document(), "i1000");
  EXPECT_LT(offPath(fixed, mid), 0.6);
  EXPECT_GT(offPath(first, mid), 1.4);
  EXPECT_LT(glm::distance(fixed.curve.back(), first.curve.back()), 0.5);
  EXPECT_LT(glm::distance(fixed.curve.front(), first.curve.front()), 3.0);
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(pathOf(s), first);
  ASSERT_TRUE(s.redo().ok());
  EXPECT_EQ(pathOf(s), fixed);
}

TEST(StudioMotionPath, a_stroke_elsewhere_is_a_new_path_and_remove_takes_it_away_in_one_step) {
  Studio s;
  housePath(s);
  ASSERT_TRUE(test::drawThrough(s, archCss()).ok());
  const MotionPath first = pathOf(s);
  ASSERT_TRUE(test::drawLine(s, {150, 500}, {650, 520}).ok());
  EXPECT_EQ(s.undoLabel(), "Draw path");
  EXPECT_EQ(s.document().timeline.motionPaths.size(), 1u);
  EXPECT_GT(pathOf(s).curve.front().y, first.curve.front().y + 50);
  ASSERT_TRUE(s.removeMotionPath("i1000").ok());
  EXPECT_FALSE(s.hasMotionPath("i1000"));
  EXPECT_FALSE(s.removeMotionPath("i1000").ok());
  ASSERT_TRUE(s.undo().ok());
  EXPECT_TRUE(s.hasMotionPath("i1000"));
}

TEST(StudioMotionPath, a_dot_nan_or_no_instance_changes_nothing_and_says_why) {
  Studio s;
  housePath(s);
  const std::string before = s.saveProject();
  ASSERT_TRUE(test::drawThrough(s, {{300, 300}, {300, 300}}).ok());
  EXPECT_FALSE(s.hasMotionPath("i1000"));
  EXPECT_NE(s.toolMessage().find("not a dot"), std::string::npos) << "[" << s.toolMessage() << "]";
  ASSERT_TRUE(test::drawThrough(s, {{300, 300}, {NAN, 310}, {INFINITY, 1}, {300, 300}}).ok());
  EXPECT_FALSE(s.hasMotionPath("i1000"));
  EXPECT_EQ(s.saveProject(), before);
  // Outside the camera view the Path tool says where it draws.
  s.setCameraView(false);
  Result<> r = test::drawThrough(s, archCss());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("camera view"), std::string::npos) << r.error();
  EXPECT_EQ(s.saveProject(), before);
}

TEST(StudioMotionPath, the_path_survives_save_and_reload_and_goes_with_its_instance) {
  Studio s;
  housePath(s);
  ASSERT_TRUE(test::drawThrough(s, archCss()).ok());
  const std::string text = s.saveProject();
  const Vec2 mid = s.instancePositionAt("i1000", 30).value();
  Studio t;
  (void)t.resize(800, 600, 1);
  ASSERT_TRUE(t.openProject(text).ok());
  ASSERT_TRUE(t.hasMotionPath("i1000"));
  EXPECT_LT(glm::distance(t.instancePositionAt("i1000", 30).value(), mid), 0.01);
  ASSERT_TRUE(t.deleteInstance("i1000").ok());
  EXPECT_TRUE(t.document().timeline.motionPaths.empty());
}

}  // namespace ink
