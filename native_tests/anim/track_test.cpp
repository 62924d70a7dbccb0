#include "core/anim/track.hpp"

#include <gtest/gtest.h>

#include "core/anim/key_interpolation.hpp"

namespace ink {

namespace {

Key key(double frame, double value, KeyInterpolation how, double t = 0, double c = 0, double b = 0) {
  Key k;
  k.frame = frame;
  k.value = value;
  k.interpolation = how;
  k.tension = t;
  k.continuity = c;
  k.bias = b;
  return k;
}

Track track(std::vector<Key> keys) {
  Track t;
  t.target = {"i1", "position.x"};
  t.keys = std::move(keys);
  return t;
}

// The uniform Catmull-Rom spline through p0..p3 between p1 and p2.
double catmullRom(double p0, double p1, double p2, double p3, double s) {
  return 0.5 * (2 * p1 + (p2 - p0) * s + (2 * p0 - 5 * p1 + 4 * p2 - p3) * s * s +
                (3 * p1 - p0 - 3 * p2 + p3) * s * s * s);
}

// Slope in value per frame, one-sided from the left or right of `frame`.
double slopeLeft(const Track& t, double frame) { return (t.valueAt(frame) - t.valueAt(frame - 1e-4)) / 1e-4; }
double slopeRight(const Track& t, double frame) { return (t.valueAt(frame + 1e-4) - t.valueAt(frame)) / 1e-4; }

}  // namespace

// Keys:   10 ---------- 30        (frames 0 and 20)
TEST(Track, linear_midpoint_is_the_mean_of_its_keys) {
  Track t = track({key(0, 10, KeyInterpolation::Linear), key(20, 30, KeyInterpolation::Linear)});
  EXPECT_DOUBLE_EQ(t.valueAt(10), 20);
  EXPECT_DOUBLE_EQ(t.valueAt(5), 15);
  EXPECT_DOUBLE_EQ(t.valueAt(2.5), 12.5);
}

TEST(Track, before_the_first_key_and_after_the_last_it_holds_their_values) {
  Track t = track({key(4, 10, KeyInterpolation::Linear), key(8, 30, KeyInterpolation::Linear)});
  EXPECT_DOUBLE_EQ(t.valueAt(-100), 10);
  EXPECT_DOUBLE_EQ(t.valueAt(4), 10);
  EXPECT_DOUBLE_EQ(t.valueAt(8), 30);
  EXPECT_DOUBLE_EQ(t.valueAt(1000), 30);
}

TEST(Track, an_empty_track_does_not_animate_and_reads_zero) {
  Track t;
  EXPECT_FALSE(t.animates());
  EXPECT_EQ(t.valueAt(3), 0);
  t.keys.push_back(key(0, 5, KeyInterpolation::Linear));
  EXPECT_TRUE(t.animates());
  EXPECT_EQ(t.valueAt(3), 5);
}

TEST(Track, hold_keeps_the_value_until_the_next_key) {
  Track t = track({key(0, 1, KeyInterpolation::Hold), key(10, 7, KeyInterpolation::Linear),
                   key(20, 9, KeyInterpolation::Linear)});
  EXPECT_EQ(t.valueAt(0), 1);
  EXPECT_EQ(t.valueAt(9.999), 1);
  EXPECT_EQ(t.valueAt(10), 7);
  EXPECT_DOUBLE_EQ(t.valueAt(15), 8);
}

TEST(Track, ease_in_out_follows_smoothstep) {
  Track t = track({key(0, 100, KeyInterpolation::EaseInOut), key(40, 200, KeyInterpolation::Linear)});
  // 3s² - 2s³ at s = 1/4 is 0.15625, at 1/2 is 0.5, at 3/4 is 0.84375.
  EXPECT_DOUBLE_EQ(t.valueAt(10), 100 + 100 * 0.15625);
  EXPECT_DOUBLE_EQ(t.valueAt(20), 150);
  EXPECT_DOUBLE_EQ(t.valueAt(30), 100 + 100 * 0.84375);
}

TEST(Track, ease_in_out_starts_and_stops_with_zero_speed) {
  Track t = track({key(0, 0, KeyInterpolation::EaseInOut), key(10, 50, KeyInterpolation::Linear)});
  EXPECT_NEAR(slopeRight(t, 0), 0, 1e-2);
  EXPECT_NEAR(slopeLeft(t, 10), 0, 1e-2);
  EXPECT_GT(slopeRight(t, 5), 5);  // faster than linear in the middle
}

// Keys 0, 10, 4, 12 at frames 0, 10, 20, 30: the middle segment is Catmull-Rom.
TEST(Track, kochanek_bartels_with_zero_tcb_equals_catmull_rom_on_even_keys) {
  const auto kb = KeyInterpolation::KochanekBartels;
  Track t = track({key(0, 0, kb), key(10, 10, kb), key(20, 4, kb), key(30, 12, kb)});
  for (double s : {0.0, 0.25, 0.5, 0.8, 1.0})
    EXPECT_NEAR(t.valueAt(10 + 10 * s), catmullRom(0, 10, 4, 12, s), 1e-12) << "s = " << s;
}

TEST(Track, kochanek_bartels_passes_through_every_key) {
  const auto kb = KeyInterpolation::KochanekBartels;
  Track t = track({key(0, 3, kb, 0.3, -0.5, 0.2), key(7, -4, kb, -0.2, 0.4, -0.6), key(19, 8, kb, 0.5, 0.1, 0.9)});
  for (const Key& k : t.keys) EXPECT_DOUBLE_EQ(t.valueAt(k.frame), k.value);
}

TEST(Track, kochanek_bartels_with_tension_one_has_zero_tangents_like_ease_in_out) {
  const auto kb = KeyInterpolation::KochanekBartels;
  Track t = track({key(0, 0, kb, 1), key(10, 10, kb, 1), key(20, 4, kb, 1)});
  EXPECT_NEAR(t.valueAt(2.5), 10 * 0.15625, 1e-12);
  EXPECT_NEAR(t.valueAt(12.5), 10 + (4 - 10) * 0.15625, 1e-12);
  EXPECT_NEAR(slopeLeft(t, 10), 0, 1e-2);
  EXPECT_NEAR(slopeRight(t, 10), 0, 1e-2);
}

TEST(Track, kochanek_bartels_speed_is_continuous_across_unevenly_spaced_keys) {
  const auto kb = KeyInterpolation::KochanekBartels;
  Track t = track({key(0, 0, kb), key(5, 10, kb), key(25, 30, kb), key(30, 0, kb)});
  // Central difference over both neighbouring segments: (30 - 0) / 25 per frame at frame 5.
  EXPECT_NEAR(slopeLeft(t, 5), 30.0 / 25, 1e-3);
  EXPECT_NEAR(slopeRight(t, 5), 30.0 / 25, 1e-3);
  EXPECT_NEAR(slopeLeft(t, 25), slopeRight(t, 25), 1e-3);
}

TEST(Track, kochanek_bartels_end_keys_use_the_one_sided_difference) {
  const auto kb = KeyInterpolation::KochanekBartels;
  Track t = track({key(0, 0, kb), key(10, 20, kb), key(20, 20, kb)});
  EXPECT_EQ(kochanekBartelsTangents(t.keys, 0).outgoing, 20);
  EXPECT_EQ(kochanekBartelsTangents(t.keys, 2).incoming, 0);
  EXPECT_NEAR(slopeRight(t, 0), 2, 1e-3);  // 20 per 10-frame segment
}

// A peak: 0 at frame 0, 10 at frame 10, 0 at frame 20.
Track peak(double continuity) {
  const auto kb = KeyInterpolation::KochanekBartels;
  return track({key(0, 0, kb), key(10, 10, kb, 0, continuity), key(20, 0, kb)});
}

TEST(Track, negative_continuity_sharpens_the_key_into_a_corner_along_the_chords) {
  // c = -1: each segment's tangent at the peak is its own chord: a corner, the rise straight.
  EXPECT_NEAR(peak(-1).valueAt(5), 5, 1e-12);
  EXPECT_NEAR(slopeLeft(peak(-1), 10), 1, 1e-3);
  EXPECT_NEAR(slopeRight(peak(-1), 10), -1, 1e-3);
  // c = 0 is smooth and rounded: flat at the top, above the chord before it.
  EXPECT_NEAR(slopeLeft(peak(0), 10), 0, 1e-3);
  EXPECT_GT(peak(0).valueAt(5), 5);
}

TEST(Track, positive_continuity_makes_an_inverted_corner_that_overshoots_the_key) {
  EXPECT_GT(peak(1).valueAt(9), 10);
  EXPECT_GT(peak(1).valueAt(11), 10);
  EXPECT_LT(peak(0).valueAt(9), 10);
}

// A rise then a plateau: 0, 10, 10 at frames 0, 10, 20.
Track rise(double bias) {
  const auto kb = KeyInterpolation::KochanekBartels;
  return track({key(0, 0, kb), key(10, 10, kb, 0, 0, bias), key(20, 10, kb)});
}

TEST(Track, positive_bias_overshoots_after_the_key_negative_bias_anticipates_the_next) {
  // b = +1: the tangent at the key follows the segment before it, so the motion carries on.
  EXPECT_GT(rise(1).valueAt(12), rise(0).valueAt(12));
  EXPECT_GT(rise(0).valueAt(12), 10);
  // b = -1: the tangent follows the (flat) segment after it: no overshoot at all.
  EXPECT_NEAR(rise(-1).valueAt(12), 10, 1e-12);
  EXPECT_NEAR(rise(-1).valueAt(15), 10, 1e-12);
  EXPECT_GT(rise(-1).valueAt(8), rise(1).valueAt(8));  // and it arrives at the key flat
}

}  // namespace ink
