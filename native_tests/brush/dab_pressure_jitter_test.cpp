#include <gtest/gtest.h>

#include <cmath>

#include "core/brush/dab_hash.hpp"
#include "core/stroke/online_fitter.hpp"
#include "dab_fixtures.hpp"

namespace ink {
namespace {

using test::dabsOf;
using test::straightBrushStroke;

TEST(DabPressure, widths_and_alphas_of_the_path_set_radius_and_opacity) {
  Stroke s;
  s.style.brush.kind = BrushKind::Paint;
  s.style.color.a = 0.5f;
  const float w[4] = {2, 2, 10, 10}, a[4] = {1, 1, 0.2f, 0.2f};
  s.path.append(Cubic{{Vec2{0, 0}, Vec2{50, 0}, Vec2{100, 0}, Vec2{150, 0}}}, w, a);
  std::vector<Dab> dabs = dabsOf(s);
  EXPECT_FLOAT_EQ(dabs.front().radius, 1.0f);
  EXPECT_FLOAT_EQ(dabs.front().opacity, 0.5f);
  EXPECT_NEAR(dabs.back().radius, 5.0f, 1e-5);
  EXPECT_NEAR(dabs[dabs.size() - 2].opacity, 0.5f * 0.2f, 1e-3);  // the last whole dab
  for (const Dab& d : dabs) {
    double t = d.x / 150.0;  // uniform speed: parameter = x / length
    EXPECT_NEAR(d.radius, 0.5 * bernstein3(2, 2, 10, 10, t), 1e-4) << d.x;
    if (&d != &dabs.back()) EXPECT_NEAR(d.opacity, 0.5 * bernstein3(1, 1, 0.2, 0.2, t), 1e-5) << d.x;
  }
}

TEST(DabPressure, a_firmer_press_draws_bigger_dabs_through_the_pressure_curve) {
  PressureCurve curve;
  curve.minWidth = 2, curve.maxWidth = 20, curve.drivesOpacity = true, curve.minOpacity = 0.25f;
  OnlineFitter fitter(FitSettings{}, curve, Device::Pen);
  for (int i = 0; i <= 100; ++i) {
    Sample x;
    x.x = 3.0 * i, x.y = 0, x.pressure = float(i) / 100, x.time = 8.0 * i;
    fitter.add(x);
  }
  fitter.finish();
  Stroke s;
  s.style.pressure = curve;
  s.style.brush.kind = BrushKind::Paint;
  s.path = fitter.committed();
  std::vector<Dab> dabs = dabsOf(s);
  ASSERT_GT(dabs.size(), 20u);
  EXPECT_NEAR(dabs.front().radius, curve.width(0) / 2, 0.3);
  EXPECT_NEAR(dabs.back().radius, curve.width(1) / 2, 0.3);
  EXPECT_NEAR(dabs.front().opacity, curve.opacity(0), 0.05);
  // Near the middle of the line the pen pressed at one half.
  const Dab* mid = &dabs[0];
  for (const Dab& d : dabs) if (std::abs(d.x - 150) < std::abs(mid->x - 150)) mid = &d;
  EXPECT_NEAR(mid->radius, curve.width(0.5f) / 2, 0.3);
  EXPECT_NEAR(mid->opacity, curve.opacity(0.5f), 0.05);
}

TEST(DabJitter, jitter_is_the_same_on_every_call_and_different_per_seed) {
  Stroke s = straightBrushStroke({0, 0}, {200, 0}, 6.0f);
  s.style.brush.jitter = 0.5f;
  std::vector<Dab> once = dabsOf(s), again = dabsOf(s);
  EXPECT_EQ(once, again);
  double largest = 0;
  for (const Dab& d : once) {
    EXPECT_LE(std::abs(d.y), 0.5f * d.radius + 1e-4);  // within jitter x radius of the line
    largest = std::max(largest, double(std::abs(d.y)));
  }
  EXPECT_GT(largest, 0.3);
  s.style.brush.seed = 8;
  std::vector<Dab> other = dabsOf(s);
  int same = 0;
  for (std::size_t i = 0; i < once.size(); ++i) same += once[i].y == other[i].y;
  EXPECT_LT(same, 3);
}

TEST(DabJitter, editing_the_far_end_leaves_the_near_dabs_jitter_alone) {
  Stroke s = straightBrushStroke({0, 0}, {100, 0}, 6.0f);
  s.style.brush.jitter = 0.5f;
  std::vector<Dab> before = dabsOf(s);
  const float w[4] = {6, 6, 6, 6}, a[4] = {1, 1, 1, 1};
  s.path.append(Cubic{{Vec2{100, 0}, Vec2{130, 10}, Vec2{160, 40}, Vec2{170, 90}}}, w, a);
  std::vector<Dab> after = dabsOf(s);
  ASSERT_GT(after.size(), before.size());
  for (std::size_t i = 0; i + 1 < before.size(); ++i) EXPECT_EQ(after[i], before[i]) << i;
}

TEST(DabJitter, tip_angles_spread_round_the_circle_and_do_not_follow_position) {
  Stroke s = straightBrushStroke({0, 0}, {300, 0}, 4.0f);
  std::vector<Dab> here = dabsOf(s);
  Stroke moved = straightBrushStroke({57.3, -12.1}, {357.3, -12.1}, 4.0f);
  std::vector<Dab> there = dabsOf(moved);
  ASSERT_EQ(here.size(), there.size());
  double sumSin = 0, sumCos = 0;
  for (std::size_t i = 0; i < here.size(); ++i) {
    EXPECT_EQ(here[i].angle, there[i].angle);
    EXPECT_GE(here[i].angle, 0.0f);
    EXPECT_LT(here[i].angle, 6.2832f);
    sumSin += std::sin(here[i].angle), sumCos += std::cos(here[i].angle);
  }
  EXPECT_LT(std::hypot(sumSin, sumCos) / double(here.size()), 0.15);  // no preferred direction
}

TEST(DabJitter, stroke_seeds_come_from_ids_and_differ_between_neighbours) {
  EXPECT_EQ(dab::seedOf("s12"), dab::seedOf("s12"));
  EXPECT_NE(dab::seedOf("s12"), dab::seedOf("s13"));
  EXPECT_NE(dab::hash(1, 2, 0), dab::hash(1, 3, 0));
  EXPECT_NE(dab::hash(1, 2, 0), dab::hash(2, 2, 0));
}

}  // namespace
}  // namespace ink
