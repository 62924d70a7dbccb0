// The pieces the fitters are made of: one least-squares segment, reparameterisation, tangents,
// corner detection.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/stroke/fit/corners.hpp"
#include "core/stroke/fit/least_squares.hpp"
#include "core/stroke/fit/segment_fit.hpp"
#include "core/stroke/fit/tangents.hpp"

namespace ink::fit {

namespace {

FitPoints pointsOf(const std::vector<Vec2>& positions) {
  FitPoints pts;
  for (Vec2 p : positions) pts.push(p, 0.5f, PressureCurve{});
  return pts;
}

std::vector<Vec2> sampled(const Cubic& c, int n) {
  std::vector<Vec2> out;
  for (int i = 0; i <= n; ++i) out.push_back(c.at(double(i) / n));
  return out;
}

}  // namespace

TEST(SegmentFit, recovers_a_cubic_from_its_own_samples) {
  Cubic truth{{Vec2{0, 0}, Vec2{30, 60}, Vec2{90, 70}, Vec2{120, 10}}};
  FitPoints pts = pointsOf(sampled(truth, 60));
  Vec2 t0 = glm::normalize(truth.p[1] - truth.p[0]), t1 = glm::normalize(truth.p[3] - truth.p[2]);
  // Chord-length parameters alone are not good enough for a 1 px tolerance here...
  std::vector<double> u(pts.size());
  chordLengthParameters(pts.arc.data(), pts.size(), u.data());
  Cubic first = fitWithTangents(pts.p.data(), u.data(), pts.size(), t0, t1);
  EXPECT_GT(maxError(first, pts.p.data(), u.data(), pts.size()).distance, 1.0);
  // ...reparameterisation gets there.
  SegmentFit fit;
  fitSegment(pts, 0, pts.last(), t0, t1, 1.0, fit);
  EXPECT_LE(fit.error.distance, 1.0);
  for (int i = 0; i <= 200; ++i) {
    Vec2 q = truth.at(i / 200.0);
    EXPECT_LE(glm::distance(fit.curve.at(fit.curve.nearestT(q)), q), 1.0) << i;
  }
}

TEST(SegmentFit, reparameterisation_improves_on_chord_length) {
  // Uneven speed along the curve: chord-length parameters are off, Newton steps fix them.
  Cubic truth{{Vec2{0, 0}, Vec2{0, 80}, Vec2{100, 80}, Vec2{100, 0}}};
  std::vector<Vec2> positions;
  for (int i = 0; i <= 40; ++i) positions.push_back(truth.at(std::pow(i / 40.0, 1.7)));
  FitPoints pts = pointsOf(positions);
  Vec2 t0{0, 1}, t1{0, -1};
  std::vector<double> u(pts.size());
  chordLengthParameters(pts.arc.data(), pts.size(), u.data());
  Cubic first = fitWithTangents(pts.p.data(), u.data(), pts.size(), t0, t1);
  double before = maxError(first, pts.p.data(), u.data(), pts.size()).distance;
  SegmentFit fit;
  fitSegment(pts, 0, pts.last(), t0, t1, 1.5, fit);
  EXPECT_LT(fit.error.distance, before);
}

TEST(SegmentFit, two_points_make_a_straight_third_handles_segment) {
  FitPoints pts = pointsOf({Vec2{0, 0}, Vec2{9, 0}});
  SegmentFit fit;
  fitSegment(pts, 0, 1, Vec2{1, 0}, Vec2{1, 0}, 1.0, fit);
  EXPECT_EQ(fit.error.distance, 0.0);
  EXPECT_NEAR(fit.curve.p[1].x, 3.0, 1e-12);
  EXPECT_NEAR(fit.curve.p[2].x, 6.0, 1e-12);
}

TEST(InnerValues, a_linear_ramp_is_reproduced) {
  std::vector<float> v;
  std::vector<double> u;
  for (int i = 0; i <= 10; ++i) u.push_back(i / 10.0), v.push_back(float(2 + 3 * (i / 10.0)));
  float v1 = 0, v2 = 0;
  fitInnerValues(v.data(), u.data(), v.size(), 2.0f, 5.0f, v1, v2);
  EXPECT_NEAR(v1, 3.0f, 1e-4);
  EXPECT_NEAR(v2, 4.0f, 1e-4);
}

TEST(Tangents, digitiser_noise_barely_tilts_the_tangent) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.3, 0.3);
  std::vector<Vec2> line;
  for (int i = 0; i < 60; ++i) line.push_back(Vec2{0.7 * i, noise(rng)});
  FitPoints pts = pointsOf(line);
  double scale = 2.0;
  for (std::size_t i : {0ul, 30ul, 59ul}) {
    Vec2 t = i == 0 ? rightTangent(pts, i, scale)
                    : (i == 59 ? leftTangent(pts, i, scale) : centralTangent(pts, i, scale));
    EXPECT_GT(t.x, std::cos(20.0 * 3.14159265 / 180.0)) << i;
    EXPECT_NEAR(glm::length(t), 1.0, 1e-12);
  }
}

TEST(Corners, an_L_has_one_corner_at_its_elbow) {
  std::vector<Vec2> ell;
  for (int i = 0; i <= 40; ++i) ell.push_back(Vec2{i, 0});
  for (int i = 1; i <= 40; ++i) ell.push_back(Vec2{40, i});
  FitPoints pts = pointsOf(ell);
  CornerDetector corners(3.0, 70.0);
  corners.update(pts, true);
  int count = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) count += corners.isCorner(i);
  EXPECT_EQ(count, 1);
  EXPECT_TRUE(corners.isCorner(40));
}

TEST(Corners, noise_on_a_straight_line_is_not_a_corner) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-0.5, 0.5);
  std::vector<Vec2> line;
  for (int i = 0; i < 300; ++i) line.push_back(Vec2{0.8 * i + noise(rng), noise(rng)});
  FitPoints pts = pointsOf(line);
  CornerDetector corners(3.0, 70.0);
  corners.update(pts, true);
  for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_FALSE(corners.isCorner(i)) << i;
}

TEST(Corners, a_settled_status_never_changes) {
  std::vector<Vec2> zigzag;
  for (int i = 0; i < 200; ++i) zigzag.push_back(Vec2{i, (i / 20) % 2 ? 20.0 - i % 20 : i % 20});
  FitPoints all = pointsOf(zigzag), growing;
  CornerDetector whole(3.0, 70.0), live(3.0, 70.0);
  whole.update(all, true);
  for (Vec2 p : zigzag) {
    growing.push(p, 0.5f, PressureCurve{});
    live.update(growing, false);
    for (std::size_t i = 0; i < live.settled(); ++i)
      ASSERT_EQ(live.isCorner(i), whole.isCorner(i)) << i;
  }
  EXPECT_GT(live.settled(), 150u);
}

}  // namespace ink::fit
