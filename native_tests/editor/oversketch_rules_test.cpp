// The oversketch rules of core/editor/oversketch.hpp, as an animator meets them: eyes and
// pupils, hatching at every gap and zoom, colour passes, Alt and the toggle.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/editor/editor.hpp"
#include "core/editor/stroke_geometry.hpp"
#include "native_tests/editor/oversketch_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

// An eye: a closed loop of radius 20 drawn once round (and a little over).
Stroke drawEye(Editor& ed, Vec2 c = {200, 200}) {
  drawScene(ed, arcSamples(c, 20, 0, 362));
  EXPECT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_TRUE(ed.document().strokes.at(0).closed);
  return ed.document().strokes.at(0);
}

}  // namespace

TEST(OversketchRules, a_pupil_drawn_in_an_eye_stays_its_own_stroke) {
  for (Vec2 at : {Vec2{200, 200}, Vec2{200, 212}, Vec2{188, 196}}) {  // centred, near the rim
    Editor ed;
    Stroke eye = drawEye(ed);
    drawScene(ed, arcSamples(at, 5, 90, 90 + 360));  // the pupil starts where the eye ends
    ASSERT_EQ(ed.document().strokes.size(), 2u) << at.x << "," << at.y;
    EXPECT_EQ(ed.document().strokes[0], eye);
    EXPECT_EQ(ed.undoLabel(), "Draw");
  }
}

TEST(OversketchRules, a_crescent_highlight_hugging_the_inside_of_the_rim_stays_its_own_stroke) {
  Editor ed;
  Stroke eye = drawEye(ed);
  drawScene(ed, arcSamples({200, 200}, 16, 200, 300));  // 4 px inside the rim, along it
  ASSERT_EQ(ed.document().strokes.size(), 2u);
  EXPECT_EQ(ed.document().strokes[0], eye);
}

TEST(OversketchRules, the_eyes_outline_redrawn_along_its_line_is_corrected) {
  Editor ed;
  Stroke eye = drawEye(ed);
  // The lower lid redrawn a little flatter, wobbling across the line as a hand does.
  drawScene(ed, arcSamples({200, 201.5}, 20, 30, 150, 1.0));
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  const Stroke& s = ed.document().strokes[0];
  EXPECT_EQ(ed.undoLabel(), "Oversketch");
  EXPECT_EQ(s.id, eye.id);
  EXPECT_TRUE(s.closed);
  EXPECT_NE(s.samples, eye.samples);
  // Across the seam too: the correction runs over the point where the eye was begun.
  drawScene(ed, arcSamples({201, 200}, 20, -50, 50));
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_TRUE(ed.document().strokes[0].closed);
  EXPECT_EQ(ed.undoLabel(), "Oversketch");
  EXPECT_LT(nearestOnPath(ed.document().strokes[0].path, {221, 200}).distance, 1.5);
}

TEST(OversketchRules, hatching_lines_stay_their_own_strokes_at_every_gap_and_zoom) {
  for (double zoom : {0.5, 1.0, 2.0, 4.0}) {
    for (double gap : {2.0, 4.0, 6.0, 8.0, 10.0, 12.0}) {
      Editor ed;
      setZoom(ed, zoom);
      // Five diagonal lines 120 scene px long, side by side, as a hand draws them: each a little
      // bowed, its ends a few px off the others', every other one drawn back up.
      Vec2 along = glm::normalize(Vec2{1, 1}), across{-along.y, along.x};
      for (int i = 0; i < 5; ++i) {
        Vec2 base = Vec2{100, 100} + across * (gap * i);
        Vec2 a = base + along * (3.0 * std::sin(i * 2.1)), b = base + along * (120 + 3.0 * std::cos(i * 1.7));
        std::vector<Sample> l = handLine(a, b, 0.6 * std::sin(i * 1.3));
        if (i % 2) l = handLine(b, a, 0.6 * std::sin(i * 1.3));
        drawScene(ed, l);
        ASSERT_EQ(ed.document().strokes.size(), std::size_t(i + 1))
            << "line " << i << " at gap " << gap << " px, zoom " << zoom;
      }
    }
  }
}

TEST(OversketchRules, a_different_colour_never_merges_even_drawn_right_over_the_line) {
  for (double offset : {0.0, 1.0, 3.0, 14.0}) {
    Editor ed;
    ed.brush().style.color = {0.9f, 0.1f, 0.1f, 1};
    drawScene(ed, handLine({100, 200}, {400, 200}));
    Stroke red = ed.document().strokes.at(0);
    ed.brush().style.color = {0.1f, 0.2f, 0.9f, 1};
    drawScene(ed, handLine({180, 200 + offset}, {320, 200 + offset}));  // along the middle
    drawScene(ed, handLine({400, 200 + offset}, {480, 210 + offset}));  // on from its end
    ASSERT_EQ(ed.document().strokes.size(), 3u) << "offset " << offset;
    EXPECT_EQ(ed.document().strokes[0], red);
  }
}

TEST(OversketchRules, another_brush_kind_or_opacity_never_merges) {
  Editor ed;
  drawScene(ed, handLine({100, 200}, {400, 200}));
  ed.brush().style.brush.kind = BrushKind::Paint;
  drawScene(ed, handLine({180, 201}, {320, 201}));
  ed.brush().style.brush.kind = BrushKind::Solid;
  ed.brush().style.color.a = 0.5f;
  drawScene(ed, handLine({180, 201}, {320, 201}));
  EXPECT_EQ(ed.document().strokes.size(), 3u);
}

TEST(OversketchRules, the_same_ink_along_the_line_replaces_that_part_at_every_zoom) {
  for (double zoom : {0.5, 1.0, 2.0, 4.0}) {
    Editor ed;
    setZoom(ed, zoom);
    drawScene(ed, handLine({100, 200}, {400, 200}));
    Stroke before = ed.document().strokes.at(0);
    double off = 2.5 / zoom;  // 2.5 screen px: on the line's ink
    drawScene(ed, handLine({180, 200 + off}, {320, 200 + off}, 1.0 / zoom));
    ASSERT_EQ(ed.document().strokes.size(), 1u) << "zoom " << zoom;
    EXPECT_EQ(ed.document().strokes[0].id, before.id);
    EXPECT_EQ(ed.undoLabel(), "Oversketch");
  }
}

TEST(OversketchRules, a_line_beside_another_out_of_its_reach_is_a_new_line) {
  Editor ed;
  drawScene(ed, handLine({100, 200}, {400, 200}));
  drawScene(ed, handLine({180, 207}, {320, 207}));  // 7 px: paper between the two inks
  EXPECT_EQ(ed.document().strokes.size(), 2u);
}

TEST(OversketchRules, a_short_tick_across_or_a_scribble_on_the_line_is_a_new_stroke) {
  Editor ed;
  drawScene(ed, handLine({100, 200}, {400, 200}));
  drawScene(ed, handLine({200, 195}, {205, 205}));
  drawScene(ed, handLine({250, 201}, {260, 201}));  // along it, but shorter than 16 px
  EXPECT_EQ(ed.document().strokes.size(), 3u);
}

TEST(OversketchRules, extending_needs_the_pen_down_at_the_end_and_the_ends_direction) {
  Editor ed;
  drawScene(ed, handLine({100, 200}, {300, 200}));
  Stroke s = ed.document().strokes.at(0);
  for (auto [a, b] : {std::pair{Vec2{300, 200}, Vec2{300, 300}},    // on from the end, turning 90 degrees
                      std::pair{Vec2{302, 201}, Vec2{200, 230}},    // back along the stroke
                      std::pair{Vec2{400, 200}, Vec2{301, 200}}}) {  // drawn towards the end
    drawScene(ed, handLine(a, b));
    ASSERT_EQ(ed.document().strokes.size(), 2u) << a.x << "," << a.y;
    EXPECT_EQ(ed.document().strokes[0], s);
    ASSERT_TRUE(ed.undo());
  }
  drawScene(ed, handLine({301, 201}, {360, 230}));  // on from the end, 26 degrees off: extends
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_EQ(ed.undoLabel(), "Oversketch");
  EXPECT_NEAR(ed.document().strokes[0].path.points.back().x, 360, 1.0);
  drawScene(ed, handLine({100, 201}, {40, 190}));  // from the start, outwards: prepends
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_NEAR(ed.document().strokes[0].path.points.front().x, 40, 1.0);
}

TEST(OversketchRules, extending_a_closed_stroke_never_happens) {
  Editor ed;
  Stroke eye = drawEye(ed);
  Vec2 end{eye.samples.back().x, eye.samples.back().y};
  drawScene(ed, handLine(end, end + Vec2{0, 60}));  // from the eye's seam, on in its direction
  EXPECT_EQ(ed.document().strokes.size(), 2u);
  EXPECT_EQ(ed.document().strokes[0], eye);
}

TEST(OversketchRules, alt_at_pen_down_draws_a_plain_stroke) {
  Editor ed;
  drawScene(ed, handLine({100, 200}, {400, 200}));
  Stroke s = ed.document().strokes.at(0);
  drawScene(ed, handLine({180, 201}, {320, 201}), pointer_record::kFlagPlainStroke);
  drawScene(ed, handLine({400, 200}, {480, 205}), pointer_record::kFlagPlainStroke);
  ASSERT_EQ(ed.document().strokes.size(), 3u);
  EXPECT_EQ(ed.document().strokes[0], s);
  drawScene(ed, handLine({180, 201}, {320, 201}));  // without Alt: the correction
  EXPECT_EQ(ed.undoLabel(), "Oversketch");
}

TEST(OversketchRules, with_the_toggle_off_every_stroke_is_new) {
  Editor ed;
  ed.brush().oversketch = false;
  drawScene(ed, handLine({100, 200}, {400, 200}));
  drawScene(ed, handLine({180, 201}, {320, 201}));
  drawScene(ed, handLine({400, 200}, {480, 205}));
  EXPECT_EQ(ed.document().strokes.size(), 3u);
  ed.brush().oversketch = true;
  drawScene(ed, handLine({180, 201}, {320, 201}));
  EXPECT_EQ(ed.document().strokes.size(), 3u);
  EXPECT_EQ(ed.undoLabel(), "Oversketch");
}

}  // namespace ink
