// Brush strokes in the render data: dab instances, brush commands in drawing order, and the
// per-stroke dab cache.
#include <gtest/gtest.h>

#include "native_tests/support/drawing_of.hpp"

#include "core/render/brush_dabs.hpp"
#include "core/render/frame_builder.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

Stroke brushStroke(BrushKind kind, Vec2 a, Vec2 b, float width = 12, Rgba colour = {0.2f, 0.4f, 0.8f, 0.5f}) {
  Stroke s = test::strokeOf(test::linePath(a, b, width, width), colour);
  s.style.brush.kind = kind;
  return s;
}

Stroke solidStroke(Vec2 a, Vec2 b) { return test::strokeOf(test::linePath(a, b, 4, 4)); }

std::vector<Dab> dabsOf(const Stroke& s) {
  std::vector<Dab> out;
  appendDabs(s, out);
  return out;
}

Document documentOf(std::vector<Stroke> strokes) {
  Document d;
  for (Stroke& s : strokes) {
    s.id = d.newStrokeId();
    d.strokes.push_back(std::move(s));
  }
  return d;
}

TEST(BrushFrame, brush_strokes_split_the_document_batch_in_drawing_order) {
  //   drawing order:  solid A | paint B | solid C | air D
  //   commands:       run(A)  | brush 0 | run(C)  | brush 1
  Document d = documentOf({solidStroke({0, 0}, {100, 0}), brushStroke(BrushKind::Paint, {0, 10}, {100, 10}),
                           solidStroke({0, 20}, {100, 20}), brushStroke(BrushKind::Air, {0, 30}, {100, 30})});
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  ASSERT_EQ(f.commands.size(), 4u);
  ASSERT_EQ(f.brushes.size(), 2u);
  EXPECT_FALSE(f.commands[0].isBrush());
  EXPECT_EQ(f.commands[0].firstIndex, 0u);
  EXPECT_EQ(f.commands[1].brush, 0);
  EXPECT_EQ(f.brushes[0].kind, BrushKind::Paint);
  EXPECT_FALSE(f.commands[2].isBrush());
  EXPECT_EQ(f.commands[2].firstIndex, f.commands[0].indexCount);  // C's triangles follow A's
  EXPECT_EQ(f.commands[2].firstIndex + f.commands[2].indexCount, f.document.indices.size());
  EXPECT_EQ(f.commands[3].brush, 1);
  EXPECT_EQ(f.brushes[1].kind, BrushKind::Air);
}

TEST(BrushFrame, a_paint_stroke_draws_no_outline_only_its_dabs) {
  Document d = documentOf({brushStroke(BrushKind::Paint, {0, 0}, {100, 0})});
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  EXPECT_TRUE(f.document.indices.empty());
  ASSERT_EQ(f.commands.size(), 1u);
  EXPECT_TRUE(f.commands[0].isBrush());

  d.strokes[0].style.brush.kind = BrushKind::Solid;  // the same curve as a solid line is an outline
  const RenderFrame& g = fb.build(drawingOf(d, 2), nullptr, Overlay{}, View{});
  EXPECT_FALSE(g.document.indices.empty());
  EXPECT_TRUE(g.brushes.empty());
}

TEST(BrushFrame, dab_instances_are_the_dabs_of_each_stroke_with_its_colour_and_bounds) {
  Document d = documentOf({brushStroke(BrushKind::Paint, {0, 0}, {80, 0}, 10, {1, 0, 0, 0.5f}),
                           brushStroke(BrushKind::Air, {0, 40}, {50, 60}, 6, {0, 1, 1, 0.05f})});
  d.strokes[1].style.brush.softness = 0.7f;
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  ASSERT_EQ(f.brushes.size(), 2u);
  std::size_t next = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const BrushDraw& b = f.brushes[k];
    std::vector<Dab> expected = dabsOf(d.strokes[k]);
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(b.firstDab, next);
    ASSERT_EQ(b.dabCount, expected.size());
    std::vector<Dab> drawn(f.dabs.dabs.begin() + b.firstDab, f.dabs.dabs.begin() + b.firstDab + b.dabCount);
    EXPECT_EQ(drawn, expected);
    for (const Dab& dab : drawn) {
      EXPECT_LE(b.boundsLo[0], dab.x - dab.radius);
      EXPECT_GE(b.boundsHi[1], dab.y + dab.radius);
    }
    EXPECT_FLOAT_EQ(b.colour[0], d.strokes[k].style.color.r);
    EXPECT_FLOAT_EQ(b.softness, d.strokes[k].style.brush.softness);
    next += b.dabCount;
  }
  EXPECT_EQ(f.dabs.dabs.size(), next);
}

TEST(BrushFrame, an_edit_generates_only_the_changed_strokes_dabs) {
  Document d = documentOf({brushStroke(BrushKind::Paint, {0, 0}, {100, 0}),
                           brushStroke(BrushKind::Paint, {0, 20}, {100, 20}),
                           brushStroke(BrushKind::Air, {0, 40}, {100, 40})});
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDabRebuild().generated, 3u);
  const std::uint64_t generation = f.dabs.generation;
  const std::uint32_t secondFirst = f.brushes[1].firstDab;

  d.strokes[1].path = test::linePath({0, 25}, {140, 25}, 12, 12);  // only the middle stroke moves
  fb.build(drawingOf(d, 2), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDabRebuild().generated, 1u);
  EXPECT_EQ(fb.lastDabRebuild().reused, 2u);
  EXPECT_EQ(f.dabs.generation, generation + 1);
  EXPECT_EQ(f.dabs.dirtyFrom, secondFirst);  // the first stroke's dabs need no upload

  fb.build(drawingOf(d, 3), nullptr, Overlay{}, View{});  // a new revision with the same content
  EXPECT_EQ(fb.lastDabRebuild().generated, 0u);
  EXPECT_EQ(f.dabs.generation, generation + 1);
}

TEST(BrushFrame, draw_commands_do_not_grow_with_the_number_of_dabs) {
  FrameBuilder shortOne, longOne;
  const RenderFrame& a = shortOne.build(drawingOf(documentOf({brushStroke(BrushKind::Air, {0, 0}, {20, 0})}), 1), nullptr,
                                        Overlay{}, View{});
  const RenderFrame& b = longOne.build(drawingOf(documentOf({brushStroke(BrushKind::Air, {0, 0}, {2000, 0})}), 1), nullptr,
                                       Overlay{}, View{});
  EXPECT_GT(b.dabs.dabs.size(), 50 * a.dabs.dabs.size());
  EXPECT_EQ(a.commands.size(), b.commands.size());
}

TEST(BrushFrame, the_live_brush_stroke_comes_after_the_document_and_leaves_it_alone) {
  Document d = documentOf({brushStroke(BrushKind::Paint, {0, 0}, {100, 0})});
  FrameBuilder fb;
  Stroke live = brushStroke(BrushKind::Air, {0, 50}, {30, 50});
  const RenderFrame& f = fb.build(drawingOf(d, 1), &live, Overlay{}, View{});
  ASSERT_EQ(f.brushes.size(), 2u);
  const std::uint32_t documentDabs = f.brushes[0].dabCount;
  EXPECT_EQ(f.brushes[1].firstDab, documentDabs);
  EXPECT_EQ(f.commands.back().brush, 1);
  EXPECT_EQ(f.commands.back().mesh, MeshId::Live);

  live.path = test::linePath({0, 50}, {60, 50}, 12, 12);
  fb.build(drawingOf(d, 1), &live, Overlay{}, View{});
  EXPECT_EQ(f.dabs.dirtyFrom, documentDabs);  // the document's dabs need no upload
  EXPECT_EQ(f.brushes[1].dabCount, dabsOf(live).size());

  fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});  // pen up without a commit: the live paint goes
  EXPECT_EQ(f.brushes.size(), 1u);
  EXPECT_EQ(f.dabs.dabs.size(), documentDabs);
}

TEST(BrushFrame, every_input_of_the_dabs_changes_their_key) {
  const Stroke base = brushStroke(BrushKind::Air, {0, 0}, {100, 0});
  std::vector<Stroke> changed(9, base);
  changed[0].style.brush.kind = BrushKind::Paint;
  changed[1].style.brush.softness = 0.5f;
  changed[2].style.brush.spacing = 0.3f;
  changed[3].style.brush.flowRate = 40;
  changed[4].style.brush.jitter = 0.2f;
  changed[5].style.brush.seed = 7;
  changed[6].style.brush.tipId = "t1";
  changed[7].flow = {0.5f};
  changed[8].flowWeights = {0.5f};
  for (std::size_t k = 0; k < changed.size(); ++k)
    EXPECT_NE(brushDabKey(changed[k]), brushDabKey(base)) << "change " << k;
  Stroke renamed = base;
  renamed.id = "s99";  // the id does not shape the paint
  EXPECT_EQ(brushDabKey(renamed), brushDabKey(base));
}

TEST(BrushFrame, quality_is_clamped_and_carried_in_the_frame) {
  FrameBuilder fb;
  fb.setQuality({0.01f, false});
  const RenderFrame& f = fb.build(drawingOf(Document{}, 1), nullptr, Overlay{}, View{});
  EXPECT_FLOAT_EQ(f.quality.maskScale, 0.25f);
  EXPECT_FALSE(f.quality.smoothTips);
}

}  // namespace
}  // namespace ink
