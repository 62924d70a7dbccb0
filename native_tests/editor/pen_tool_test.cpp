#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/editor/editor.hpp"
#include "core/editor/stroke_geometry.hpp"
#include "native_tests/editor/pointer_script.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink {

using namespace ink::test;

namespace {
std::vector<Sample> circle(Vec2 c, double r, int n, double startDeg = 0, double sweepDeg = 360) {
  std::vector<Sample> out;
  for (int i = 0; i <= n; ++i) {
    double a = (startDeg + sweepDeg * i / n) * std::numbers::pi / 180.0;
    Sample s;
    s.x = c.x + r * std::cos(a), s.y = c.y + r * std::sin(a);
    s.pressure = 0.6f;
    s.time = 4.0 * i;
    out.push_back(s);
  }
  return out;
}
}  // namespace

TEST(PenTool, a_recorded_pen_stroke_becomes_one_stroke_with_its_raw_samples_and_fit_settings) {
  Editor ed;
  ed.brush().fit.tolerance = 0.8;
  const auto& hey = corpus().at("hey");
  draw(ed, hey);
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  const Stroke& s = ed.document().strokes[0];
  EXPECT_EQ(s.samples.size(), hey.size());
  EXPECT_EQ(s.samples.front().time, 0.0);
  for (std::size_t i = 0; i < hey.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.samples[i].x, hey[i].x);
    EXPECT_DOUBLE_EQ(s.samples[i].y, hey[i].y);
    if (i) EXPECT_GE(s.samples[i].time, s.samples[i - 1].time);
  }
  EXPECT_EQ(s.fit, ed.brush().fit);
  EXPECT_EQ(s.device, Device::Pen);
  EXPECT_GT(s.path.segmentCount(), 1u);
  EXPECT_FALSE(s.id.empty());
  EXPECT_TRUE(ed.canUndo());
  EXPECT_EQ(ed.liveStroke(), nullptr);
}

TEST(PenTool, width_follows_pressure_through_the_pressure_curve) {
  Editor ed;
  std::vector<Sample> s = line({100, 100}, {400, 100}, 2.0);
  for (std::size_t i = 0; i < s.size(); ++i) s[i].pressure = float(0.1 + 0.9 * i / (s.size() - 1));
  draw(ed, s);
  const StrokePath& p = ed.document().strokes.at(0).path;
  const PressureCurve& pc = ed.brush().style.pressure;
  EXPECT_NEAR(p.widths.front(), pc.width(0.1f), 0.5);
  EXPECT_NEAR(p.widths.back(), pc.width(1.0f), 0.5);
  EXPECT_LT(p.widths.front() + 2.0f, p.widths.back());
}

TEST(PenTool, a_mouse_stroke_has_constant_width_whatever_the_pressure) {
  Editor ed;
  std::vector<Sample> s = line({100, 100}, {400, 200}, 2.0);
  for (std::size_t i = 0; i < s.size(); ++i) s[i].pressure = float(i % 2 ? 0.1 : 0.9);
  draw(ed, s, Device::Mouse);
  const Stroke& st = ed.document().strokes.at(0);
  EXPECT_EQ(st.device, Device::Mouse);
  for (float w : st.path.widths) EXPECT_FLOAT_EQ(w, ed.brush().style.pressure.maxWidth);
}

TEST(PenTool, a_tap_is_a_dot) {
  Editor ed;
  tap(ed, {50, 60}, Device::Pen);
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  const StrokePath& p = ed.document().strokes[0].path;
  ASSERT_EQ(p.points.size(), 1u);
  EXPECT_EQ(p.points[0], Vec2(50, 60));
  EXPECT_GT(p.widths[0], 0.0f);
}

TEST(PenTool, a_stroke_whose_end_meets_its_start_closes_and_is_filled_when_asked) {
  Editor ed;
  ed.brush().fillClosed = true;
  draw(ed, circle({300, 300}, 80, 120, 0, 358));  // ends ~3 px from its start
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  const Stroke& closed = ed.document().strokes[0];
  EXPECT_TRUE(closed.closed);
  EXPECT_EQ(closed.path.points.front(), closed.path.points.back());
  ASSERT_TRUE(closed.style.fill.has_value());
  EXPECT_EQ(*closed.style.fill, ed.brush().style.color);

  draw(ed, circle({600, 300}, 80, 120, 0, 300));  // a C: open
  EXPECT_FALSE(ed.document().strokes.at(1).closed);
}

TEST(PenTool, closed_strokes_stay_unfilled_unless_fill_is_chosen) {
  Editor ed;
  draw(ed, circle({300, 300}, 80, 120, 0, 358));
  EXPECT_TRUE(ed.document().strokes.at(0).closed);
  EXPECT_FALSE(ed.document().strokes.at(0).style.fill.has_value());
}

TEST(PenTool, predicted_samples_draw_a_tail_that_the_next_batch_discards) {
  Editor ed;
  using namespace pointer_record;
  send(ed, {{Down, Device::Pen, 0, 100, 100, 0.5, 0, 0, 0},
            {Move, Device::Pen, 0, 110, 100, 0.5, 0, 0, 4},
            {Move, Device::Pen, 0, 120, 100, 0.5, 0, 0, 8},
            {Predicted, Device::Pen, 0, 160, 130, 0.5, 0, 0, 20}}, 4);
  ASSERT_NE(ed.liveStroke(), nullptr);
  EXPECT_EQ(ed.liveStroke()->path.points.back(), Vec2(160, 130));
  send(ed, {{Move, Device::Pen, 0, 130, 100, 0.5, 0, 0, 12}});
  ASSERT_NE(ed.liveStroke(), nullptr);
  for (Vec2 p : ed.liveStroke()->path.points) EXPECT_LE(p.y, 101.0);
  send(ed, {{Up, Device::Pen, 0, 140, 100, 0.5, 0, 0, 16}});
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_EQ(ed.document().strokes[0].samples.size(), 5u);  // predicted ones never kept
}

TEST(PenTool, the_live_stroke_shows_the_stroke_being_drawn) {
  Editor ed;
  std::vector<Record> r = strokeRecords(line({0, 0}, {300, 0}, 2.0));
  r.pop_back();  // no up yet
  send(ed, r);
  ASSERT_NE(ed.liveStroke(), nullptr);
  EXPECT_NEAR(ed.liveStroke()->path.points.back().x, 298.0, 3.0);
  EXPECT_TRUE(ed.document().strokes.empty());
}

TEST(PenTool, view_mapping_puts_strokes_at_scene_coordinates) {
  Editor ed;
  View v = ed.view();
  v.zoom = 2;
  v.panX = 100, v.panY = 50;
  ed.setView(v);
  draw(ed, line({300, 250}, {500, 250}, 2.0));  // CSS px
  const Stroke& s = ed.document().strokes.at(0);
  EXPECT_NEAR(s.samples.front().x, 100.0, 1e-9);  // (300 - 100) / 2
  EXPECT_NEAR(s.samples.front().y, 100.0, 1e-9);  // (250 - 50) / 2
  EXPECT_NEAR(s.path.points.back().x, 200.0, 1.0);
}

}  // namespace ink
