#include "core/render/present_damage.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/render/view_transform.hpp"

namespace ink {
namespace {

const float kWhite[4] = {1, 1, 1, 1};

View viewOf(double zoom, double panX, double panY, double dpr = 1) {
  View v;
  v.zoom = zoom;
  v.panX = panX;
  v.panY = panY;
  v.devicePixelRatio = dpr;
  return v;
}

// A frame on a 400 x 300 device-px canvas with ink in scene box (lo, hi).
DeviceBox frameWith(PresentDamage& d, const View& v, float x0, float y0, float x1, float y1, float margin = 0) {
  d.begin(v, kWhite, 400, 300);
  const float lo[2] = {x0, y0}, hi[2] = {x1, y1};
  d.add(lo, hi, margin);
  return d.finish();
}

}  // namespace

TEST(MeshBounds, grow_with_positions_and_keep_the_widest_extrusion) {
  MeshBounds b;
  EXPECT_TRUE(b.empty());
  const InkVertex v[2] = {{10, 20, 1.5f, -3, 0, 0, 0}, {-5, 40, 0, 2, 0, 0, 0}};
  b.add(v, 2);
  EXPECT_FALSE(b.empty());
  EXPECT_FLOAT_EQ(b.lo[0], -5);
  EXPECT_FLOAT_EQ(b.lo[1], 20);
  EXPECT_FLOAT_EQ(b.hi[0], 10);
  EXPECT_FLOAT_EQ(b.hi[1], 40);
  EXPECT_FLOAT_EQ(b.extrude, 3);
}

TEST(PresentDamage, the_first_frame_presents_the_whole_canvas) {
  PresentDamage d;
  DeviceBox b = frameWith(d, viewOf(1, 0, 0), 10, 10, 20, 20);
  EXPECT_EQ(b.x0, 0);
  EXPECT_EQ(b.y0, 0);
  EXPECT_EQ(b.x1, 400);
  EXPECT_EQ(b.y1, 300);
}

TEST(PresentDamage, an_unchanged_view_presents_the_ink_of_this_frame_and_the_last_in_gl_rows) {
  PresentDamage d;
  const View v = viewOf(2, 10, 5);
  frameWith(d, v, 0, 0, 1, 1);  // whole canvas
  frameWith(d, v, 0, 0, 1, 1);  // now only ink: [10-2, 12+2] x rows from the bottom
  DeviceBox b = frameWith(d, v, 50, 50, 60, 70);
  // This frame's ink: x 2*50+10-2 = 108 .. 2*60+10+2 = 132; y 2*50+5 = 105 .. 2*70+5 = 145,
  // +-2 px of anti-aliasing, as GL rows 300-147 = 153 .. 300-103 = 197; the last frame's ink
  // (x 8..14, y 3..9 -> rows 291..297) is in the union.
  EXPECT_EQ(b.x0, 8);
  EXPECT_EQ(b.x1, 132);
  EXPECT_EQ(b.y0, 153);
  EXPECT_EQ(b.y1, 297);
}

TEST(PresentDamage, a_margin_reaches_further_in_device_px) {
  PresentDamage d;
  const View v = viewOf(1, 0, 0);
  frameWith(d, v, 0, 0, 0, 0);
  frameWith(d, v, 100, 100, 100, 100);  // previous frame's ink
  DeviceBox b = frameWith(d, v, 100, 100, 100, 100, 10);
  EXPECT_EQ(b.x0, 100 - 12);
  EXPECT_EQ(b.x1, 100 + 12);
}

TEST(PresentDamage, a_change_of_view_paper_or_size_presents_everything_again) {
  PresentDamage d;
  const View v = viewOf(1, 0, 0);
  frameWith(d, v, 0, 0, 1, 1);
  EXPECT_LT(frameWith(d, v, 0, 0, 1, 1).x1, 400);
  EXPECT_EQ(frameWith(d, viewOf(1, 1, 0), 0, 0, 1, 1).x1, 400);  // panned
  const float grey[4] = {0.5f, 0.5f, 0.5f, 1};
  d.begin(viewOf(1, 1, 0), grey, 400, 300);
  EXPECT_EQ(d.finish().x1, 400);  // paper colour
  d.begin(viewOf(1, 1, 0), grey, 200, 300);
  EXPECT_EQ(d.finish().x1, 200);  // canvas size
}

TEST(PresentDamage, ink_off_the_canvas_is_clamped_and_empty_bounds_add_nothing) {
  PresentDamage d;
  const View v = viewOf(1, 0, 0);
  frameWith(d, v, 0, 0, 0, 0);
  frameWith(d, v, -1000, -1000, -900, -900);
  DeviceBox b = frameWith(d, v, 5000, 5000, 6000, 6000);
  EXPECT_TRUE(b.empty());
  d.begin(v, kWhite, 400, 300);
  const float lo[2] = {10, 10}, hi[2] = {5, 5};  // empty: lo > hi
  d.add(lo, hi, 0);
  EXPECT_TRUE(d.finish().empty());
}

}  // namespace ink

namespace ink {

TEST(PresentDamage, a_turned_view_presents_the_bound_of_the_turned_ink_and_its_margin) {
  for (double degrees : {30.0, 45.0, 90.0, -135.0}) {
    PresentDamage d;
    View v = viewOf(1.5, 200, 150, 1);
    v.rotation = degrees;
    frameWith(d, v, 0, 0, 1, 1);  // the first frame presents everything
    const float margin = 4;
    const DeviceBox b = frameWith(d, v, -20, -10, 30, 40, margin);
    // Every corner of the ink, pushed out by an extrusion of `margin` device px in any scene
    // direction, lies inside the box (rows from the bottom).
    for (Vec2 corner : {Vec2{-20, -10}, Vec2{30, -10}, Vec2{30, 40}, Vec2{-20, 40}}) {
      for (int k = 0; k < 8; ++k) {
        const Vec2 extrude = Vec2{std::cos(k * 0.785398), std::sin(k * 0.785398)} * double(margin) * std::sqrt(2.0);
        const Vec2 px = sceneToScreen(corner + extrude / 1.5, v);
        EXPECT_GE(px.x, b.x0) << degrees;
        EXPECT_LE(px.x, b.x1) << degrees;
        EXPECT_GE(300 - px.y, b.y0) << degrees;
        EXPECT_LE(300 - px.y, b.y1) << degrees;
      }
    }
    // Not the whole canvas: only around the ink.
    EXPECT_LT((b.x1 - b.x0) * (b.y1 - b.y0), 400 * 300 / 4) << degrees;
  }
}

TEST(PresentDamage, turning_the_view_presents_everything) {
  PresentDamage d;
  View v = viewOf(1, 0, 0);
  frameWith(d, v, 10, 10, 20, 20);
  frameWith(d, v, 10, 10, 20, 20);
  v.rotation = 15;
  const DeviceBox b = frameWith(d, v, 10, 10, 20, 20);
  EXPECT_EQ(b.x1 - b.x0, 400);
  EXPECT_EQ(b.y1 - b.y0, 300);
}

}  // namespace ink
