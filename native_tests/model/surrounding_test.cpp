#include <gtest/gtest.h>

#include <cmath>

#include "core/model/surrounding.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {
namespace {

// A model whose extremes sit at the given coordinates (custom channels appended as needed).
Model at(const std::vector<std::vector<double>>& coords, std::size_t customChannels = 0) {
  Model m = makeModel("m", "M");
  for (std::size_t c = 0; c < customChannels; ++c)
    m.channels.push_back({"c" + std::to_string(c), "custom", ChannelKind::Custom, 0, 1, 0});
  for (std::size_t i = 0; i < coords.size(); ++i) m.extremes.push_back({"e" + std::to_string(i), coords[i], {}});
  return m;
}

double weight(const Blend& b, std::size_t extreme) {
  double sum = 0;
  for (const ExtremeWeight& w : b.weights)
    if (w.extreme == extreme) sum += w.weight;
  return sum;
}

double total(const Blend& b) {
  double sum = 0;
  for (const ExtremeWeight& w : b.weights) sum += w.weight;
  return sum;
}

TEST(Surrounding, the_house_blends_its_four_corners_bilinearly) {
  Model m = test::house();
  Blend b = surroundingExtremes(m, {15, 22.5});
  ASSERT_EQ(b.weights.size(), 4u);
  for (std::size_t e = 0; e < 4; ++e) EXPECT_DOUBLE_EQ(weight(b, e), 0.25);
  b = surroundingExtremes(m, {7.5, 45});  // on the pitch-45 edge: two corners
  ASSERT_EQ(b.weights.size(), 2u);
  EXPECT_DOUBLE_EQ(weight(b, 1), 0.75);
  EXPECT_DOUBLE_EQ(weight(b, 3), 0.25);
}

TEST(Surrounding, at_an_extreme_it_alone_has_weight_one) {
  Model m = test::house();
  for (std::size_t e = 0; e < 4; ++e) {
    Blend b = surroundingExtremes(m, m.extremes[e].coords);
    ASSERT_EQ(b.weights.size(), 1u);
    EXPECT_EQ(b.weights[0].extreme, e);
    EXPECT_EQ(b.weights[0].weight, 1.0);
    EXPECT_EQ(b.nearest, e);
  }
}

TEST(Surrounding, one_axis_uses_the_two_neighbours) {
  Model m = at({{0, 0}, {40, 0}, {80, 0}});
  Blend b = surroundingExtremes(m, {50, 0});
  EXPECT_EQ(b.weights.size(), 2u);
  EXPECT_DOUBLE_EQ(weight(b, 1), 0.75);
  EXPECT_DOUBLE_EQ(weight(b, 2), 0.25);
  EXPECT_EQ(b.nearest, 1u);
  EXPECT_EQ(surroundingExtremes(m, {50, 33}).weights.size(), 2u);  // pitch is not active
  EXPECT_EQ(weight(surroundingExtremes(m, {120, 0}), 2), 1.0);     // clamped beyond the end
}

TEST(Surrounding, nearest_changes_at_the_midpoint_and_ties_go_to_the_lower_index) {
  Model m = at({{0, 0}, {40, 0}});
  EXPECT_EQ(surroundingExtremes(m, {19.99, 0}).nearest, 0u);
  EXPECT_EQ(surroundingExtremes(m, {20, 0}).nearest, 0u);
  EXPECT_EQ(surroundingExtremes(m, {20.01, 0}).nearest, 1u);
}

TEST(Surrounding, yaw_wraps_when_the_extremes_go_round) {
  Model m = at({{0, 0}, {90, 0}, {180, 0}, {270, 0}});
  Blend b = surroundingExtremes(m, {315, 0});
  EXPECT_DOUBLE_EQ(weight(b, 3), 0.5);
  EXPECT_DOUBLE_EQ(weight(b, 0), 0.5);
  EXPECT_DOUBLE_EQ(weight(surroundingExtremes(m, {337.5, 0}), 0), 0.75);
}

TEST(Surrounding, an_irregular_set_whose_yaw_goes_round_blends_across_the_seam) {
  // The hand's extremes: front, edge and back at pitch 0, bent fingers at pitch +-70 (yaw gaps
  // 90, 90 and 180: the yaw goes round, but the set is not a grid, so it is triangulated).
  Model m = at({{0, 0}, {90, 0}, {180, 0}, {0, 70}, {90, 70}, {90, -70}, {180, -70}});
  // Just either side of 0/360 the weights are nearly the same (before: 359.5 took the back view
  // alone, the outline's far end).
  for (double pitch : {-50.0, 0.0, 26.0, 60.0}) {
    Blend before = surroundingExtremes(m, {359.5, pitch}), after = surroundingExtremes(m, {0.5, pitch});
    EXPECT_NEAR(total(before), 1.0, 1e-12);
    for (std::size_t e = 0; e < m.extremes.size(); ++e)
      EXPECT_NEAR(weight(before, e), weight(after, e), 0.02) << "pitch " << pitch << " extreme " << e;
  }
  // Across the seam's gap the front and back views blend linearly, as on a grid.
  Blend mid = surroundingExtremes(m, {270, 0});
  EXPECT_NEAR(weight(mid, 2), 0.5, 1e-9);
  EXPECT_NEAR(weight(mid, 0), 0.5, 1e-9);
  EXPECT_NEAR(weight(surroundingExtremes(m, {315, 0}), 0), 0.75, 1e-9);
  // One weight per extreme even where a triangle joins an extreme and its copy one turn on.
  for (double yaw = 0; yaw < 360; yaw += 7.5)
    for (double pitch = -70; pitch <= 70; pitch += 17.5) {
      Blend b = surroundingExtremes(m, {yaw, pitch});
      EXPECT_NEAR(total(b), 1.0, 1e-12);
      for (std::size_t i = 0; i < b.weights.size(); ++i)
        for (std::size_t j = i + 1; j < b.weights.size(); ++j) EXPECT_NE(b.weights[i].extreme, b.weights[j].extreme);
    }
  // Inside the drawn range nothing changes: (45, 35) is the middle of front, edge and bent.
  Blend inside = surroundingExtremes(m, {45, 35});
  EXPECT_NEAR(weight(inside, 0) + weight(inside, 1) + weight(inside, 3) + weight(inside, 4), 1.0, 1e-9);
}

TEST(Surrounding, a_wrapping_set_with_four_extremes_on_one_circle_blends_the_same_either_side_of_its_seam) {
  // Yaw 0, 100, 200 (gaps 100, 100, 160: it goes round), a rectangle of four extremes: which
  // diagonal the triangulation takes must not differ between the turn below the seam (at 280,
  // the middle of the largest gap) and the copy above it.
  Model m = at({{0, 0}, {0, 30}, {200, 0}, {200, 30}, {100, 0}});
  for (double yaw : {280.0, 0.0, 359.0})
    for (double pitch = 0; pitch <= 30; pitch += 2.5) {
      Blend a = surroundingExtremes(m, {yaw - 1e-7, pitch}), b = surroundingExtremes(m, {yaw + 1e-7, pitch});
      for (std::size_t e = 0; e < m.extremes.size(); ++e)
        EXPECT_NEAR(weight(a, e), weight(b, e), 1e-5) << "yaw " << yaw << " pitch " << pitch << " extreme " << e;
      for (const ExtremeWeight& w : b.weights) EXPECT_GE(w.weight, 0.0);
    }
}

TEST(Surrounding, pitch_clamps_outside_its_extremes) {
  Model m = at({{0, -30}, {0, 30}});
  EXPECT_EQ(weight(surroundingExtremes(m, {0, 80}), 1), 1.0);
  EXPECT_EQ(weight(surroundingExtremes(m, {0, -90}), 0), 1.0);
}

TEST(Surrounding, three_irregular_extremes_use_barycentric_weights) {
  // A (0,0), B (40,0), C (0,30): normalised, the query (10, 7.5) is (1/4, 1/4) of the way to
  // B and C, so by hand: A 1/2, B 1/4, C 1/4.
  Model m = at({{0, 0}, {40, 0}, {0, 30}});
  Blend b = surroundingExtremes(m, {10, 7.5});
  ASSERT_EQ(b.weights.size(), 3u);
  EXPECT_NEAR(weight(b, 0), 0.5, 1e-12);
  EXPECT_NEAR(weight(b, 1), 0.25, 1e-12);
  EXPECT_NEAR(weight(b, 2), 0.25, 1e-12);
  EXPECT_EQ(b.nearest, 0u);
  // Outside the hull: the nearest point of edge BC, its middle.
  b = surroundingExtremes(m, {40, 30});
  EXPECT_NEAR(weight(b, 1), 0.5, 1e-12);
  EXPECT_NEAR(weight(b, 2), 0.5, 1e-12);
  EXPECT_NEAR(total(b), 1.0, 1e-12);
}

TEST(Surrounding, irregular_sets_triangulate_and_weights_reproduce_the_query) {
  Model m = at({{0, 0}, {40, 0}, {0, 30}, {35, 40}, {20, 15}, {10, 45}});
  for (double y = 0; y <= 40; y += 3.7)
    for (double x = 0; x <= 45; x += 4.1) {
      Blend b = surroundingExtremes(m, {y, x});
      EXPECT_NEAR(total(b), 1.0, 1e-12);
      EXPECT_LE(b.weights.size(), 3u);
      for (auto w : b.weights) EXPECT_GE(w.weight, 0.0);
      if (y / 40 + x / 30 >= 1) continue;  // inside triangle (0,0) (40,0) (0,30), so inside the hull
      double gy = 0, gx = 0;
      for (auto w : b.weights)
        gy += w.weight * m.extremes[w.extreme].coords[0], gx += w.weight * m.extremes[w.extreme].coords[1];
      EXPECT_NEAR(gy, y, 1e-9);
      EXPECT_NEAR(gx, x, 1e-9);
    }
}

TEST(Surrounding, custom_channel_grids_are_bilinear) {
  Model m = at({{0, 0, 0}, {90, 0, 0}, {0, 0, 1}, {90, 0, 1}}, 1);  // yaw x smile
  Blend b = surroundingExtremes(m, {45, 0, 0.25});
  EXPECT_DOUBLE_EQ(weight(b, 0), 0.375);
  EXPECT_DOUBLE_EQ(weight(b, 1), 0.375);
  EXPECT_DOUBLE_EQ(weight(b, 2), 0.125);
  EXPECT_DOUBLE_EQ(weight(b, 3), 0.125);
}

TEST(Surrounding, three_axis_grids_are_multilinear_with_zero_weights_dropped) {
  std::vector<std::vector<double>> coords;
  for (double s : {0.0, 1.0})
    for (double p : {0.0, 30.0})
      for (double y : {0.0, 90.0}) coords.push_back({y, p, s});
  Model m = at(coords, 1);
  Blend b = surroundingExtremes(m, {30, 15, 0.5});
  EXPECT_EQ(b.weights.size(), 8u);
  EXPECT_NEAR(weight(b, 0), (2.0 / 3) * 0.5 * 0.5, 1e-12);
  EXPECT_NEAR(total(b), 1.0, 1e-12);
  b = surroundingExtremes(m, {45, 30, 0.5});  // on the pitch-30 plane
  EXPECT_EQ(b.weights.size(), 4u);
  for (auto w : b.weights) EXPECT_EQ(m.extremes[w.extreme].coords[1], 30.0);
}

TEST(Surrounding, irregular_sets_in_three_axes_triangulate_the_nearest_slice) {
  // Yaw and pitch (first two of equally varied axes) are triangulated within the slice of the
  // smile value nearest the query.
  Model m = at({{0, 0, 0}, {90, 0, 0}, {0, 30, 0}, {0, 0, 1}}, 1);
  Blend low = surroundingExtremes(m, {45, 0, 0.2});
  EXPECT_NEAR(weight(low, 0), 0.5, 1e-12);
  EXPECT_NEAR(weight(low, 1), 0.5, 1e-12);
  Blend high = surroundingExtremes(m, {45, 0, 0.8});
  EXPECT_EQ(weight(high, 3), 1.0);
}

TEST(Surrounding, collinear_extremes_on_two_axes_blend_along_their_line) {
  Model m = at({{0, 0}, {20, 15}, {40, 30}});
  Blend b = surroundingExtremes(m, {10, 7.5});
  EXPECT_NEAR(weight(b, 0), 0.5, 1e-12);
  EXPECT_NEAR(weight(b, 1), 0.5, 1e-12);
  EXPECT_EQ(weight(surroundingExtremes(m, {50, 40}), 2), 1.0);
}

TEST(Surrounding, degenerate_input) {
  EXPECT_TRUE(surroundingExtremes(at({}), {0, 0}).weights.empty());
  Model one = at({{30, 10}});
  EXPECT_EQ(weight(surroundingExtremes(one, {200, -50}), 0), 1.0);
  Model two = at({{0, 0}, {40, 0}});
  double nan = std::nan("");
  EXPECT_EQ(weight(surroundingExtremes(two, {nan, nan}), 0), 1.0);  // yaw default 0
  EXPECT_EQ(weight(surroundingExtremes(two, {}), 0), 1.0);          // missing: defaults
  EXPECT_DOUBLE_EQ(weight(surroundingExtremes(two, {10, 0, 5, 6}), 1), 0.25);  // extra ignored
  Model dup = at({{0, 0}, {0, 0}, {40, 0}});
  EXPECT_EQ(weight(surroundingExtremes(dup, {0, 0}), 0), 1.0);
  EXPECT_DOUBLE_EQ(weight(surroundingExtremes(dup, {10, 0}), 0), 0.75);
  Model shortCoords = at({{0}, {40, 0}});  // missing pitch: the default
  EXPECT_DOUBLE_EQ(weight(surroundingExtremes(shortCoords, {10, 0}), 1), 0.25);
}

}  // namespace
}  // namespace ink
