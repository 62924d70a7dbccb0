#include "core/render/device_transform.hpp"

#include <gtest/gtest.h>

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

// clip = scene * scale + offset, per axis.
double clipX(const ClipTransform& c, double x) { return x * c.scale[0] + c.offset[0]; }
double clipY(const ClipTransform& c, double y) { return y * c.scale[1] + c.offset[1]; }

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

}  // namespace
}  // namespace ink
