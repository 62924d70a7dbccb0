// Closing as the pen tool applies it (pen_tool.hpp, closing.hpp): on screen, at any zoom.
#include <gtest/gtest.h>

#include <cmath>

#include "core/editor/editor.hpp"
#include "native_tests/editor/oversketch_script.hpp"

namespace ink {

using namespace ink::test;

namespace {
// A C of radius `r` (scene px) whose ends are `gap` scene px apart, opening to the right.
std::vector<Sample> cShape(double r, double gap) {
  double half = std::asin(0.5 * gap / r) * 180.0 / 3.14159265358979;
  return arcSamples({300, 300}, r, half, 360.0 - half);
}
}  // namespace

TEST(PenClosing, a_c_with_an_8_px_gap_stays_open_at_zoom_1_and_2) {
  for (double zoom : {1.0, 2.0}) {
    Editor ed;
    ed.brush().fillClosed = true;
    setZoom(ed, zoom);
    drawScene(ed, cShape(60, 8.0 / zoom));  // 8 px on screen
    ASSERT_EQ(ed.document().strokes.size(), 1u);
    EXPECT_FALSE(ed.document().strokes[0].closed) << "zoom " << zoom;
    EXPECT_FALSE(ed.document().strokes[0].style.fill) << "zoom " << zoom;
    drawScene(ed, cShape(30, 8.0), 0);  // 8 scene px: 16 on screen at zoom 2
    EXPECT_FALSE(ed.document().strokes.at(1).closed) << "zoom " << zoom;
  }
}

TEST(PenClosing, a_loop_drawn_round_closes_and_fills_at_every_zoom) {
  for (double zoom : {0.5, 1.0, 2.0, 4.0}) {
    Editor ed;
    ed.brush().fillClosed = true;
    setZoom(ed, zoom);
    drawScene(ed, cShape(60, 3.0 / zoom));  // ends 3 px apart on screen
    ASSERT_EQ(ed.document().strokes.size(), 1u);
    EXPECT_TRUE(ed.document().strokes[0].closed) << "zoom " << zoom;
    EXPECT_TRUE(ed.document().strokes[0].style.fill) << "zoom " << zoom;
  }
}

TEST(PenClosing, ends_whose_ink_touches_close_even_past_6_px) {
  Editor ed;
  ed.brush().style.pressure.enabled = false;
  ed.brush().style.pressure.maxWidth = 12;
  drawScene(ed, cShape(60, 9.0));  // 9 px apart, 12 px wide: the caps overlap
  EXPECT_TRUE(ed.document().strokes.at(0).closed);
}

TEST(PenClosing, a_hairpin_stroke_stays_open) {
  Editor ed;
  std::vector<Sample> s = handLine({100, 100}, {300, 100});
  for (const Sample& x : handLine({300, 104}, {102, 104})) s.push_back(x);
  for (std::size_t i = 0; i < s.size(); ++i) s[i].time = 4.0 * i;
  drawScene(ed, s);
  EXPECT_FALSE(ed.document().strokes.at(0).closed);
}

}  // namespace ink
