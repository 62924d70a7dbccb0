// Input the pen should never produce but sometimes does: taps, repeats, NaN, huge coordinates,
// absurd lengths. Each gives a sensible path and never NaN.
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/stroke/online_fitter.hpp"
#include "native_tests/stroke/path_distance.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink {

namespace {

bool allFinite(const StrokePath& path) {
  for (Vec2 p : path.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  for (float w : path.widths)
    if (!std::isfinite(w)) return false;
  for (float a : path.alphas)
    if (!std::isfinite(a)) return false;
  return path.widths.size() == path.points.size() && path.alphas.size() == path.points.size();
}

void expectDot(const StrokePath& path, Vec2 at) {
  EXPECT_EQ(path.segmentCount(), 0u);
  ASSERT_EQ(path.points.size(), 1u);
  EXPECT_EQ(path.points[0], at);
  EXPECT_EQ(path.widths.size(), 1u);
  EXPECT_EQ(path.alphas.size(), 1u);
}

double seconds(const std::function<void()>& fn) {
  auto t0 = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(OnlineFitterDegenerate, a_single_tap_is_a_dot) {
  const auto& s = test::corpus().at("onePoint");
  OnlineFitter fitter = test::fitOnline(s);
  expectDot(fitter.committed(), Vec2{s[0].x, s[0].y});
  OnlineFitter drawing(FitSettings{}, PressureCurve{}, Device::Pen);
  drawing.add(s[0]);
  expectDot(drawing.current(), Vec2{s[0].x, s[0].y});
}

TEST(OnlineFitterDegenerate, two_points_make_one_straight_segment) {
  const auto& s = test::corpus().at("twoPoints");
  OnlineFitter fitter = test::fitOnline(s);
  const StrokePath& path = fitter.committed();
  ASSERT_EQ(path.segmentCount(), 1u);
  EXPECT_TRUE(allFinite(path));
  for (Vec2 p : path.points) EXPECT_NEAR(p.x, 10.0, 1e-9);  // on the line x = 10
}

TEST(OnlineFitterDegenerate, two_equal_points_are_a_dot) {
  const auto& s = test::corpus().at("twoEqualPoints");
  OnlineFitter fitter = test::fitOnline(s);
  expectDot(fitter.committed(), Vec2{1, 1});
  EXPECT_EQ(fitter.samples().size(), 2u);
}

TEST(OnlineFitterDegenerate, repeated_samples_fit_like_the_distinct_ones) {
  const auto& s = test::corpus().at("withDuplicates");
  OnlineFitter fitter = test::fitOnline(s);
  EXPECT_TRUE(allFinite(fitter.committed()));
  EXPECT_GE(fitter.committedSegments(), 1u);
  EXPECT_LE(test::worstDistance(fitter.committed(), s), 1.0 + 1e-6);
}

TEST(OnlineFitterDegenerate, only_repeats_make_a_dot) {
  OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
  for (int i = 0; i < 50; ++i) fitter.add(Sample{5, 7, 0.5f, 0, 0, 4.0 * i});
  fitter.finish();
  expectDot(fitter.committed(), Vec2{5, 7});
}

TEST(OnlineFitterDegenerate, non_finite_positions_are_dropped_and_bad_pressure_clamped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
  EXPECT_TRUE(fitter.add(Sample{0, 0, 0.5f}));
  EXPECT_FALSE(fitter.add(Sample{nan, 3, 0.5f}));
  EXPECT_FALSE(fitter.add(Sample{3, inf, 0.5f}));
  EXPECT_TRUE(fitter.add(Sample{10, 0, std::numeric_limits<float>::quiet_NaN()}));
  EXPECT_TRUE(fitter.add(Sample{20, 1, 7.0f}));
  EXPECT_TRUE(fitter.add(Sample{30, 0, -2.0f}));
  fitter.finish();
  ASSERT_EQ(fitter.samples().size(), 4u);
  EXPECT_EQ(fitter.samples()[1].pressure, fit::kDefaultPressure);
  EXPECT_EQ(fitter.samples()[2].pressure, 1.0f);
  EXPECT_EQ(fitter.samples()[3].pressure, 0.0f);
  EXPECT_TRUE(allFinite(fitter.committed()));
  EXPECT_LE(test::worstDistance(fitter.committed(), fitter.samples()), 1.0 + 1e-6);
}

TEST(OnlineFitterDegenerate, enormous_coordinates_still_fit_within_tolerance) {
  for (const auto& name : {"hey", "scribble"}) {
    std::vector<Sample> far = test::corpus().at(name);
    for (Sample& s : far) s.x += 1e7, s.y -= 1e7;
    OnlineFitter fitter = test::fitOnline(far);
    EXPECT_TRUE(allFinite(fitter.committed()));
    EXPECT_LE(test::worstDistance(fitter.committed(), far), 1.0 + 1e-5) << name;
    OnlineFitter near = test::fitOnline(test::corpus().at(name));
    EXPECT_EQ(fitter.committedSegments(), near.committedSegments()) << name;
  }
}

TEST(OnlineFitterDegenerate, long_strokes_take_linear_time) {
  auto fitAll = [](int n) {
    std::vector<Sample> stroke = test::longStroke(n);
    return seconds([&] {
      OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
      for (std::size_t i = 0; i < stroke.size(); ++i) {
        fitter.add(stroke[i]);
        if (i % 4 == 0) fitter.current();
      }
      fitter.finish();
    });
  };
  double small = fitAll(5000), large = fitAll(20000);
  // Four times the samples: linear is ~4x, quadratic would be ~16x.
  EXPECT_LT(large, 8.0 * small + 0.01);
}

TEST(OnlineFitterDegenerate, dense_samples_on_a_line_stay_bounded) {
  // 20,000 samples 0.01 px apart along a straight line: one tail is capped, not quadratic.
  OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
  double t = seconds([&] {
    for (int i = 0; i < 20000; ++i) fitter.add(Sample{0.01 * i, 0, 0.5f, 0, 0, 1.0 * i});
    fitter.finish();
  });
  EXPECT_LT(t, 1.0);
  EXPECT_TRUE(allFinite(fitter.committed()));
  EXPECT_LE(test::worstDistance(fitter.committed(), fitter.samples()), 1.0 + 1e-6);
}

}  // namespace ink
