#include "core/render/device_transform.hpp"

#include <gtest/gtest.h>

#include "core/render/view_transform.hpp"

namespace ink {
namespace {

View viewOf(double panX, double panY, double zoom, double dpr) {
  View v;
  v.panX = panX;
  v.panY = panY;
  v.zoom = zoom;
  v.devicePixelRatio = dpr;
  return v;
}

View turned(View v, double degrees) {
  v.rotation = degrees;
  return v;
}

// clip = matrix * scene + offset, the matrix column-major as GL takes it.
Vec2 clipOf(const ClipTransform& c, Vec2 p) {
  return {c.matrix[0] * p.x + c.matrix[2] * p.y + c.offset[0], c.matrix[1] * p.x + c.matrix[3] * p.y + c.offset[1]};
}
double clipX(const ClipTransform& c, double x) { return clipOf(c, {x, 0}).x; }
double clipY(const ClipTransform& c, double y) { return clipOf(c, {0, y}).y; }
// Device px (rows from the top) -> clip space on a w x h target.
Vec2 clipAt(Vec2 device, int w, int h) { return {device.x / w * 2 - 1, 1 - device.y / h * 2}; }

TEST(ClipTransform, TheTargetsCornersAreClipsCorners) {
  // 400 x 300 CSS px at dpr 2 on an 800 x 600 target, no pan, zoom 1.
  const ClipTransform c = clipTransform(viewOf(0, 0, 1, 2), 800, 600);
  EXPECT_NEAR(clipX(c, 0), -1, 1e-6);
  EXPECT_NEAR(clipY(c, 0), 1, 1e-6);  // the top row is clip +1
  EXPECT_NEAR(clipX(c, 400), 1, 1e-6);
  EXPECT_NEAR(clipY(c, 300), -1, 1e-6);
  EXPECT_DOUBLE_EQ(c.devicePxPerScenePx, 2);
}

TEST(ClipTransform, PanAndZoomMoveTheScene) {
  // Scene (10, 20) at zoom 2 with pan (30, 40) lands on device px (50, 80) of a 100 x 100 target.
  const ClipTransform c = clipTransform(viewOf(30, 40, 2, 1), 100, 100);
  EXPECT_NEAR(clipX(c, 10), 50.0 / 100 * 2 - 1, 1e-6);
  EXPECT_NEAR(clipY(c, 20), 1 - 80.0 / 100 * 2, 1e-6);
}

TEST(ClipTransform, ANonsenseZoomOrRatioCountsAsOne) {
  const ClipTransform c = clipTransform(viewOf(0, 0, 0, -1), 100, 100);
  EXPECT_DOUBLE_EQ(c.devicePxPerScenePx, 1);
}

TEST(ScissorOf, ABoxInsideTheTargetGrowsByAPixelAndCountsRowsFromTheBottom) {
  const float lo[2] = {10, 20}, hi[2] = {30, 50};
  const auto box = scissorOf(lo, hi, viewOf(0, 0, 1, 1), 200, 100, 1.0);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->x, 9);
  EXPECT_EQ(box->width, 22);   // 9..31
  EXPECT_EQ(box->height, 32);  // rows 19..51 from the top
  EXPECT_EQ(box->y, 100 - 51);
}

TEST(ScissorOf, FollowsTheTargetsScaleAndIsClampedToIt) {
  // A half-size coverage target: scene 0..300 at zoom 1, dpr 2, scale 0.5 -> px -1..301, clamped.
  const float lo[2] = {0, 0}, hi[2] = {300, 10};
  const auto box = scissorOf(lo, hi, viewOf(0, 0, 1, 2), 200, 100, 0.5);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->x, 0);
  EXPECT_EQ(box->width, 200);
  EXPECT_EQ(box->height, 11);  // rows -1..11 clamped to 0..11
}

TEST(ScissorOf, NothingWhenTheBoundsMissTheTarget) {
  const float lo[2] = {500, 500}, hi[2] = {600, 600};
  EXPECT_FALSE(scissorOf(lo, hi, viewOf(0, 0, 1, 1), 200, 100, 1.0));
  const float left[2] = {-50, 10}, leftHi[2] = {-10, 20};
  EXPECT_FALSE(scissorOf(left, leftHi, viewOf(0, 0, 1, 1), 200, 100, 1.0));
}

TEST(ClipTransform, ATurnedViewPutsEverySceneWhereTheViewSaysOnScreen) {
  const int w = 900, h = 700;
  for (double degrees : {0.0, 15.0, 30.0, 90.0, -90.0, 135.0, 180.0, -170.0}) {
    for (double zoom : {0.25, 1.0, 3.0}) {
      const View v = turned(viewOf(120, -40, zoom, 1.5), degrees);
      const ClipTransform c = clipTransform(v, w, h);
      for (Vec2 p : {Vec2{0, 0}, Vec2{100, 0}, Vec2{0, 100}, Vec2{-37.5, 212.25}}) {
        const Vec2 want = clipAt(sceneToScreen(p, v) * 1.5, w, h), got = clipOf(c, p);
        EXPECT_NEAR(got.x, want.x, 1e-5) << degrees << " deg, zoom " << zoom;
        EXPECT_NEAR(got.y, want.y, 1e-5) << degrees << " deg, zoom " << zoom;
      }
      EXPECT_DOUBLE_EQ(c.devicePxPerScenePx, zoom * 1.5);  // a turn keeps lengths
    }
  }
}

TEST(ClipTransform, AQuarterTurnClockwiseSendsTheSceneXAxisDownTheScreen) {
  // Scene +x points down on screen (y grows downwards): clockwise as the animator sees it.
  const View v = turned(viewOf(50, 50, 1, 1), 90);
  EXPECT_EQ(sceneToScreen({10, 0}, v), Vec2(50, 60));
  EXPECT_EQ(sceneToScreen({0, 10}, v), Vec2(40, 50));
  const ClipTransform c = clipTransform(v, 100, 100);
  EXPECT_FLOAT_EQ(c.matrix[0], 0);  // exact at quarter turns: whole pixels stay whole
  EXPECT_FLOAT_EQ(c.matrix[3], 0);
}

TEST(ScissorOf, ATurnedBoxIsCoveredByTheBoundOfItsCorners) {
  const int w = 400, h = 300;
  const float lo[2] = {10, 20}, hi[2] = {90, 50};
  for (double degrees : {30.0, 45.0, 90.0, -120.0}) {
    const View v = turned(viewOf(200, 150, 1.25, 1), degrees);
    for (double scale : {1.0, 0.5, 0.25}) {
      const auto box = scissorOf(lo, hi, v, int(w * scale), int(h * scale), scale);
      ASSERT_TRUE(box);
      for (Vec2 corner : {Vec2{lo[0], lo[1]}, Vec2{hi[0], lo[1]}, Vec2{hi[0], hi[1]}, Vec2{lo[0], hi[1]},
                          Vec2{50, 35}}) {
        const Vec2 px = sceneToScreen(corner, v) * scale;
        const double rowFromBottom = h * scale - px.y;
        EXPECT_GE(px.x, box->x) << degrees;
        EXPECT_LE(px.x, box->x + box->width) << degrees;
        EXPECT_GE(rowFromBottom, box->y) << degrees;
        EXPECT_LE(rowFromBottom, box->y + box->height) << degrees;
      }
      // ... and no larger than that bound and its one px margins.
      const ScreenBox b = screenBoundsOf(lo, hi, v, scale);
      EXPECT_LE(box->width, std::ceil(b.x1) - std::floor(b.x0) + 2);
      EXPECT_LE(box->height, std::ceil(b.y1) - std::floor(b.y0) + 2);
    }
  }
}

}  // namespace
}  // namespace ink
