// The studio's mode "All extremes" (docs/approximate-3d.md, "All extremes side by side"), as
// the page drives it: every extreme of the selected model in its tile of the paper; a pen
// stroke in tile k lands in extreme k at the model point under the pen, and every tile draws
// from the document at once; refusals change nothing; New and Open leave the mode.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/render/view_transform.hpp"
#include "native_tests/studio/studio_script.hpp"

namespace ink {

namespace {

const Extreme* extremeOf(const Studio& s, const std::string& model, const std::string& id) {
  for (const DocumentModel& m : s.document().models)
    if (m.id == model)
      for (const Extreme& e : m.extremes)
        if (e.id == id) return &e;
  return nullptr;
}

std::vector<std::string> shownIds(Studio& s) {
  std::vector<std::string> ids;
  for (std::size_t i = 0; const Stroke* st = s.shownStroke(i); ++i) ids.push_back(st->id);
  return ids;
}

/// Where on the canvas (CSS px) a model point of tile k is.
Vec2 canvasOf(Studio& s, std::size_t k, Vec2 model) {
  return sceneToScreen(s.extremeTiles().tiles[k].toPicture(model), s.view());
}

}  // namespace

TEST(StudioExtremeTiles, every_extreme_of_the_model_is_shown_in_its_own_tile) {
  Studio s;
  const test::TwoExtremes t = test::makeTwoExtremes(s);
  const std::size_t curves = extremeOf(s, t.model, t.front)->curves.size();
  ASSERT_TRUE(s.setExtremeTiles(true).ok());
  EXPECT_TRUE(s.extremeTilesOn());
  const ExtremeTiles& tiles = s.extremeTiles();
  ASSERT_EQ(tiles.tiles.size(), 2u);
  EXPECT_EQ(tiles.tiles[0].extremeId, t.front);
  EXPECT_EQ(tiles.tiles[1].extremeId, t.side);
  // Each tile: its frame, then its extreme's curves, ids naming the tile's extreme.
  const std::vector<std::string> ids = shownIds(s);
  ASSERT_EQ(ids.size(), 2 * (curves + 1));
  EXPECT_EQ(ids[0], "tile@" + t.front);
  EXPECT_EQ(ids[curves + 1], "tile@" + t.side);
  EXPECT_EQ(ids[1], extremeOf(s, t.model, t.front)->curves[0].id + "@" + t.front);
  // The tiles lie on the canvas. The two extremes' curves together are 240 x 160 px: on an 800 x
  // 600 canvas they show larger one above the other (tiles 800 x 300) than side by side.
  EXPECT_EQ(tiles.columns, 1);
  EXPECT_EQ(tiles.rows, 2);
  const Vec2 a = sceneToScreen(tiles.tiles[0].frame.min, s.view()), b = sceneToScreen(tiles.tiles[1].frame.max, s.view());
  EXPECT_GE(a.x, 0);
  EXPECT_GE(a.y, 0);
  EXPECT_LE(b.x, 800);
  EXPECT_LE(b.y, 600);
  // The frame draws it.
  EXPECT_GT(s.frame().commands.size(), 0u);
}

TEST(StudioExtremeTiles, a_pen_stroke_in_a_tile_lands_in_that_extreme_and_every_tile_shows_it_at_once) {
  Studio s;
  const test::TwoExtremes t = test::makeTwoExtremes(s);
  ASSERT_TRUE(s.editExtreme(t.side).ok());
  ASSERT_TRUE(s.setTool("pen").ok());
  ASSERT_TRUE(s.setExtremeTiles(true).ok());
  const std::size_t frontBefore = extremeOf(s, t.model, t.front)->curves.size();
  ASSERT_TRUE(s.extremeTiles().tiles.size() == 2);
  // Drawn in the front's tile (the first), from model (200, 150) to (300, 150).
  ASSERT_TRUE(test::drawLine(s, canvasOf(s, 0, {200, 150}), canvasOf(s, 0, {300, 150})).ok());
  const Extreme* front = extremeOf(s, t.model, t.front);
  ASSERT_EQ(front->curves.size(), frontBefore + 1) << "the stroke went into the tile's extreme";
  const Stroke& drawn = front->curves.back();
  EXPECT_NEAR(drawn.path.points.front().x, 200, 2);
  EXPECT_NEAR(drawn.path.points.front().y, 150, 2);
  EXPECT_NEAR(drawn.path.points.back().x, 300, 2);
  EXPECT_NEAR(drawn.path.points.back().y, 150, 2);
  // The extreme drawn in is now the one edited; the paper shows the new curve in its tile.
  ASSERT_TRUE(s.undoLabel().size() > 0);
  const std::vector<std::string> ids = shownIds(s);
  EXPECT_NE(std::find(ids.begin(), ids.end(), drawn.id + "@" + t.front), ids.end());
  // Undo takes it back, in the tiles too.
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(extremeOf(s, t.model, t.front)->curves.size(), frontBefore);
  const std::vector<std::string> after = shownIds(s);
  EXPECT_EQ(std::find(after.begin(), after.end(), drawn.id + "@" + t.front), after.end());
}

TEST(StudioExtremeTiles, a_stroke_started_between_tiles_is_refused_and_changes_nothing) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.setTool("pen").ok());
  ASSERT_TRUE(s.setExtremeTiles(true).ok());
  const std::string before = s.saveProject();
  const ExtremeTiles& tiles = s.extremeTiles();
  // Between the two tiles, whichever way the layout put them, a stroke along the gap.
  const Box& first = tiles.tiles[0].frame;
  const Box& second = tiles.tiles[1].frame;
  const bool sideBySide = tiles.columns == 2;
  const Vec2 gap = sceneToScreen(sideBySide ? Vec2{0.5 * (first.max.x + second.min.x), first.centre().y}
                                            : Vec2{first.centre().x, 0.5 * (first.max.y + second.min.y)},
                                 s.view());
  EXPECT_FALSE(test::drawLine(s, gap, gap + (sideBySide ? Vec2{0, 80} : Vec2{80, 0})).ok());
  // Outside every tile, in the canvas's corner.
  EXPECT_FALSE(test::drawLine(s, {2, 2}, {8, 8}).ok());
  EXPECT_EQ(s.saveProject(), before);
}

TEST(StudioExtremeTiles, refused_without_a_model_with_extremes_and_left_by_new_and_open) {
  Studio s;
  (void)s.resize(800, 600, 1);
  EXPECT_FALSE(s.setExtremeTiles(true).ok());
  EXPECT_FALSE(s.extremeTilesOn());
  const test::TwoExtremes t = test::makeTwoExtremes(s);
  ASSERT_TRUE(s.setExtremeTiles(true).ok());
  ASSERT_TRUE(s.setExtremeTiles(false).ok());
  EXPECT_TRUE(s.extremeTiles().tiles.empty());
  ASSERT_TRUE(s.setExtremeTiles(true).ok());
  const std::string text = s.saveProject();
  ASSERT_TRUE(s.openProject(text).ok());
  EXPECT_FALSE(s.extremeTilesOn());
  ASSERT_TRUE(s.selectModel(t.model).ok());
  ASSERT_TRUE(s.setExtremeTiles(true).ok());
  s.newProject();
  EXPECT_FALSE(s.extremeTilesOn());
}

TEST(StudioExtremeTiles, the_tiles_follow_the_canvas) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.setExtremeTiles(true).ok());
  ASSERT_TRUE(s.resize(1800, 300, 1).ok());
  EXPECT_EQ(s.extremeTiles().columns, 2) << "a wide, low canvas puts them side by side";
  EXPECT_EQ(s.extremeTiles().rows, 1);
  ASSERT_TRUE(s.resize(400, 900, 1).ok());
  EXPECT_EQ(s.extremeTiles().columns, 1) << "a tall canvas stacks them";
  EXPECT_EQ(s.extremeTiles().rows, 2);
}

}  // namespace ink
