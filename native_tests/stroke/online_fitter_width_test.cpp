// Widths and opacities follow the pen's pressure, through the pressure curve.
#include <gtest/gtest.h>

#include "core/stroke/online_fitter.hpp"
#include "native_tests/stroke/path_distance.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink {

namespace {

float rampPressure(double x) { return float(0.1 + 0.8 * x / 200.0); }

// A straight stroke along x, pressing harder and harder.
std::vector<Sample> lightThenHeavy() {
  std::vector<Sample> out;
  for (int i = 0; i <= 200; ++i) out.push_back(Sample{1.0 * i, 0, rampPressure(i), 0, 0, 4.0 * i});
  return out;
}

float widthNear(const StrokePath& path, double x) {
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    Cubic c = path.segment(i);
    if (c.p[0].x <= x && x <= c.p[3].x) return path.widthAt(i, c.nearestT(Vec2{x, 0}));
  }
  return -1;
}

}  // namespace

TEST(OnlineFitterWidth, higher_pressure_draws_wider) {
  PressureCurve pen;
  OnlineFitter fitter = test::fitOnline(lightThenHeavy(), FitSettings{}, pen, Device::Pen);
  const StrokePath& path = fitter.committed();
  float light = widthNear(path, 30), heavy = widthNear(path, 170);
  EXPECT_NEAR(light, pen.width(rampPressure(30)), 0.1);
  EXPECT_NEAR(heavy, pen.width(rampPressure(170)), 0.1);
  EXPECT_GT(heavy, light + 2.0f);
}

TEST(OnlineFitterWidth, opacity_follows_pressure_when_asked) {
  PressureCurve pen;
  pen.drivesOpacity = true;
  OnlineFitter fitter = test::fitOnline(lightThenHeavy(), FitSettings{}, pen, Device::Pen);
  const StrokePath& path = fitter.committed();
  EXPECT_LT(path.alphas.front(), path.alphas.back());
}

TEST(OnlineFitterWidth, a_mouse_draws_constant_width) {
  PressureCurve pen;
  OnlineFitter fitter = test::fitOnline(lightThenHeavy(), FitSettings{}, pen, Device::Mouse);
  for (float w : fitter.committed().widths) EXPECT_EQ(w, pen.maxWidth);
  for (float a : fitter.committed().alphas) EXPECT_EQ(a, 1.0f);
  OnlineFitter touch = test::fitOnline(lightThenHeavy(), FitSettings{}, pen, Device::Touch);
  for (float w : touch.committed().widths) EXPECT_EQ(w, pen.maxWidth);
}

TEST(OnlineFitterWidth, widths_are_continuous_across_joins) {
  OnlineFitter fitter = test::fitOnline(test::corpus().at("waves"));
  const StrokePath& path = fitter.committed();
  ASSERT_GE(path.segmentCount(), 2u);
  for (std::size_t i = 0; i + 1 < path.segmentCount(); ++i)
    EXPECT_EQ(path.widthAt(i, 1.0), path.widthAt(i + 1, 0.0));
}

}  // namespace ink
