// A curve hidden in a contributing extreme goes behind what covers it there (the curves visible
// in that extreme and in front of it), for 2, 3 and 4 surrounding extremes; the nearest extreme's
// order stays wherever nothing is hidden.
#include <gtest/gtest.h>

#include "core/model/inbetween_cache.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {
namespace {

using test::find;
using test::strokeThrough;

// A filled square face of `size` px at (x, y).
Stroke face(std::string id, double x, double y, double size = 40) {
  Stroke s = strokeThrough(std::move(id), {{x, y}, {x + size, y}, {x + size, y + size}, {x, y + size}, {x, y}}, 0.0);
  s.closed = true;
  s.style.fill = Rgba{0.8f, 0.7f, 0.5f, 1.0f};
  return s;
}

Stroke hidden(Stroke s) {
  s.visible = false;
  return s;
}

std::string order(const std::vector<Stroke>& d) {
  std::string out;
  for (const Stroke& s : d) out += (out.empty() ? "" : ",") + s.id;
  return out;
}

// The side face of a box turning away: at yaw 0 it is seen beside the front face and drawn after
// it; at yaw 90 it has turned behind the front and is hidden there, parked under it.
Model turningBox() {
  Model m = makeModel("box", "Box");
  m.extremes.push_back(test::extremeAt("front", {0, 0}, {face("front", 0, 0), face("side", 40, 0, 20)}));
  m.extremes.push_back(test::extremeAt("turned", {90, 0}, {hidden(face("side", 10, 0, 20)), face("front", 0, 0)}));
  return m;
}

TEST(InbetweenOcclusion, a_face_turning_away_goes_behind_the_face_that_covers_it_where_it_is_hidden) {
  Model m = turningBox();
  EXPECT_EQ(order(inbetween(m, {0, 0})), "front,side");  // the extreme itself: its own order
  for (double yaw : {0.5, 10.0, 30.0, 44.9, 45.0, 60.0, 89.0}) {
    std::vector<Stroke> d = inbetween(m, {yaw, 0});
    EXPECT_EQ(order(d), "side,front") << yaw;  // today's rule drew it over the front until yaw 45
    EXPECT_NEAR(find(d, "side")->style.fill->a, 1 - yaw / 90, 1e-6) << yaw;  // fading where uncovered
  }
  EXPECT_EQ(order(inbetween(m, {90, 0})), "front");
}

TEST(InbetweenOcclusion, a_hidden_curve_left_in_front_where_it_is_hidden_keeps_fading_in_front) {
  // The animator's choice: a highlight hidden at yaw 90 but sorted in front of the face there
  // fades on the face instead of disappearing behind it.
  Model m = makeModel("m", "M");
  m.extremes.push_back(test::extremeAt("a", {0, 0}, {face("face", 0, 0), face("shine", 10, 10, 10)}));
  m.extremes.push_back(test::extremeAt("b", {90, 0}, {face("face", 0, 0), hidden(face("shine", 20, 10, 10))}));
  for (double yaw : {10.0, 50.0, 80.0}) EXPECT_EQ(order(inbetween(m, {yaw, 0})), "face,shine") << yaw;
}

TEST(InbetweenOcclusion, only_curves_visible_where_it_is_hidden_cover_it) {
  // At yaw 90 both the side and its window are hidden, the window sorted in front: the window
  // does not push the side back (it covers nothing there); both go behind the front, the window
  // staying on its side as at yaw 0.
  Model m = makeModel("m", "M");
  m.extremes.push_back(test::extremeAt("a", {0, 0}, {face("front", 0, 0), face("side", 40, 0, 20), face("window", 45, 5, 10)}));
  m.extremes.push_back(test::extremeAt("b", {90, 0}, {hidden(face("side", 10, 0, 20)), hidden(face("window", 12, 5, 5)),
                                                      face("front", 0, 0)}));
  for (double yaw : {5.0, 40.0, 70.0}) EXPECT_EQ(order(inbetween(m, {yaw, 0})), "side,window,front") << yaw;
}

TEST(InbetweenOcclusion, the_other_curves_keep_the_nearest_extremes_order) {
  Model m = makeModel("m", "M");
  m.extremes.push_back(test::extremeAt("a", {0, 0}, {face("ground", -50, 40, 200), face("front", 0, 0), face("door", 10, 20, 10),
                                                     face("side", 40, 0, 20), face("flag", 0, -30, 10)}));
  m.extremes.push_back(test::extremeAt("b", {90, 0}, {face("ground", -50, 40, 200), hidden(face("side", 10, 0, 20)),
                                                      face("front", 0, 0), face("door", 10, 20, 10), face("flag", 0, -30, 10)}));
  // The side moves just behind the front; the flag, in front of it at yaw 0, stays in front.
  EXPECT_EQ(order(inbetween(m, {20, 0})), "ground,side,front,door,flag");
}

TEST(InbetweenOcclusion, holds_with_three_surrounding_extremes) {
  // Not a grid: a Delaunay triangle. The side is hidden only at pitch 45 (seen from above, it has
  // gone under the roof); it goes behind the roof wherever that extreme contributes.
  Model m = makeModel("m", "M");
  m.extremes.push_back(test::extremeAt("a", {0, 0}, {face("roof", 0, 0), face("side", 40, 0, 20)}));
  m.extremes.push_back(test::extremeAt("b", {60, 0}, {face("roof", 0, 0), face("side", 40, 0, 12)}));
  m.extremes.push_back(test::extremeAt("c", {0, 45}, {hidden(face("side", 5, 5, 20)), face("roof", 0, 0)}));
  InbetweenCache cache;
  cache.build(m);
  std::vector<Stroke> d;
  for (auto [yaw, pitch] : {std::pair{5.0, 2.0}, {20.0, 10.0}, {40.0, 10.0}, {10.0, 30.0}, {50.0, 1.0}}) {
    ASSERT_EQ(cache.blend({yaw, pitch}).weights.size(), 3u) << yaw << "," << pitch;
    cache.evaluate({yaw, pitch}, d);
    EXPECT_EQ(order(d), "side,roof") << yaw << "," << pitch;
  }
  cache.evaluate({30, 0}, d);  // on the edge where c has no weight: the nearest's order
  EXPECT_EQ(order(d), "roof,side");
}

TEST(InbetweenOcclusion, holds_with_four_surrounding_extremes_linear_and_smooth) {
  // A 2 x 2 grid; the side is hidden only at (30, 45), behind the front there; elsewhere it is
  // seen beside the front, narrowing as it turns. At a point where that corner weighs least and
  // the nearest draws the side in front, it is behind the front.
  Model m = makeModel("m", "M");
  auto at = [&](std::string id, double yaw, double pitch, bool hide) {
    Stroke side = hide ? face("side", 10, 15, 20) : face("side", 40, pitch / 3, 20 - yaw / 3);
    std::vector<Stroke> curves = hide ? std::vector<Stroke>{hidden(side), face("front", 0, 0)}
                                      : std::vector<Stroke>{face("front", 0, 0), side};
    m.extremes.push_back(test::extremeAt(std::move(id), {yaw, pitch}, curves));
  };
  at("e1", 0, 0, false), at("e2", 0, 45, false), at("e3", 30, 0, false), at("e4", 30, 45, true);
  for (BlendMode mode : {BlendMode::Linear, BlendMode::Smooth}) {
    m.blend = mode;
    InbetweenCache cache;
    cache.build(m);
    std::vector<Stroke> d;
    ASSERT_EQ(cache.blend({5, 5}).weights.size(), 4u);
    for (double yaw : {1.0, 5.0, 20.0, 29.0})
      for (double pitch : {1.0, 10.0, 40.0}) {
        cache.evaluate({yaw, pitch}, d);
        EXPECT_EQ(order(d), "side,front") << yaw << "," << pitch;
      }
    cache.evaluate({10, 0}, d);  // along the bottom edge e4 has no weight
    EXPECT_EQ(order(d), "front,side");
  }
}

TEST(InbetweenOcclusion, hidden_under_a_face_beats_being_drawn_over_it_elsewhere) {
  // At yaw 0 the roof overhangs the wall (drawn over it, overlapping); at yaw 90 the roof is
  // hidden behind the wall. Wherever yaw 90 counts the roof is behind the wall: the wall never
  // shows through a fading roof (the price: at yaw 0+ the overhang is cut at once).
  Model m = makeModel("m", "M");
  m.extremes.push_back(test::extremeAt("a", {0, 0}, {face("wall", 0, 20), face("roof", -5, 0, 50)}));
  m.extremes.push_back(test::extremeAt("b", {90, 0}, {hidden(face("roof", 0, 20, 10)), face("wall", 0, 20)}));
  EXPECT_EQ(order(inbetween(m, {0, 0})), "wall,roof");
  for (double yaw : {1.0, 44.0, 46.0, 89.0}) EXPECT_EQ(order(inbetween(m, {yaw, 0})), "roof,wall") << yaw;
}

TEST(InbetweenOcclusion, a_curve_left_in_front_where_hidden_and_drawn_behind_where_seen_goes_by_the_weights) {
  // A badge on the sleeve: sorted behind the sleeve where both are seen and overlapping (yaw 0),
  // hidden but left in front at yaw 90. Nothing hides it under the sleeve, so the weights decide.
  Model m = makeModel("m", "M");
  m.extremes.push_back(test::extremeAt("a", {0, 0}, {face("badge", 10, 10, 10), face("sleeve", 0, 0)}));
  m.extremes.push_back(test::extremeAt("b", {90, 0}, {face("sleeve", 0, 0), hidden(face("badge", 10, 10, 10))}));
  EXPECT_EQ(order(inbetween(m, {30, 0})), "badge,sleeve");
  EXPECT_EQ(order(inbetween(m, {60, 0})), "sleeve,badge");
}

TEST(InbetweenOcclusion, contradicting_extremes_the_heavier_one_decides_and_nothing_is_lost) {
  // At yaw 0 the left face is hidden behind the right one, at yaw 90 the other way round: between
  // them each is hidden somewhere behind the other. The heavier extreme's constraint is kept.
  Model m = makeModel("m", "M");
  m.extremes.push_back(test::extremeAt("a", {0, 0}, {hidden(face("left", 0, 0)), face("right", 20, 0)}));
  m.extremes.push_back(test::extremeAt("b", {90, 0}, {hidden(face("right", 20, 0)), face("left", 0, 0)}));
  EXPECT_EQ(order(inbetween(m, {30, 0})), "left,right");
  EXPECT_EQ(order(inbetween(m, {60, 0})), "right,left");
  EXPECT_EQ(order(inbetween(m, {45, 0})), "left,right");  // a tie: the lower index's
}

TEST(InbetweenOcclusion, orders_do_not_flicker_along_a_turn) {
  // Through the whole turn the side never comes back in front before the extreme that shows it.
  Model m = turningBox();
  InbetweenCache cache;
  cache.build(m);
  std::vector<Stroke> d;
  for (double yaw = 0.01; yaw < 90; yaw += 0.37) {
    cache.evaluate({yaw, 0}, d);
    ASSERT_EQ(order(d), "side,front") << yaw;
  }
}

}  // namespace
}  // namespace ink
