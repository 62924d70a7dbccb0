// The spacing chart of a drawn path, as the camera view shows it: the line, a tick per key, a
// dot per frame between the first key and the last, projected by the camera at the frame shown.
#include "core/anim/motion_chart.hpp"

#include <gtest/gtest.h>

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

}  // namespace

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
