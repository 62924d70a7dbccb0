// A rotated or mirrored selection turns the pen's tilt with the drawing: the samples' tilt and
// the stroke's lean track, so a tilted tip still lies along the stroke as it was drawn.
#include <gtest/gtest.h>

#include "core/editor/stroke_transform.hpp"
#include "core/stroke/pen_lean.hpp"

namespace ink {
namespace {

TEST(StrokeTransformTilt, a_quarter_turn_turns_the_lean_and_the_samples_tilt) {
  Stroke s;
  s.samples = {{0, 0, 0.5f, 30, 0, 0}, {10, 0, 0.5f, 0, 0, 10}};
  s.lean = {0.5f, 0, 0.5f, 0};
  Stroke t = transformed(s, Affine::rotation(90));  // +x turns to +y (scene y points down)
  EXPECT_NEAR(t.lean[0], 0, 1e-6);
  EXPECT_NEAR(t.lean[1], 0.5, 1e-6);
  EXPECT_NEAR(t.samples[0].tiltX, 0, 1e-4);
  EXPECT_NEAR(t.samples[0].tiltY, 30, 1e-4);
  EXPECT_EQ(t.samples[1].tiltX, 0);  // upright stays upright
  EXPECT_EQ(t.samples[1].tiltY, 0);
  Stroke mirrored = transformed(s, Affine::scaling(-2, 1));
  EXPECT_NEAR(mirrored.lean[0], -0.5, 1e-6);  // mirrored, the altitude kept under scaling
  EXPECT_NEAR(mirrored.samples[0].tiltX, -30, 1e-4);
}

TEST(StrokeTransformTilt, tilt_and_lean_convert_back_and_forth) {
  for (float tx : {-80.0f, -30.0f, 0.0f, 12.0f, 45.0f, 89.0f})
    for (float ty : {-60.0f, 0.0f, 20.0f, 75.0f}) {
      float x = 0, y = 0;
      tiltOfLean(leanOfTilt(tx, ty), x, y);
      EXPECT_NEAR(x, tx, 1e-3) << tx << " " << ty;
      EXPECT_NEAR(y, ty, 1e-3) << tx << " " << ty;
    }
}

}  // namespace
}  // namespace ink
