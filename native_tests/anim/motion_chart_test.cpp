// The spacing chart of a drawn path, as the camera view shows it: the line, a tick per key, a
// dot per frame between the first key and the last, projected by the camera at the frame shown.
#include "core/anim/motion_chart.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/anim/anchor_placement.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/anim/view_angles.hpp"

namespace ink {

namespace {

Timeline chartTimeline() {
  Timeline tl;
  tl.frameCount = 13;
  for (const char* p : {"position.x", "position.y"}) {
    Track t{{"i1", p}, {}};
    Key a, b, c;
    a.frame = 0, b.frame = 6, c.frame = 12;
    a.value = 0, b.value = p[9] == 'x' ? 150 : 0, c.value = p[9] == 'x' ? 300 : 0;
    t.keys = {a, b, c};
    tl.tracks.push_back(t);
  }
  const std::vector<Vec2> line{{0, 0}, {100, 0}, {200, 0}, {300, 0}};
  tl.motionPaths.push_back({"i1", line, line});
  return tl;
}

Scene chartScene(double z) {
  Scene s;
  Instance i;
  i.id = "i1", i.modelId = "m1", i.position = {0, 0, z};
  s.instances = {i};
  return s;
}

// The camera orbits, pitches and rolls over the 12 frames: it turns the drawing on screen.
Timeline orbitingTimeline() {
  Timeline tl = chartTimeline();
  for (auto [property, to] : {std::pair{"yaw", 35.0}, {"pitch", 25.0}, {"roll", 30.0}, {"position.x", -500.0}}) {
    Key a, b;
    a.frame = 0, a.value = 0, b.frame = 12, b.value = to;
    tl.tracks.push_back({{"camera", property}, {a, b}});
  }
  return tl;
}

}  // namespace

TEST(MotionChart, the_shown_dot_sits_on_the_anchor_of_the_placed_picture_under_an_orbiting_camera) {
  const Timeline tl = orbitingTimeline();
  const Scene scene = chartScene(0);
  const Vec2 anchor{120, -80};  // the drawing's middle, far from its origin (a paper's corner)
  double mostRoll = 0;
  for (int f : {0, 3, 6, 9, 12}) {
    const MotionChart c = motionChart(scene, tl, tl.motionPaths[0], f, anchor);
    ASSERT_GE(c.currentFrame, 0) << f;
    // Placed as frame evaluation places the drawing: origin + scale · rotate(roll) · anchor.
    const Scene at = sceneAtFrame(scene, tl, f);
    const ProjectedPoint o = project(cameraView(at.camera), at.instances[0].position);
    const double roll = glm::radians(viewAngles(at.instances[0], at.camera).roll);
    const Vec2 expected = o.picture + o.scale * Vec2{std::cos(roll) * anchor.x - std::sin(roll) * anchor.y,
                                                     std::sin(roll) * anchor.x + std::cos(roll) * anchor.y};
    EXPECT_LT(glm::length(c.frames[c.currentFrame] - expected), 1.5) << "frame " << f;
    mostRoll = std::max(mostRoll, std::abs(glm::degrees(roll)));
  }
  EXPECT_GT(mostRoll, 10);  // the camera really turns the drawing, so an unturned anchor would miss
}

TEST(MotionChart, a_pen_on_the_anchor_gives_back_the_origin_under_a_turned_camera) {
  const Scene at = sceneAtFrame(chartScene(0), orbitingTimeline(), 10);
  const CameraView view = cameraView(at.camera);
  Instance i = at.instances[0];
  const Vec2 anchor{120, -80};
  i.position.x = 140, i.position.y = 60;
  const std::optional<Vec2> pen = placedAnchor(view, at.camera, i, anchor);
  ASSERT_TRUE(pen);
  i.position.x = 0, i.position.y = 0;  // the search starts where the instance is
  const std::optional<Vec2> origin = originForAnchor(view, at.camera, i, anchor, *pen);
  ASSERT_TRUE(origin);
  EXPECT_NEAR(origin->x, 140, 0.05);
  EXPECT_NEAR(origin->y, 60, 0.05);
}

TEST(MotionChart, a_dot_per_frame_a_tick_per_key_and_the_shown_frame_marked) {
  const MotionChart c = motionChart(chartScene(0), chartTimeline(), chartTimeline().motionPaths[0], 3);
  ASSERT_GE(c.line.size(), 2u);
  EXPECT_NEAR(c.line.front().x, 0, 1e-9);
  EXPECT_NEAR(c.line.back().x, 300, 1e-9);
  ASSERT_EQ(c.keys.size(), 3u);
  EXPECT_NEAR(c.keys[1].at.x, 150, 1e-6);
  EXPECT_NEAR(std::abs(c.keys[1].across.y), 1, 1e-9);  // across a horizontal path
  ASSERT_EQ(c.frames.size(), 13u);
  for (int f = 0; f <= 12; ++f) EXPECT_NEAR(c.frames[f].x, 25.0 * f, 1e-6) << f;
  EXPECT_EQ(c.currentFrame, 3);
}

TEST(MotionChart, the_chart_is_seen_at_the_instances_depth) {
  // At z = 1000 the camera at rest sees everything at half size.
  const MotionChart c = motionChart(chartScene(1000), chartTimeline(), chartTimeline().motionPaths[0], 0);
  ASSERT_EQ(c.frames.size(), 13u);
  EXPECT_NEAR(c.frames.back().x, 150, 1e-6);
}

TEST(MotionChart, a_missing_instance_or_an_unusable_curve_shows_nothing) {
  Timeline tl = chartTimeline();
  EXPECT_TRUE(motionChart(Scene{}, tl, tl.motionPaths[0], 0).line.empty());
  tl.motionPaths[0].curve = {{5, 5}};
  EXPECT_TRUE(motionChart(chartScene(0), tl, tl.motionPaths[0], 0).line.empty());
}

}  // namespace ink
