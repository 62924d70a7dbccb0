// All extremes side by side (dissertation 5.3.3, core/studio/extreme_tiles.hpp), as pure
// layout: the grid that shows the drawings largest, one scale for every tile with each drawing
// centred, drawings placed into their tiles (points, widths, paint dabs), and the map back from
// a point of the picture to the tile's extreme and the model point under it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/studio/extreme_tiles.hpp"

namespace ink {

namespace {

Box boxOf(double x0, double y0, double x1, double y1) { return Box{{x0, y0}, {x1, y1}}; }

const std::vector<std::string> kThree{"e1", "e2", "e3"};

Stroke lineStroke(const std::string& id, Vec2 a, Vec2 b, float width) {
  Stroke s;
  s.id = id;
  s.path.points = {a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b};
  s.path.widths.assign(4, width);
  s.path.alphas.assign(4, 1.0f);
  s.samples.push_back(Sample{});
  return s;
}

}  // namespace

TEST(ExtremeTiles, three_extremes_on_a_wide_paper_sit_in_one_row_at_one_scale_each_drawing_centred) {
  const Box content = boxOf(100, 100, 300, 300);  // a square drawing, 200 px
  const ExtremeTiles t = layoutExtremeTiles(kThree, content, boxOf(0, 0, 1200, 400), 10);
  ASSERT_EQ(t.tiles.size(), 3u);
  EXPECT_EQ(t.columns, 3);
  EXPECT_EQ(t.rows, 1);
  for (std::size_t i = 0; i < 3; ++i) {
    const ExtremeTile& k = t.tiles[i];
    EXPECT_EQ(k.extremeId, kThree[i]);
    EXPECT_DOUBLE_EQ(k.scale, t.tiles[0].scale);
    // The tile is 380 px high (400 less two gaps): the 200 px drawing at 1.9.
    EXPECT_NEAR(k.scale, 1.9, 1e-9);
    const Vec2 c = k.toPicture(content.centre());
    EXPECT_NEAR(c.x, k.frame.centre().x, 1e-9);
    EXPECT_NEAR(c.y, k.frame.centre().y, 1e-9);
    EXPECT_TRUE(boxOf(0, 0, 1200, 400).contains(k.frame));
    if (i > 0) EXPECT_NEAR(k.frame.min.x - t.tiles[i - 1].frame.max.x, 10, 1e-9) << "the gap between tiles";
  }
}

TEST(ExtremeTiles, four_extremes_on_a_square_paper_make_a_two_by_two_grid) {
  const std::vector<std::string> four{"a", "b", "c", "d"};
  const ExtremeTiles t = layoutExtremeTiles(four, boxOf(0, 0, 100, 100), boxOf(0, 0, 800, 800), 0);
  ASSERT_EQ(t.tiles.size(), 4u);
  EXPECT_EQ(t.columns, 2);
  EXPECT_EQ(t.rows, 2);
  EXPECT_NEAR(t.tiles[0].scale, 4, 1e-9);
  // Row by row: the third tile starts the second row.
  EXPECT_NEAR(t.tiles[2].frame.min.x, 0, 1e-9);
  EXPECT_NEAR(t.tiles[2].frame.min.y, 400, 1e-9);
}

TEST(ExtremeTiles, a_tall_drawing_on_a_wide_paper_is_fitted_by_its_height) {
  const ExtremeTiles t = layoutExtremeTiles(std::vector<std::string>{"e1", "e2"}, boxOf(0, 0, 100, 400),
                                            boxOf(0, 0, 1000, 500), 0);
  ASSERT_EQ(t.tiles.size(), 2u);
  EXPECT_EQ(t.columns, 2);
  EXPECT_NEAR(t.tiles[0].scale, 500.0 / 400.0, 1e-9);
}

TEST(ExtremeTiles, a_point_of_a_tile_maps_to_its_extreme_and_the_model_point_under_it) {
  const Box content = boxOf(-50, -20, 250, 180);
  const ExtremeTiles t = layoutExtremeTiles(kThree, content, boxOf(20, 30, 1220, 430), 12);
  ASSERT_EQ(t.tiles.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec2 model{130, 40};
    const std::optional<TileHit> hit = tileAt(t, t.tiles[k].toPicture(model));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->tile, k);
    EXPECT_NEAR(hit->model.x, model.x, 1e-9);
    EXPECT_NEAR(hit->model.y, model.y, 1e-9);
  }
  // Between two tiles, outside the picture, or no number: no tile.
  const Vec2 between{0.5 * (t.tiles[0].frame.max.x + t.tiles[1].frame.min.x), t.tiles[0].frame.centre().y};
  EXPECT_FALSE(tileAt(t, between));
  EXPECT_FALSE(tileAt(t, {-100, -100}));
  EXPECT_FALSE(tileAt(t, {std::numeric_limits<double>::quiet_NaN(), 100}));
}

TEST(ExtremeTiles, no_extreme_or_an_unusable_picture_or_gap_lays_out_nothing) {
  const Box content = boxOf(0, 0, 100, 100);
  EXPECT_TRUE(layoutExtremeTiles({}, content, boxOf(0, 0, 800, 600), 10).tiles.empty());
  EXPECT_TRUE(layoutExtremeTiles(kThree, content, Box{}, 10).tiles.empty());
  EXPECT_TRUE(layoutExtremeTiles(kThree, content, boxOf(0, 0, 0, 600), 10).tiles.empty());
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(layoutExtremeTiles(kThree, content, boxOf(0, 0, 800, 600), nan).tiles.empty());
  EXPECT_TRUE(layoutExtremeTiles(kThree, content, boxOf(0, 0, inf, 600), 10).tiles.empty());
  EXPECT_TRUE(layoutExtremeTiles(kThree, content, boxOf(0, 0, 800, 600), -1).tiles.empty());
  // Gaps that leave no room for a tile.
  EXPECT_TRUE(layoutExtremeTiles(kThree, content, boxOf(0, 0, 800, 600), 400).tiles.empty());
}

TEST(ExtremeTiles, an_empty_drawing_is_laid_out_as_the_picture_itself) {
  const ExtremeTiles t = layoutExtremeTiles(kThree, Box{}, boxOf(0, 0, 900, 300), 0);
  ASSERT_EQ(t.tiles.size(), 3u);
  // The picture's own 3:1 in a 2 x 2 grid of 450 x 150 tiles: half size (a row of three: a third).
  EXPECT_EQ(t.columns, 2);
  EXPECT_NEAR(t.tiles[0].scale, 0.5, 1e-9);
  EXPECT_TRUE(std::isfinite(t.tiles[0].offset.x));
}

TEST(ExtremeTiles, a_drawing_placed_in_a_tile_is_moved_and_scaled_with_its_widths_and_paint_dabs) {
  const ExtremeTiles t = layoutExtremeTiles(kThree, boxOf(0, 0, 200, 200), boxOf(0, 0, 1200, 400), 0);
  const ExtremeTile& tile = t.tiles[1];
  Stroke paint;
  paint.id = "beard";
  paint.style.brush.kind = BrushKind::Paint;
  paint.paintDabs = {PaintDab{10, 20, 3, 0.5f, 1.25f}, PaintDab{150, 160, 2, 1, 0}};
  const std::vector<Stroke> drawing{lineStroke("head", {0, 0}, {200, 100}, 4), paint};
  std::vector<Stroke> out{lineStroke("already there", {0, 0}, {1, 1}, 1)};
  placeInTile(drawing, tile, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].id, "already there");
  EXPECT_EQ(out[1].id, "head@e2");
  EXPECT_EQ(out[2].id, "beard@e2");
  EXPECT_TRUE(out[1].samples.empty()) << "raw samples belong to the extreme, not the picture";
  const Vec2 end = tile.toPicture({200, 100});
  EXPECT_NEAR(out[1].path.points.back().x, end.x, 1e-9);
  EXPECT_NEAR(out[1].path.points.back().y, end.y, 1e-9);
  EXPECT_FLOAT_EQ(out[1].path.widths[0], float(4 * tile.scale));
  ASSERT_EQ(out[2].paintDabs.size(), 2u);
  const Vec2 dab = tile.toPicture({10, 20});
  EXPECT_NEAR(out[2].paintDabs[0].x, dab.x, 1e-3);
  EXPECT_NEAR(out[2].paintDabs[0].y, dab.y, 1e-3);
  EXPECT_FLOAT_EQ(out[2].paintDabs[0].radius, float(3 * tile.scale));
  EXPECT_FLOAT_EQ(out[2].paintDabs[0].opacity, 0.5f) << "opacity and angle unchanged";
  EXPECT_FLOAT_EQ(out[2].paintDabs[0].angle, 1.25f);
}

TEST(ExtremeTiles, the_bounds_of_a_drawing_hold_its_widths_and_paint_dabs_but_not_hidden_curves) {
  Stroke paint;
  paint.paintDabs = {PaintDab{300, 50, 10, 1, 0}};
  Stroke hidden = lineStroke("hidden", {-500, -500}, {-400, -400}, 2);
  hidden.visible = false;
  const std::vector<Stroke> drawing{lineStroke("line", {0, 0}, {100, 0}, 6), paint, hidden};
  const Box b = drawingBounds(drawing);
  EXPECT_NEAR(b.min.x, -3, 1e-9);
  EXPECT_NEAR(b.min.y, -3, 1e-9);
  EXPECT_NEAR(b.max.x, 310, 1e-9);
  EXPECT_NEAR(b.max.y, 60, 1e-9);
}

TEST(ExtremeTiles, a_tile_frame_is_a_thin_closed_stroke_round_the_tile) {
  const ExtremeTiles t = layoutExtremeTiles(kThree, boxOf(0, 0, 100, 100), boxOf(0, 0, 900, 300), 6);
  const Stroke f = tileFrame(t.tiles[2]);
  EXPECT_EQ(f.id, "tile@e3");
  EXPECT_TRUE(f.closed);
  EXPECT_FALSE(f.style.fill);
  ASSERT_EQ(f.path.points.size(), 13u);
  EXPECT_EQ(f.path.points.front(), f.path.points.back());
  EXPECT_EQ(f.path.points[0], t.tiles[2].frame.min);
  EXPECT_EQ(f.path.points[6], t.tiles[2].frame.max);
}

}  // namespace ink
