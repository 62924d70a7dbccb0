// Picking control points with a lasso or a box.
#include <gtest/gtest.h>

#include "core/group/point_selection.hpp"
#include "native_tests/group/group_drawing.hpp"

namespace ink {
namespace {

using test::straightCurve;

// A horizontal curve from x=0 to x=90 at y=0: control points every 10 px (anchors at 0, 30,
// 60, 90; handles between).
std::vector<Stroke> ruler() { return {straightCurve("c1", {{0, 0}, {30, 0}, {60, 0}, {90, 0}})}; }

std::vector<std::uint32_t> indicesOf(const PointPick& pick, const std::string& curve) {
  for (const PickedPoints& p : pick)
    if (p.curveId == curve) return p.indices;
  return {};
}

TEST(LassoPick, picks_the_points_inside_and_none_outside) {
  // A square from x=15 to x=45 holds the points at x=20, 30, 40 (indices 2, 3, 4).
  std::vector<Vec2> lasso = {{15, -5}, {45, -5}, {45, 5}, {15, 5}};
  PointPick pick = pickInLasso(ruler(), lasso);
  EXPECT_EQ(indicesOf(pick, "c1"), (std::vector<std::uint32_t>{2, 3, 4}));
  EXPECT_EQ(pointCount(pick), 3u);
}

TEST(LassoPick, points_on_the_outline_count_as_inside) {
  // The left edge passes through x=20 and the right through x=40, exactly on two points.
  std::vector<Vec2> lasso = {{20, -5}, {40, -5}, {40, 5}, {20, 5}};
  EXPECT_EQ(indicesOf(pickInLasso(ruler(), lasso), "c1"), (std::vector<std::uint32_t>{2, 3, 4}));
  // A corner exactly on a point, and an edge lying along the curve.
  std::vector<Vec2> triangle = {{50, 0}, {80, 0}, {65, 20}};
  EXPECT_EQ(indicesOf(pickInLasso(ruler(), triangle), "c1"), (std::vector<std::uint32_t>{5, 6, 7, 8}));
}

TEST(LassoPick, a_loop_drawn_twice_round_leaves_a_hole_by_even_odd) {
  // An outer square 0..100 and an inner square 30..70 traced as one outline: points in the
  // ring are inside, points in the hole are not.
  std::vector<Stroke> drawing = {straightCurve("ring", {{10, 50}, {20, 50}}),
                                 straightCurve("hole", {{45, 50}, {55, 50}})};
  std::vector<Vec2> lasso = {{0, 0}, {100, 0}, {100, 100}, {0, 100}, {0, 0},
                             {30, 30}, {30, 70}, {70, 70}, {70, 30}, {30, 30}};
  PointPick pick = pickInLasso(drawing, lasso);
  EXPECT_EQ(indicesOf(pick, "ring").size(), 4u);
  EXPECT_TRUE(indicesOf(pick, "hole").empty());
  ASSERT_EQ(pick.size(), 1u);
}

TEST(LassoPick, a_self_crossing_figure_of_eight_picks_in_both_lobes) {
  // The bow tie's signed area is zero but it encloses two triangles.
  std::vector<Stroke> drawing = {straightCurve("left", {{10, 48}, {10, 52}}),
                                 straightCurve("right", {{90, 48}, {90, 52}}),
                                 straightCurve("above", {{50, 10}, {50, 12}})};
  std::vector<Vec2> bowTie = {{0, 0}, {100, 100}, {100, 0}, {0, 100}};
  PointPick pick = pickInLasso(drawing, bowTie);
  EXPECT_EQ(indicesOf(pick, "left").size(), 4u);
  EXPECT_EQ(indicesOf(pick, "right").size(), 4u);
  EXPECT_TRUE(indicesOf(pick, "above").empty());
}

TEST(LassoPick, degenerate_lassos_pick_nothing) {
  const std::vector<Stroke> drawing = ruler();
  EXPECT_TRUE(pickInLasso(drawing, std::vector<Vec2>{}).empty());
  EXPECT_TRUE(pickInLasso(drawing, std::vector<Vec2>{{0, 0}, {90, 0}}).empty());
  // Three corners on the curve's own line: no area, though every point lies "on" it.
  EXPECT_TRUE(pickInLasso(drawing, std::vector<Vec2>{{-10, 0}, {50, 0}, {100, 0}}).empty());
  EXPECT_TRUE(pickInLasso(drawing, std::vector<Vec2>{{-10, -10}, {50, 50}, {100, 100}}).empty());
  EXPECT_TRUE(pickInLasso(drawing, std::vector<Vec2>{{5, 5}, {5, 5}, {5, 5}}).empty());
  EXPECT_TRUE(pickInLasso(drawing, std::vector<Vec2>{{-5, -5}, {NAN, 5}, {100, 5}}).empty());
}

TEST(LassoPick, hidden_curves_are_not_picked) {
  std::vector<Stroke> drawing = ruler();
  drawing.push_back(straightCurve("hidden", {{0, 1}, {90, 1}}));
  drawing.back().visible = false;
  std::vector<Vec2> lasso = {{-5, -5}, {95, -5}, {95, 5}, {-5, 5}};
  PointPick pick = pickInLasso(drawing, lasso);
  ASSERT_EQ(pick.size(), 1u);
  EXPECT_EQ(pick[0].curveId, "c1");
  EXPECT_EQ(pick[0].indices.size(), 10u);
}

TEST(LassoPick, a_long_lasso_agrees_with_testing_every_edge) {
  // A many-cornered star: the banded test must give what a plain crossing count over all
  // edges gives, point by point.
  std::vector<Vec2> star;
  for (int k = 0; k < 400; ++k) {
    double a = k * 2 * M_PI / 400, r = (k % 2 ? 40 : 100) + 7 * std::sin(k * 0.37);
    star.push_back({r * std::cos(a), r * std::sin(a)});
  }
  std::vector<Vec2> grid;
  for (int y = -110; y <= 110; y += 3)
    for (int x = -110; x <= 110; x += 3) grid.push_back({x + 0.5, y + 0.25});
  Stroke s;
  s.id = "grid";
  s.path.points = {grid.begin(), grid.begin() + 3 * ((grid.size() - 1) / 3) + 1};
  PointPick pick = pickInLasso({s}, star);
  std::vector<std::uint32_t> expected;
  for (std::size_t i = 0; i < s.path.points.size(); ++i) {
    Vec2 p = s.path.points[i];
    bool inside = false;
    for (std::size_t e = 0; e < star.size(); ++e) {
      Vec2 a = star[e], b = star[(e + 1) % star.size()];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
    }
    if (inside) expected.push_back(std::uint32_t(i));
  }
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(indicesOf(pick, "grid"), expected);
}

TEST(BoxPick, holds_its_corners_from_either_diagonal) {
  const std::vector<Stroke> drawing = ruler();
  EXPECT_EQ(indicesOf(pickInBox(drawing, {10, -1}, {30, 1}), "c1"), (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(indicesOf(pickInBox(drawing, {30, 1}, {10, -1}), "c1"), (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_TRUE(pickInBox(drawing, {10, 1}, {30, 5}).empty());
  EXPECT_TRUE(pickInBox(drawing, {NAN, -1}, {30, 1}).empty());
}

}  // namespace
}  // namespace ink
