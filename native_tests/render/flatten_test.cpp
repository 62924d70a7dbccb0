#include "core/render/flatten.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

double distanceToChord(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double t = lengthSquared(ab) > 0 ? std::clamp(glm::dot(p - a, ab) / lengthSquared(ab), 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// Largest distance from the true curve to the polyline, sampled densely between points.
double worstDeviation(const StrokePath& path, const std::vector<FlatPoint>& pts) {
  double worst = 0;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const FlatPoint &a = pts[k], &b = pts[k + 1];
    double t0 = a.segment == b.segment ? a.t : 0.0;
    Cubic c = path.segment(b.segment);
    for (int s = 1; s < 32; ++s) worst = std::max(worst, distanceToChord(c.at(t0 + (b.t - t0) * s / 32.0), a.at, b.at));
  }
  return worst;
}

TEST(Flatten, stays_within_tolerance_of_the_true_curve) {
  StrokePath path = test::curvePath({0, 0}, 4);
  for (double tol : {2.0, 0.5, 0.1, 0.02}) {
    std::vector<FlatPoint> pts;
    flattenPath(path, tol, pts);
    EXPECT_LE(worstDeviation(path, pts), tol) << "tolerance " << tol;
  }
}

TEST(Flatten, gets_finer_as_zoom_grows) {
  StrokePath path = test::curvePath({0, 0}, 4);
  std::size_t previous = 0;
  for (double zoom : {0.25, 1.0, 4.0, 16.0}) {
    std::vector<FlatPoint> pts;
    flattenPath(path, 0.3 / zoom, pts);
    EXPECT_GT(pts.size(), previous) << "zoom " << zoom;
    previous = pts.size();
  }
}

TEST(Flatten, straight_segments_need_one_chord) {
  float w[4] = {3, 3, 3, 3};
  Cubic line{{Vec2{0, 0}, Vec2{10, 0}, Vec2{20, 0}, Vec2{30, 0}}};
  EXPECT_EQ(flattenSteps(line, w, 0.01), 1);
}

TEST(Flatten, wide_outlines_on_tight_curves_get_more_chords) {
  Cubic arc{{Vec2{0, 0}, Vec2{0, 10}, Vec2{10, 10}, Vec2{10, 0}}};
  float thin[4] = {1, 1, 1, 1}, wide[4] = {40, 40, 40, 40};
  EXPECT_GT(flattenSteps(arc, wide, 0.3), flattenSteps(arc, thin, 0.3));
}

TEST(Flatten, widths_and_alphas_are_carried_and_clamped) {
  StrokePath path = test::linePath({0, 0}, {90, 0}, 2, 8, 1.0f, 0.5f);
  path.widths[1] = -50;  // a corrupt width cannot become negative
  std::vector<FlatPoint> pts;
  flattenPath(path, 0.01, pts);
  ASSERT_GE(pts.size(), 2u);
  EXPECT_FLOAT_EQ(pts.front().halfWidth, 1.0f);
  EXPECT_FLOAT_EQ(pts.back().halfWidth, 4.0f);
  EXPECT_FLOAT_EQ(pts.back().alpha, 0.5f);
  for (const FlatPoint& p : pts) EXPECT_GE(p.halfWidth, 0.0f);
}

}  // namespace
}  // namespace ink
