// The editor keeps where each stroke reaches between pointer events (core/editor/stroke_extents);
// these tests change the drawing in every way the editor can and check that taps, the eraser
// and oversketch still find exactly the strokes that are there now.
#include <gtest/gtest.h>

#include <random>

#include "core/editor/editor.hpp"
#include "core/editor/stroke_extents.hpp"
#include "core/editor/stroke_geometry.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

/// The id of the stroke a select-tool tap at p picks ("" for none); the tool is left as it was.
std::string tapped(Editor& ed, Vec2 p) {
  Tool was = ed.tool();
  ed.setTool(Tool::Select);
  ed.select({});
  tap(ed, p);
  std::string id = ed.selection().empty() ? "" : ed.selection()[0];
  ed.select({});
  ed.setTool(was);
  return id;
}

class Extents : public ::testing::Test {
 protected:
  void SetUp() override {
    draw(ed, line({100, 100}, {500, 100}));  // s1
    draw(ed, line({100, 300}, {500, 300}));  // s2
    ASSERT_EQ(ed.document().strokes.size(), 2u);
    s1 = ed.document().strokes[0].id;
    s2 = ed.document().strokes[1].id;
    // Every probe below follows a tap that has already measured the extents.
    ASSERT_EQ(tapped(ed, {300, 100}), s1);
    ASSERT_EQ(tapped(ed, {300, 300}), s2);
  }
  void erase(Vec2 a, Vec2 b, EraserMode mode = EraserMode::WholeStroke) {
    ed.setEraser(mode, 10);
    ed.setTool(Tool::Eraser);
    drag(ed, a, b);
  }
  Editor ed;
  std::string s1, s2;
};

}  // namespace

TEST_F(Extents, a_stroke_erased_then_brought_back_by_undo_and_erased_again_by_redo_is_hit_accordingly) {
  erase({300, 60}, {300, 140});
  EXPECT_EQ(tapped(ed, {300, 100}), "");
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(tapped(ed, {300, 100}), s1);
  ASSERT_TRUE(ed.redo());
  EXPECT_EQ(tapped(ed, {300, 100}), "");
  EXPECT_EQ(tapped(ed, {300, 300}), s2);
}

TEST_F(Extents, a_stroke_drawn_then_undone_is_no_longer_hit_and_redo_brings_it_back) {
  ed.setTool(Tool::Pen);
  draw(ed, line({100, 500}, {500, 500}));
  std::string s3 = ed.document().strokes.back().id;
  EXPECT_EQ(tapped(ed, {300, 500}), s3);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(tapped(ed, {300, 500}), "");
  ASSERT_TRUE(ed.redo());
  EXPECT_EQ(tapped(ed, {300, 500}), s3);
}

TEST_F(Extents, widening_a_stroke_in_place_widens_its_reach) {
  double half = 0.5 * maxWidth(ed.document().strokes[0].path);
  ASSERT_GT(half, 0);
  Vec2 beside{300, 100 + half + 4.0 + 3.0};  // 3 px past half the width + the tap slack
  EXPECT_EQ(tapped(ed, beside), "");
  ed.setTool(Tool::Select);
  ed.select({s1});
  ed.scaleSelectionWidth((half + 10.0) / half);
  EXPECT_EQ(tapped(ed, beside), s1);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(tapped(ed, beside), "");
}

TEST_F(Extents, a_recoloured_then_moved_stroke_is_hit_where_it_is_now) {
  ed.select({s1});
  ed.setSelectionColor(Rgba{1, 0, 0, 1});
  EXPECT_EQ(tapped(ed, {300, 100}), s1);
  ed.select({s1});
  ed.transformSelection(0, 100, 0, 1, 1);
  EXPECT_EQ(tapped(ed, {300, 100}), "");
  EXPECT_EQ(tapped(ed, {300, 200}), s1);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(tapped(ed, {300, 100}), s1);
  EXPECT_EQ(tapped(ed, {300, 200}), "");
}

TEST_F(Extents, a_stroke_dragged_by_the_select_tool_is_hit_where_it_was_dropped) {
  ed.setTool(Tool::Select);
  drag(ed, {300, 100}, {300, 180});
  EXPECT_EQ(tapped(ed, {300, 100}), "");
  EXPECT_EQ(tapped(ed, {300, 180}), s1);
}

TEST_F(Extents, pieces_of_a_partial_erase_are_hit_and_the_gap_is_not) {
  erase({300, 60}, {300, 140}, EraserMode::Partial);
  ASSERT_EQ(ed.document().strokes.size(), 3u);
  EXPECT_EQ(tapped(ed, {300, 100}), "");
  EXPECT_EQ(tapped(ed, {150, 100}), ed.document().strokes[0].id);
  EXPECT_EQ(tapped(ed, {450, 100}), ed.document().strokes[1].id);
  EXPECT_EQ(tapped(ed, {300, 300}), s2);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(tapped(ed, {300, 100}), s1);
}

TEST_F(Extents, one_eraser_gesture_cuts_the_pieces_it_has_just_made) {
  // Down through s1 at x 200, along under it, up through the piece on its right at x 300,
  // along above it, down through the new right piece at x 400 and on through s2: s1 ends in
  // four pieces, s2 in two.
  ed.setEraser(EraserMode::Partial, 10);
  ed.setTool(Tool::Eraser);
  std::vector<Sample> path = line({200, 60}, {200, 140});
  for (const std::vector<Sample>& leg : {line({200, 140}, {300, 140}), line({300, 140}, {300, 60}),
                                         line({300, 60}, {400, 60}), line({400, 60}, {400, 340})})
    path.insert(path.end(), leg.begin() + 1, leg.end());
  draw(ed, path, Device::Mouse);
  ASSERT_EQ(ed.document().strokes.size(), 6u);
  for (double x : {200.0, 300.0, 400.0}) EXPECT_EQ(tapped(ed, {x, 100}), "") << x;
  for (double x : {150.0, 250.0, 350.0, 450.0}) EXPECT_NE(tapped(ed, {x, 100}), "") << x;
  EXPECT_EQ(tapped(ed, {400, 300}), "");
  EXPECT_NE(tapped(ed, {300, 300}), "");
  EXPECT_NE(tapped(ed, {450, 300}), "");
}

TEST_F(Extents, switching_the_target_drawing_hits_that_drawings_curves_only) {
  auto m = ed.createModel("ball", false);
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(tapped(ed, {300, 100}), "");  // the new extreme is empty
  ed.setTool(Tool::Pen);
  draw(ed, line({100, 200}, {500, 200}));
  std::string c = ed.targetCurves().back().id;
  EXPECT_EQ(tapped(ed, {300, 200}), c);
  DrawingRef extreme = ed.target();
  ASSERT_TRUE(ed.setTarget(DrawingRef{}));
  EXPECT_EQ(tapped(ed, {300, 200}), "");
  EXPECT_EQ(tapped(ed, {300, 100}), s1);
  ASSERT_TRUE(ed.setTarget(extreme));
  EXPECT_EQ(tapped(ed, {300, 200}), c);
  EXPECT_EQ(tapped(ed, {300, 100}), "");
}

TEST_F(Extents, a_stroke_brought_back_by_undo_can_be_oversketched) {
  erase({300, 60}, {300, 140});
  ASSERT_TRUE(ed.undo());
  ed.setTool(Tool::Pen);
  draw(ed, line({150, 103}, {450, 103}));
  ASSERT_EQ(ed.document().strokes.size(), 2u);  // corrected, not added
  EXPECT_EQ(ed.undoLabel(), "Oversketch");
  EXPECT_EQ(ed.document().strokes[0].id, s1);
}

TEST_F(Extents, an_opened_document_is_hit_where_its_strokes_are) {
  Document other;
  Stroke s = ed.document().strokes[1];  // s2's shape, at y 300
  s.id = other.newStrokeId();
  other.strokes.push_back(s);
  ed.replaceDocument(other);
  EXPECT_EQ(tapped(ed, {300, 100}), "");
  EXPECT_EQ(tapped(ed, {300, 300}), s.id);
}

TEST(StrokeExtents, followed_edits_match_a_fresh_measurement_and_other_revisions_measure_again) {
  std::mt19937 rng(7);
  std::vector<Stroke> strokes;
  auto stroke = [&](double y) {
    Stroke s;
    s.path.points = {{0, y}, {10, y + 5}, {20, y - 5}, {30, y}};
    float w = float(1 + rng() % 9);
    s.path.widths = {w, w, w, w};
    s.path.alphas = {1, 1, 1, 1};
    s.id = "s" + std::to_string(y);
    return s;
  };
  for (int i = 0; i < 6; ++i) strokes.push_back(stroke(10.0 * i));
  StrokeExtents cache;
  std::uint64_t revision = 1;
  cache.of(strokes, revision, {});
  for (int step = 0; step < 40; ++step) {
    // Replace a stroke by none, one or two new ones, as the eraser does, and report it.
    std::size_t i = rng() % strokes.size(), count = rng() % 3;
    strokes.erase(strokes.begin() + std::ptrdiff_t(i));
    for (std::size_t k = 0; k < count; ++k)
      strokes.insert(strokes.begin() + std::ptrdiff_t(i + k), stroke(1000.0 + step * 10 + double(k)));
    if (strokes.empty()) strokes.push_back(stroke(5));
    if (strokes.size() == count || i >= strokes.size()) {
      cache.clear();
    } else {
      cache.replaced(strokes, i, count);
    }
    cache.advance({}, revision, revision + 1);
    ++revision;
    const std::vector<StrokeExtent>& got = cache.of(strokes, revision, {});
    ASSERT_EQ(got.size(), strokes.size());
    for (std::size_t k = 0; k < strokes.size(); ++k) {
      StrokeExtent want = extentOf(strokes[k]);
      EXPECT_EQ(got[k].box.min, want.box.min);
      EXPECT_EQ(got[k].box.max, want.box.max);
      EXPECT_EQ(got[k].maxWidth, want.maxWidth);
    }
  }
  // An unreported change (a new revision) or another drawing is measured again.
  strokes[0] = stroke(5000);
  EXPECT_EQ(cache.of(strokes, revision + 1, {}).at(0).box.min, extentOf(strokes[0]).box.min);
  strokes[0] = stroke(6000);
  EXPECT_EQ(cache.of(strokes, revision + 1, DrawingRef{"m1", "e1"}).at(0).box.min,
            extentOf(strokes[0]).box.min);
}

}  // namespace ink
