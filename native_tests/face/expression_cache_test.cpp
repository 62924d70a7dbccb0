// The blend of a model with facial emotion channels (core/face/expression_cache.hpp;
// docs/faces.md, "Blend and mixing"): one channel is the linear blend of its axis, a drawn
// intermediate version takes priority, two channels of one part add their displacements from the
// neutral, and a part's curves never feel another part's emotions.
#include <cmath>

#include <gtest/gtest.h>

#include "core/face/emotion_channels.hpp"
#include "core/face/expression_cache.hpp"
#include "face_models.hpp"

namespace ink {

namespace {
using test::curveOf;
using test::face;

std::vector<Stroke> drawn(const Model& m, std::vector<double> coords) {
  ExpressionCache cache;
  cache.build(m);
  std::vector<Stroke> out;
  cache.evaluate(coords, out);
  return out;
}

// The mouth of extreme (yaw, smile, frown, squint) of the model.
const Stroke& mouthOf(const Model& m, double yaw, double smile, double frown) {
  return curveOf(test::extremeAt(m, yaw, smile, frown, 0).curves, "m1");
}

void expectNear(const Stroke& got, const std::vector<Vec2>& points, const std::vector<float>& widths) {
  ASSERT_EQ(got.path.points.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(got.path.points[i].x, points[i].x, 1e-9) << i;
    EXPECT_NEAR(got.path.points[i].y, points[i].y, 1e-9) << i;
    EXPECT_NEAR(got.path.widths[i], widths[i], 1e-5) << i;
  }
}

// a + t (b - a), point by point.
std::vector<Vec2> lerp(const Stroke& a, const Stroke& b, double t) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < a.path.points.size(); ++i)
    out.push_back(a.path.points[i] + t * (b.path.points[i] - a.path.points[i]));
  return out;
}
std::vector<float> lerpWidths(const Stroke& a, const Stroke& b, double t) {
  std::vector<float> out;
  for (std::size_t i = 0; i < a.path.widths.size(); ++i)
    out.push_back(float(a.path.widths[i] + t * (b.path.widths[i] - a.path.widths[i])));
  return out;
}
}  // namespace

TEST(ExpressionCache, one_channel_active_is_the_linear_blend_of_its_axis) {
  const Model m = face();
  const Stroke& neutral = mouthOf(m, 0, 0, 0);
  const Stroke& smile = mouthOf(m, 0, 100, 0);
  for (double degree : {10.0, 30.0, 75.0}) {
    SCOPED_TRACE(degree);
    const std::vector<Stroke> d = drawn(m, {0, 0, degree, 0, 0});
    expectNear(curveOf(d, "m1"), lerp(neutral, smile, degree / 100), lerpWidths(neutral, smile, degree / 100));
  }
  // At the drawn degrees the drawing is the drawn version itself.
  EXPECT_EQ(curveOf(drawn(m, {0, 0, 100, 0, 0}), "m1").path, smile.path);
  EXPECT_EQ(curveOf(drawn(m, {0, 0, 0, 0, 0}), "m1").path, neutral.path);
}

TEST(ExpressionCache, fifty_percent_between_0_and_100_is_their_average) {
  const Model m = face();
  const Stroke& neutral = mouthOf(m, 0, 0, 0);
  const Stroke& frown = mouthOf(m, 0, 0, 100);
  const Stroke got = curveOf(drawn(m, {0, 0, 0, 50, 0}), "m1");
  std::vector<Vec2> average;
  for (std::size_t i = 0; i < neutral.path.points.size(); ++i)
    average.push_back((neutral.path.points[i] + frown.path.points[i]) / 2.0);
  expectNear(got, average, lerpWidths(neutral, frown, 0.5));
}

TEST(ExpressionCache, a_drawn_40_percent_version_takes_priority_at_40) {
  const Model m = face(true);
  const Stroke& drawn40 = curveOf(test::extremeAt(m, 0, 40, 0, 0).curves, "m1");
  EXPECT_EQ(curveOf(drawn(m, {0, 0, 40, 0, 0}), "m1").path, drawn40.path);
  // Between 40 and 100 the blend runs from the drawn 40 % to the 100 %.
  const Stroke& smile = mouthOf(m, 0, 100, 0);
  expectNear(curveOf(drawn(m, {0, 0, 70, 0, 0}), "m1"), lerp(drawn40, smile, 0.5), lerpWidths(drawn40, smile, 0.5));
}

TEST(ExpressionCache, two_channels_of_one_part_mix_by_summed_displacements_from_the_neutral_at_that_viewpoint) {
  const Model m = face();
  for (double yaw : {0.0, 90.0, 45.0}) {
    SCOPED_TRACE(yaw);
    // The neutral, smile and frown at this yaw, each on its own (one channel: its blend).
    const Stroke n = curveOf(drawn(m, {yaw, 0, 0, 0, 0}), "m1");
    const Stroke s = curveOf(drawn(m, {yaw, 0, 60, 0, 0}), "m1");
    const Stroke f = curveOf(drawn(m, {yaw, 0, 0, 30, 0}), "m1");
    const Stroke both = curveOf(drawn(m, {yaw, 0, 60, 30, 0}), "m1");
    std::vector<Vec2> sum;
    std::vector<float> widths;
    for (std::size_t i = 0; i < n.path.points.size(); ++i) {
      sum.push_back(n.path.points[i] + (s.path.points[i] - n.path.points[i]) + (f.path.points[i] - n.path.points[i]));
      widths.push_back(n.path.widths[i] + (s.path.widths[i] - n.path.widths[i]) + (f.path.widths[i] - n.path.widths[i]));
    }
    expectNear(both, sum, widths);
    EXPECT_NE(both.path, s.path);
    EXPECT_NE(both.path, f.path);
  }
}

TEST(ExpressionCache, a_parts_curves_ignore_other_parts_emotion_channels_bit_for_bit) {
  const Model m = face();
  for (std::vector<double> coords : {std::vector<double>{0, 0, 0, 0, 0}, {30, 0, 60, 20, 0}, {90, 0, 100, 0, 0}}) {
    const std::vector<Stroke> before = drawn(m, coords);
    for (double squint : {25.0, 100.0}) {
      coords[test::kSquint] = squint;
      const std::vector<Stroke> after = drawn(m, coords);
      EXPECT_EQ(curveOf(after, "m1"), curveOf(before, "m1")) << "the eyes' channel moves no point of the mouth";
      EXPECT_NE(curveOf(after, "y1").path, curveOf(before, "y1").path) << "it moves the eyes";
    }
    coords[test::kSquint] = 0;
  }
  // And the mouth's channels leave the eyes alone.
  EXPECT_EQ(curveOf(drawn(m, {45, 0, 0, 0, 50}), "y1"), curveOf(drawn(m, {45, 0, 80, 40, 50}), "y1"));
}

TEST(ExpressionCache, curves_outside_every_part_ignore_the_emotion_channels) {
  const Model m = face();
  const Stroke outline = curveOf(drawn(m, {20, 0, 0, 0, 0}), "h1");
  EXPECT_EQ(curveOf(drawn(m, {20, 0, 100, 50, 70}), "h1"), outline);
  // Even though the emotional versions drew it elsewhere.
  Model moved = m;
  for (Extreme& e : moved.extremes)
    if (!extremeShowsPart(moved, e, "")) e.curves[0].path.points[0].x += 500;
  EXPECT_EQ(curveOf(drawn(moved, {20, 0, 100, 50, 70}), "h1"), outline);
}

TEST(ExpressionCache, the_drawing_order_is_the_base_drawings) {
  Model m = face();
  // In the smile the mouth was drawn at the back; the base (neutral) order still holds.
  for (Extreme& e : m.extremes)
    if (e.coords[test::kSmile] == 100) std::swap(e.curves[0], e.curves[1]);
  const std::vector<Stroke> d = drawn(m, {0, 0, 100, 0, 0});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].id, "h1");
  EXPECT_EQ(d[1].id, "m1");
  EXPECT_EQ(d[2].id, "y1");
}

TEST(ExpressionCache, a_model_without_emotion_channels_draws_exactly_as_the_inbetween_cache) {
  Model m = face();
  for (Channel& c : m.channels) c.partIds.clear();  // the same channels, of the whole model
  m.channels[test::kSmile].max = 100;
  ExpressionCache expressions;
  expressions.build(m);
  EXPECT_FALSE(expressions.mixesEmotions());
  InbetweenCache plain;
  plain.build(m);
  for (const std::vector<double>& coords : {std::vector<double>{0, 0, 0, 0, 0}, {45, 0, 30, 0, 0}, {90, 0, 0, 100, 0},
                                            {10, 0, 0, 0, 40}}) {
    std::vector<Stroke> a, b;
    expressions.evaluate(coords, a);
    plain.evaluate(coords, b);
    EXPECT_EQ(a, b);
    expressions.evaluateExtreme(coords, a);
    plain.evaluateExtreme(coords, b);
    EXPECT_EQ(a, b);
    EXPECT_EQ(expressions.blend(coords).weights.size(), plain.blend(coords).weights.size());
  }
}

TEST(ExpressionCache, nan_or_missing_coords_are_the_channels_defaults) {
  const Model m = face();
  const double nan = std::nan("");
  const std::vector<Stroke> neutral = drawn(m, {30, 0, 0, 0, 0});
  EXPECT_EQ(drawn(m, {30, 0, nan, nan, nan}), neutral);
  EXPECT_EQ(drawn(m, {30}), neutral);
  EXPECT_EQ(drawn(m, {30, 0, 60}), drawn(m, {30, 0, 60, 0, 0}));
  EXPECT_EQ(drawn(m, {nan, nan, nan, nan, nan}), drawn(m, {0, 0, 0, 0, 0}));
  EXPECT_EQ(drawn(m, {}).size(), 3u);
}

TEST(ExpressionCache, placing_the_drawing_moves_the_mixed_parts_too) {
  const Model m = face();
  ExpressionCache cache;
  cache.build(m);
  DrawingTransform place;
  place.origin = {100, 50};
  place.identity = false;
  std::vector<Stroke> at, moved;
  cache.evaluate({45, 0, 60, 30, 20}, at);
  const std::size_t n = cache.evaluateInto({45, 0, 60, 30, 20}, place, moved, 0);
  ASSERT_EQ(n, at.size());
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < at[k].path.points.size(); ++i) {
      EXPECT_NEAR(moved[k].path.points[i].x, at[k].path.points[i].x + 100, 1e-9);
      EXPECT_NEAR(moved[k].path.points[i].y, at[k].path.points[i].y + 50, 1e-9);
    }
}

TEST(ExpressionCache, an_extreme_made_from_a_mix_holds_every_curve_mixed) {
  const Model m = face();
  ExpressionCache cache;
  cache.build(m);
  std::vector<Stroke> asExtreme, shown;
  cache.evaluateExtreme({0, 0, 60, 30, 50}, asExtreme);
  cache.evaluate({0, 0, 60, 30, 50}, shown);
  ASSERT_EQ(asExtreme.size(), 3u);
  for (const Stroke& s : asExtreme) {
    EXPECT_EQ(s.path, curveOf(shown, s.id).path) << s.id;
    EXPECT_TRUE(s.visible);
  }
}

TEST(ExpressionCache, the_base_blend_names_the_models_extremes) {
  const Model m = face();
  ExpressionCache cache;
  cache.build(m);
  const Blend b = cache.blend({45, 0, 100, 0, 0});
  ASSERT_EQ(b.weights.size(), 2u);
  for (const ExtremeWeight& w : b.weights) {
    EXPECT_EQ(m.extremes[w.extreme].coords[test::kSmile], 0) << "only neutral extremes make the base";
    EXPECT_NEAR(w.weight, 0.5, 1e-12);
  }
}

}  // namespace ink
