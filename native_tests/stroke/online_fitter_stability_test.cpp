// What the animator sees while drawing: committed segments never move, joins are smooth unless
// they are corners, and the result does not depend on how samples were batched into frames.
#include <cmath>

#include <gtest/gtest.h>

#include "core/stroke/online_fitter.hpp"
#include "native_tests/stroke/path_distance.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink {

namespace {

double turnBetween(Vec2 a, Vec2 b) { return std::atan2(std::abs(cross(a, b)), glm::dot(a, b)); }

// Direction leaving / arriving at a segment end, skipping coincident control points.
Vec2 startDirection(const Cubic& c) {
  for (int k = 1; k < 4; ++k)
    if (c.p[k] != c.p[0]) return c.p[k] - c.p[0];
  return Vec2{0, 0};
}
Vec2 endDirection(const Cubic& c) {
  for (int k = 2; k >= 0; --k)
    if (c.p[k] != c.p[3]) return c.p[3] - c.p[k];
  return Vec2{0, 0};
}

}  // namespace

TEST(OnlineFitter, committed_segments_never_change) {
  for (const auto& name : test::drawnStrokeNames()) {
    OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
    StrokePath before;
    std::size_t grew = 0;
    for (const Sample& s : test::corpus().at(name)) {
      fitter.add(s);
      const StrokePath& now = fitter.committed();
      ASSERT_GE(now.points.size(), before.points.size()) << name;
      for (std::size_t i = 0; i < before.points.size(); ++i) {
        ASSERT_EQ(now.points[i], before.points[i]) << name << " point " << i;
        ASSERT_EQ(now.widths[i], before.widths[i]) << name << " width " << i;
        ASSERT_EQ(now.alphas[i], before.alphas[i]) << name << " alpha " << i;
      }
      if (now.points.size() > before.points.size()) ++grew;
      before = now;
    }
    // Segments are committed while drawing, not all at pen-up.
    EXPECT_GT(grew, 2u) << name;
    fitter.finish();
    for (std::size_t i = 0; i < before.points.size(); ++i)
      ASSERT_EQ(fitter.committed().points[i], before.points[i]) << name;
  }
}

TEST(OnlineFitter, current_starts_with_the_committed_segments) {
  OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
  for (const Sample& s : test::corpus().at("waves")) {
    fitter.add(s);
    StrokePath shown = fitter.current();
    const StrokePath& fixed = fitter.committed();
    ASSERT_GE(shown.points.size(), fixed.points.size());
    for (std::size_t i = 0; i < fixed.points.size(); ++i)
      ASSERT_EQ(shown.points[i], fixed.points[i]);
    ASSERT_LE(test::worstDistance(shown, fitter.samples()), 1.0 + 1e-6);
  }
}

TEST(OnlineFitter, smooth_joins_are_G1) {
  for (const auto& name : test::drawnStrokeNames()) {
    OnlineFitter fitter = test::fitOnline(test::corpus().at(name));
    const StrokePath& path = fitter.committed();
    ASSERT_EQ(fitter.cornerJoins().size() + 1, path.segmentCount()) << name;
    std::size_t smooth = 0;
    for (std::size_t j = 0; j + 1 < path.segmentCount(); ++j) {
      if (fitter.cornerJoins()[j]) continue;
      ++smooth;
      EXPECT_LE(turnBetween(endDirection(path.segment(j)), startDirection(path.segment(j + 1))),
                1e-6)
          << name << " join " << j;
    }
    EXPECT_GT(smooth, 0u) << name;
  }
}

TEST(OnlineFitter, corners_stay_sharp) {
  OnlineFitter fitter = test::fitOnline(test::corpus().at("corners"));
  const StrokePath& path = fitter.committed();
  int sharp = 0;
  for (std::size_t j = 0; j + 1 < path.segmentCount(); ++j) {
    double turn = turnBetween(endDirection(path.segment(j)), startDirection(path.segment(j + 1)));
    if (fitter.cornerJoins()[j] && turn > 30.0 * 3.14159265358979 / 180.0) ++sharp;
  }
  EXPECT_GE(sharp, 3);
}

TEST(OnlineFitter, a_join_the_g1_tangent_cannot_leave_becomes_a_corner) {
  // Turn-angle detection switched off: where a tail of a few samples cannot leave a join along
  // the G1 tangent, the join becomes a corner (free tangent) instead of starting a run of tiny
  // segments, so the segment count stays that of the fit with corner detection on.
  const auto& samples = test::corpus().at("corners");
  FitSettings settings;
  settings.cornerAngle = 180;
  OnlineFitter blind = test::fitOnline(samples, settings);
  OnlineFitter seeing = test::fitOnline(samples);
  int freed = 0;
  for (bool corner : blind.cornerJoins()) freed += corner;
  EXPECT_GE(freed, 3);
  EXPECT_LE(double(blind.committedSegments()), 1.1 * double(seeing.committedSegments()));
  EXPECT_LE(test::worstDistance(blind.committed(), samples), 1.0 + 1e-6);
}

TEST(OnlineFitter, a_smooth_circle_has_no_corners) {
  std::vector<Sample> circle;
  for (int i = 0; i <= 400; ++i) {
    double a = 2.0 * 3.14159265358979 * i / 400.0 * 0.9;
    circle.push_back(Sample{200 + 100 * std::cos(a), 200 + 100 * std::sin(a), 0.5f, 0, 0, 4.0 * i});
  }
  OnlineFitter fitter = test::fitOnline(circle);
  for (bool corner : fitter.cornerJoins()) EXPECT_FALSE(corner);
  EXPECT_LE(fitter.committedSegments(), 4u);
}

TEST(OnlineFitter, same_result_however_samples_are_batched) {
  const auto& samples = test::corpus().at("scribble");
  OnlineFitter oneByOne = test::fitOnline(samples);
  for (std::size_t frame : {3u, 7u, 50u}) {
    OnlineFitter batched(FitSettings{}, PressureCurve{}, Device::Pen);
    std::vector<StrokePath> shown;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      batched.add(samples[i]);
      if ((i + 1) % frame == 0) shown.push_back(batched.current());
    }
    batched.finish();
    EXPECT_EQ(batched.committed(), oneByOne.committed()) << "frames of " << frame;
    EXPECT_EQ(batched.cornerJoins(), oneByOne.cornerJoins());
  }
}

}  // namespace ink
