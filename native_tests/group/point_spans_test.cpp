// Picks kept as places along curves: they restore exactly on the same curve and follow the
// curve through re-fitting and into the other extremes of a model.
#include <gtest/gtest.h>

#include <cmath>

#include "core/group/point_selection.hpp"
#include "native_tests/group/group_drawing.hpp"

namespace ink {
namespace {

using test::straightCurve;

TEST(PlacesAlong, anchors_and_handles_at_their_fraction_of_arc_length) {
  // Segments of 30 and 60 px: total 90; handles at 1/3 and 2/3 of each straight segment.
  Stroke s = straightCurve("c", {{0, 0}, {30, 0}, {30, 60}});
  std::vector<double> places = placesAlong(s.path);
  std::vector<double> byHand = {0, 10 / 90.0, 20 / 90.0, 30 / 90.0, 50 / 90.0, 70 / 90.0, 1};
  ASSERT_EQ(places.size(), byHand.size());
  for (std::size_t i = 0; i < places.size(); ++i) EXPECT_NEAR(places[i], byHand[i], 1e-9) << i;
}

TEST(PlacesAlong, a_curved_handle_sits_at_the_arc_length_to_its_parameter) {
  Stroke s;
  const float w[4] = {1, 1, 1, 1};
  s.path.append(Cubic{{Vec2{0, 0}, Vec2{0, 40}, Vec2{60, 40}, Vec2{60, 0}}}, w, w);
  std::vector<double> places = placesAlong(s.path);
  const Cubic c = s.path.segment(0);
  const double whole = c.length();
  EXPECT_NEAR(places[1], c.split(1.0 / 3.0).first.length() / whole, 1e-7);
  EXPECT_NEAR(places[2], c.split(2.0 / 3.0).first.length() / whole, 1e-7);
  EXPECT_LT(places[1], places[2]);
}

TEST(PlacesAlong, a_single_point_and_a_curve_of_no_length) {
  EXPECT_EQ(placesAlong(straightCurve("dot", {{5, 5}}).path), std::vector<double>{0.0});
  EXPECT_TRUE(placesAlong(StrokePath{}).empty());
  // All seven points in one spot: places by parameter, still distinct and ascending.
  Stroke still = straightCurve("still", {{5, 5}, {5, 5}, {5, 5}});
  std::vector<double> places = placesAlong(still.path);
  ASSERT_EQ(places.size(), 7u);
  EXPECT_EQ(places.front(), 0.0);
  EXPECT_EQ(places.back(), 1.0);
  for (std::size_t i = 1; i < places.size(); ++i) EXPECT_GT(places[i], places[i - 1]);
}

TEST(Spans, consecutive_points_become_one_span_from_first_to_last_place) {
  std::vector<Stroke> drawing = {straightCurve("c", {{0, 0}, {30, 0}, {60, 0}, {90, 0}})};
  // Points 1-3 and 6 (x = 10..30 and 60) of the 90 px ruler.
  std::vector<GroupSpan> spans = spansOf(drawing, {{"c", {1, 2, 3, 6}}});
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].curveId, "c");
  EXPECT_NEAR(spans[0].from, 10 / 90.0, 1e-12);
  EXPECT_NEAR(spans[0].to, 30 / 90.0, 1e-12);
  EXPECT_NEAR(spans[1].from, 60 / 90.0, 1e-12);
  EXPECT_EQ(spans[1].from, spans[1].to);
}

TEST(Spans, restoring_on_the_same_curves_picks_exactly_the_same_points) {
  std::vector<Stroke> drawing = {straightCurve("a", {{0, 0}, {17, 3}, {40, 40}, {41, 90}}),
                                 straightCurve("b", {{0, 100}, {300, 100}}),
                                 straightCurve("dot", {{7, 7}})};
  PointPick pick = {{"a", {0, 2, 3, 4, 8, 9}}, {"b", {1, 2}}, {"dot", {0}}};
  EXPECT_EQ(pickOf(drawing, spansOf(drawing, pick)), pick);
}

TEST(Spans, spans_saved_to_six_decimals_still_restore_exactly) {
  // A 2,000 px curve of 40 px segments: neighbouring places are 1/150 of the length apart, and
  // rounding moves a span end by up to 5e-7, either way.
  std::vector<Vec2> anchors;
  for (int k = 0; k <= 50; ++k) anchors.push_back({40.0 * k, 0.5 * k});
  std::vector<Stroke> drawing = {straightCurve("long", anchors)};
  PointPick pick = {{"long", {7, 8, 9, 10, 11, 40, 77}}};
  const std::vector<GroupSpan> exact = spansOf(drawing, pick);
  std::vector<GroupSpan> rounded = exact;
  for (GroupSpan& span : rounded) span.from = std::round(span.from * 1e6) / 1e6, span.to = std::round(span.to * 1e6) / 1e6;
  EXPECT_EQ(pickOf(drawing, rounded), pick);
  // The worst a 6-decimal rounding can do: every end moved 5e-7, inwards or outwards.
  for (double shift : {-5e-7, 5e-7}) {
    std::vector<GroupSpan> moved = exact;
    for (GroupSpan& span : moved) span.from += shift, span.to -= shift;
    EXPECT_EQ(pickOf(drawing, moved), pick) << shift;
  }
}

TEST(Spans, curves_missing_from_the_drawing_are_skipped) {
  std::vector<Stroke> drawing = {straightCurve("a", {{0, 0}, {30, 0}})};
  std::vector<GroupSpan> spans = {{"gone", 0, 1}, {"a", 0, 0}};
  EXPECT_EQ(pickOf(drawing, spans), (PointPick{{"a", {0}}}));
  EXPECT_TRUE(spansOf(drawing, {{"gone", {0, 1}}}).empty());
}

TEST(Spans, a_re_fitted_curve_gives_the_points_whose_places_fall_in_the_spans) {
  // The arm's middle third picked on a 3-segment curve ...
  std::vector<Stroke> drawn = {straightCurve("arm", {{0, 0}, {30, 0}, {60, 0}, {90, 0}})};
  std::vector<GroupSpan> spans = spansOf(drawn, {{"arm", {3, 4, 5, 6}}});
  // ... re-fitted as 6 segments of 15 px: the places 30..60 px hold points 6..12.
  std::vector<Stroke> refitted = {
      straightCurve("arm", {{0, 0}, {15, 0}, {30, 0}, {45, 0}, {60, 0}, {75, 0}, {90, 0}})};
  PointPick pick = pickOf(refitted, spans);
  ASSERT_EQ(pick.size(), 1u);
  EXPECT_EQ(pick[0].indices, (std::vector<std::uint32_t>{6, 7, 8, 9, 10, 11, 12}));
  for (std::uint32_t i : pick[0].indices) {
    EXPECT_GE(refitted[0].path.points[i].x, 30 - 1e-9);
    EXPECT_LE(refitted[0].path.points[i].x, 60 + 1e-9);
  }
}

TEST(Spans, a_span_left_with_no_point_after_re_fitting_keeps_the_nearest) {
  std::vector<Stroke> drawn = {straightCurve("arm", {{0, 0}, {30, 0}, {60, 0}, {90, 0}})};
  std::vector<GroupSpan> spans = spansOf(drawn, {{"arm", {2}}});  // x = 20: place 2/9
  std::vector<Stroke> refitted = {straightCurve("arm", {{0, 0}, {90, 0}})};  // points at 0, 30, 60, 90
  EXPECT_EQ(pickOf(refitted, spans), (PointPick{{"arm", {1}}}));
}

TEST(Spans, a_group_restores_in_another_extreme_by_curve_id) {
  // The same model seen from the side: curves drawn in another order, the leg longer, the arm
  // turned; the picked places are the same fractions of each curve.
  std::vector<Stroke> front = {straightCurve("arm", {{0, 0}, {40, 0}, {80, 0}}),
                               straightCurve("leg", {{0, 100}, {0, 160}})};
  PointPick hand = {{"arm", {4, 5, 6}}, {"leg", {3}}};
  std::vector<GroupSpan> spans = spansOf(front, hand);
  std::vector<Stroke> side = {straightCurve("leg", {{5, 100}, {5, 200}}),
                              straightCurve("arm", {{0, 0}, {0, 40}, {0, 80}}),
                              straightCurve("tail", {{0, 0}, {9, 9}})};
  PointPick restored = pickOf(side, spans);
  EXPECT_EQ(restored, (PointPick{{"leg", {3}}, {"arm", {4, 5, 6}}}));
}

}  // namespace
}  // namespace ink
