// The pen's tilt on paint and air tips: Pointer Events tilt to the pen's lean, the lean kept
// along the stroke, and each dab's tip turned to the azimuth and stretched by the altitude.
#include <gtest/gtest.h>

#include <cmath>

#include "core/model/inbetween_cache.hpp"
#include "core/stroke/pen_lean.hpp"
#include "dab_fixtures.hpp"

namespace ink {
namespace {

using test::dabsOf;
using test::straightBrushStroke;

constexpr double kPi = 3.141592653589793;

// A stroke along y = 0 from x = 0 to 200 whose pen's azimuth turns from `fromDeg` to `toDeg`
// at a constant altitude of 45 degrees (Pointer Events tilt: tan tiltX = x / z, tan tiltY = y / z).
Stroke turningStroke(double fromDeg, double toDeg, BrushKind kind = BrushKind::Paint) {
  Stroke s = straightBrushStroke({0, 0}, {200, 0}, 10.0f, kind);
  for (int i = 0; i <= 100; ++i) {
    const double az = (fromDeg + (toDeg - fromDeg) * i / 100.0) * kPi / 180;
    // altitude 45: the pen's unit direction (cos az / sqrt 2, sin az / sqrt 2, 1 / sqrt 2)
    const double tx = std::atan(std::cos(az)) * 180 / kPi, ty = std::atan(std::sin(az)) * 180 / kPi;
    s.samples.push_back({2.0 * i, 0, 0.5f, float(tx), float(ty), 5.0 * i});
  }
  s.lean = leanFromSamples(s.samples);
  return s;
}

double wrapped(double a) { return std::remainder(a, 2 * kPi); }

TEST(PenLean, tilt_converts_to_azimuth_and_altitude_as_pointer_events_define_them) {
  EXPECT_EQ(leanOfTilt(0, 0), Vec2(0, 0));  // upright
  Vec2 right = leanOfTilt(45, 0);           // leaning right, 45 degrees above the paper
  EXPECT_NEAR(right.x, std::cos(kPi / 4), 1e-9);
  EXPECT_NEAR(right.y, 0, 1e-12);
  Vec2 down = leanOfTilt(0, 30);  // towards the user (scene y down), 60 degrees above the paper
  EXPECT_NEAR(down.y, std::cos(kPi / 3), 1e-9);
  // Both planes at 45 degrees: azimuth 45, tan(altitude) = 1 / sqrt(2).
  Vec2 both = leanOfTilt(45, 45);
  EXPECT_NEAR(std::atan2(both.y, both.x), kPi / 4, 1e-9);
  EXPECT_NEAR(glm::length(both), std::cos(std::atan(1 / std::sqrt(2.0))), 1e-9);
  Vec2 flat = leanOfTilt(-90, 90);  // lying flat: finite, length 1
  EXPECT_NEAR(glm::length(flat), 1.0, 1e-9);
  EXPECT_EQ(leanOfTilt(NAN, 3), Vec2(0, 0));
}

TEST(PenLean, a_mouse_or_an_upright_pen_keeps_no_lean_and_tracks_are_evenly_spaced) {
  Stroke upright = straightBrushStroke({0, 0}, {100, 0}, 4.0f);
  for (int i = 0; i <= 10; ++i) upright.samples.push_back({10.0 * i, 0, 0.5f, 0, 0, 5.0 * i});
  EXPECT_TRUE(leanFromSamples(upright.samples).empty());
  Stroke s = turningStroke(0, 90);
  ASSERT_EQ(s.lean.size() % 2, 0u);
  EXPECT_NEAR(double(s.lean.size() / 2), 200 / kLeanKnotSpacing + 1, 1.0);
  EXPECT_NEAR(leanAt(s.lean, 0).x, std::cos(kPi / 4), 0.02);
  EXPECT_NEAR(leanAt(s.lean, 1).y, std::cos(kPi / 4), 0.02);
}

TEST(DabTilt, off_by_default_tips_stay_round_and_unturned_by_the_pen) {
  Stroke s = turningStroke(0, 90);
  std::vector<Dab> dabs = dabsOf(s);
  Stroke upright = s;
  upright.lean.clear();
  std::vector<Dab> same = dabsOf(upright);
  ASSERT_EQ(dabs.size(), same.size());
  for (std::size_t k = 0; k < dabs.size(); ++k) {
    EXPECT_EQ(dabs[k].stretch, 1.0f);
    EXPECT_EQ(dabs[k].angle, same[k].angle);  // the random tip angle, not the pen's
  }
}

TEST(DabTilt, a_dabs_tip_turns_with_the_pens_azimuth_along_the_stroke) {
  for (BrushKind kind : {BrushKind::Paint, BrushKind::Air}) {
    Stroke s = turningStroke(0, 90, kind);
    s.style.brush.tiltTurns = true;
    std::vector<Dab> dabs = dabsOf(s);
    ASSERT_GT(dabs.size(), 50u);
    for (const Dab& d : dabs) {
      const double expected = (d.x / 200.0) * kPi / 2;  // the azimuth where the dab lies
      EXPECT_NEAR(wrapped(d.angle - expected), 0, 0.05) << d.x;
      EXPECT_EQ(d.stretch, 1.0f);  // turning alone does not stretch
    }
  }
}

TEST(DabTilt, stretch_follows_the_altitude_and_the_setting) {
  Stroke s = turningStroke(30, 30);
  s.style.brush.tiltStretch = 1;
  // altitude 45: a round nib's footprint is 1 / sin 45 = 1.414 long.
  for (const Dab& d : dabsOf(s)) {
    EXPECT_NEAR(d.stretch, std::sqrt(2.0), 0.02);
    EXPECT_NEAR(wrapped(d.angle - kPi / 6), 0, 0.02);  // a stretched tip lies along the lean
  }
  s.style.brush.tiltStretch = 0.5f;
  for (const Dab& d : dabsOf(s)) EXPECT_NEAR(d.stretch, 1 + 0.5 * (std::sqrt(2.0) - 1), 0.02);
  EXPECT_EQ(tipPose(leanOfTilt(89.9, 0), s.style.brush).stretch, 1 + 0.5f * 3);  // at most 4x
}

TEST(DabTilt, in_betweens_of_two_leaning_extremes_turn_the_tip_without_popping) {
  Model m = makeModel("arm", "Arm");
  Stroke a = turningStroke(0, 0), b = turningStroke(80, 80);
  a.id = b.id = "stroke";
  a.style.brush.tiltTurns = b.style.brush.tiltTurns = true;
  a.style.brush.tiltStretch = b.style.brush.tiltStretch = 1;
  b.samples.resize(60);  // a shorter track: resampled to blend
  b.lean = leanFromSamples(b.samples);
  m.extremes.push_back({"e0", {0, 0}, {a}});
  m.extremes.push_back({"e1", {30, 0}, {b}});
  InbetweenCache cache;
  cache.build(m);
  auto middleDab = [&](double yaw) {
    std::vector<Stroke> drawing;
    cache.evaluate({yaw, 0}, drawing);
    std::vector<Dab> dabs = dabsOf(drawing.at(0));
    return dabs[dabs.size() / 2];
  };
  Dab before = middleDab(0);
  EXPECT_NEAR(before.angle, 0, 0.02);
  double largest = 0;
  for (double yaw = 0.1; yaw <= 30 + 1e-9; yaw += 0.1) {
    Dab now = middleDab(yaw);
    largest = std::max(largest, std::abs(wrapped(now.angle - before.angle)));
    EXPECT_LT(std::abs(now.stretch - before.stretch), 0.02) << yaw;
    before = now;
  }
  EXPECT_NEAR(wrapped(before.angle - 80 * kPi / 180), 0, 0.02);
  EXPECT_LT(largest, 0.03);  // 300 frames over 80 degrees: no jump
}

}  // namespace
}  // namespace ink
