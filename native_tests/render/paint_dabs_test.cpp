// Paint placed on an approximate 3D object (Stroke::paintDabs): a stroke with no path of its
// own draws exactly its dabs, and its render keys, dab cache and frame see every change of one.
#include <gtest/gtest.h>

#include <cmath>

#include "native_tests/support/drawing_of.hpp"

#include "core/render/brush_dabs.hpp"
#include "core/render/frame_builder.hpp"
#include "core/render/stroke_key.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

// A frame's paint stroke: no path, three dabs (the middle one half faded), a Paint brush.
Stroke placedPaint() {
  Stroke s;
  s.id = "paint-1";
  s.style.brush.kind = BrushKind::Paint;
  s.style.color = {0.8f, 0.3f, 0.1f, 1};
  s.paintDabs = {{10, 20, 4, 1, 0}, {30, 22, 5, 0.5f, 0.3f}, {52, 18, 3, 0.9f, -1}};
  return s;
}

Document documentOf(std::vector<Stroke> strokes) {
  Document d;
  for (Stroke& s : strokes) d.strokes.push_back(std::move(s));
  return d;
}

}  // namespace

TEST(PaintDabs, a_stroke_with_placed_dabs_paints_exactly_those_upright) {
  const Stroke s = placedPaint();
  std::vector<Dab> dabs;
  appendDabs(s, dabs);
  ASSERT_EQ(dabs.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(dabs[k].x, s.paintDabs[k].x);
    EXPECT_EQ(dabs[k].y, s.paintDabs[k].y);
    EXPECT_EQ(dabs[k].radius, s.paintDabs[k].radius);
    EXPECT_EQ(dabs[k].opacity, s.paintDabs[k].opacity) << "the colour's alpha is in the dab's opacity already";
    EXPECT_EQ(dabs[k].angle, s.paintDabs[k].angle);
    EXPECT_EQ(dabs[k].stretch, 1.0f);
  }
}

TEST(PaintDabs, placed_dabs_win_over_a_path_and_bad_ones_are_left_out) {
  Stroke s = placedPaint();
  s.path = test::linePath({0, 0}, {500, 0}, 10, 10);  // spacing along it would give ~100 dabs
  s.style.brush.kind = BrushKind::Air;
  s.paintDabs.push_back({1, 1, 0, 1, 0});                       // no size
  s.paintDabs.push_back({1, 1, 2, 0, 0});                       // no opacity
  s.paintDabs.push_back({std::nanf(""), 1, 2, 1, 0});           // not a number
  s.paintDabs.push_back({1, 1, 2, 1, INFINITY});                // nor this
  s.paintDabs.push_back({70, 5, 2, 7, 0});                      // too opaque: clamped
  std::vector<Dab> dabs;
  appendDabs(s, dabs);
  ASSERT_EQ(dabs.size(), 4u);
  EXPECT_EQ(dabs[3].x, 70.0f);
  EXPECT_EQ(dabs[3].opacity, 1.0f);

  s.style.brush.kind = BrushKind::Solid;  // a solid line is no brush: nothing
  dabs.clear();
  appendDabs(s, dabs);
  EXPECT_TRUE(dabs.empty());
}

TEST(PaintDabs, a_paint_stroke_with_no_path_draws_its_dabs_in_its_place_in_the_order) {
  //   drawing order:  solid A | paint (no path) | solid C
  //   commands:       run(A)  | brush 0         | run(C)
  Document d = documentOf({test::strokeOf(test::linePath({0, 0}, {100, 0}, 4, 4)), placedPaint(),
                           test::strokeOf(test::linePath({0, 40}, {100, 40}, 4, 4))});
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  ASSERT_EQ(f.brushes.size(), 1u);
  ASSERT_EQ(f.commands.size(), 3u);
  EXPECT_FALSE(f.commands[0].isBrush());
  EXPECT_EQ(f.commands[1].brush, 0);
  EXPECT_FALSE(f.commands[2].isBrush());
  const BrushDraw& b = f.brushes[0];
  ASSERT_EQ(b.dabCount, 3u);
  EXPECT_EQ(f.dabs.dabs[b.firstDab + 1].x, 30.0f);
  // The bounds (which the present's damage and the GL scissor are made from) hold every dab.
  EXPECT_FLOAT_EQ(b.boundsLo[0], 10 - 4);
  EXPECT_FLOAT_EQ(b.boundsHi[0], 52 + 3);
  EXPECT_FLOAT_EQ(b.boundsLo[1], 18 - 3);
  EXPECT_FLOAT_EQ(b.boundsHi[1], 22 + 5);
}

TEST(PaintDabs, moving_one_dab_changes_the_keys_and_only_that_strokes_dabs_are_made_again) {
  const Stroke a = placedPaint();
  Stroke b = a;
  b.paintDabs[1].x += 0.25f;
  EXPECT_NE(strokeRenderKey(a), strokeRenderKey(b));
  EXPECT_NE(brushDabKey(a), brushDabKey(b));
  Stroke c = a;
  c.paintDabs[2].opacity = 0.5f;  // a particle fading as its surface turns away
  EXPECT_NE(brushDabKey(a), brushDabKey(c));
  Stroke none = a;
  none.paintDabs.clear();
  EXPECT_NE(strokeRenderKey(a), strokeRenderKey(none));
  EXPECT_EQ(strokeRenderKey(a), strokeRenderKey(placedPaint())) << "the same dabs, the same key";

  Stroke other = placedPaint();
  other.id = "paint-2";
  for (PaintDab& p : other.paintDabs) p.y += 100;
  Document d = documentOf({a, other});
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDabRebuild().generated, 2u);
  const std::uint64_t generation = f.dabs.generation;
  d.strokes[1].paintDabs[0].x = 11;  // the next frame of the animation moves one particle
  fb.build(drawingOf(d, 2), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDabRebuild().generated, 1u);
  EXPECT_EQ(fb.lastDabRebuild().reused, 1u);
  EXPECT_EQ(f.dabs.generation, generation + 1);
  EXPECT_EQ(f.dabs.dirtyFrom, f.brushes[1].firstDab) << "the first stroke's dabs need no upload";
  EXPECT_EQ(f.dabs.dabs[f.brushes[1].firstDab].x, 11.0f);
}

TEST(PaintDabs, draw_calls_do_not_grow_with_the_number_of_particles) {
  Stroke few = placedPaint(), many = placedPaint();
  many.paintDabs.clear();
  for (int k = 0; k < 5000; ++k) many.paintDabs.push_back({float(k % 100), float(k / 100), 2, 0.8f, 0});
  FrameBuilder a, b;
  const RenderFrame& fa = a.build(drawingOf(documentOf({few}), 1), nullptr, Overlay{}, View{});
  const RenderFrame& fb = b.build(drawingOf(documentOf({many}), 1), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.dabs.dabs.size(), 5000u);
  EXPECT_EQ(fa.commands.size(), fb.commands.size());
}

}  // namespace ink
