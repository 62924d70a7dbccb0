#include <gtest/gtest.h>

#include "core/model/curve_overlap.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {
namespace {

CurveOutline square(double x, double y, double size, bool filled = true) {
  const Stroke s = test::strokeThrough("s", {{x, y}, {x + size, y}, {x + size, y + size}, {x, y + size}, {x, y}}, 0.0);
  return curveOutline(s.path, filled);
}

TEST(CurveOverlap, faces_meeting_along_an_edge_do_not_overlap) {
  EXPECT_FALSE(curvesOverlap(square(0, 0, 40), square(40, 0, 20)));
  EXPECT_FALSE(curvesOverlap(square(0, 0, 40), square(42, 0, 20)));
  // Drawn a little over each other by hand, within the outlines' widths (up to 6 px here).
  EXPECT_FALSE(curvesOverlap(square(0, 0, 40), square(37, 0, 20)));
}

TEST(CurveOverlap, a_face_lying_over_another_overlaps_either_way_round) {
  EXPECT_TRUE(curvesOverlap(square(0, 0, 40), square(25, 5, 30)));
  EXPECT_TRUE(curvesOverlap(square(25, 5, 30), square(0, 0, 40)));
  EXPECT_TRUE(curvesOverlap(square(0, 0, 40), square(10, 10, 10)));  // wholly inside
  EXPECT_TRUE(curvesOverlap(square(10, 10, 10), square(0, 0, 40)));
}

TEST(CurveOverlap, only_a_fill_has_an_inside) {
  EXPECT_FALSE(curvesOverlap(square(0, 0, 40, false), square(10, 10, 10, false)));
  EXPECT_TRUE(curvesOverlap(square(0, 0, 40, true), square(10, 10, 10, false)));
  EXPECT_FALSE(curvesOverlap(square(0, 0, 40), curveOutline(StrokePath{}, false)));
}

}  // namespace
}  // namespace ink
