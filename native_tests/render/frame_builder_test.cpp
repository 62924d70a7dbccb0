#include "core/render/frame_builder.hpp"

#include <gtest/gtest.h>

#include "native_tests/support/drawing_of.hpp"

#include <cstring>

#include "core/render/drawing_changes.hpp"
#include "core/render/ink_colour.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

Document documentOf(int strokes) {
  Document d;
  for (int k = 0; k < strokes; ++k) {
    Stroke s = test::strokeOf(test::curvePath({double(k % 40) * 25, double(k / 40) * 30}, 3));
    s.id = d.newStrokeId();
    d.strokes.push_back(s);
  }
  return d;
}

std::size_t countOf(const std::vector<MeshRange>& ranges) {
  std::size_t n = 0;
  for (const MeshRange& r : ranges) n += r.count;
  return n;
}

bool allFrom(const std::vector<MeshRange>& ranges, std::size_t first) {
  for (const MeshRange& r : ranges)
    if (r.first < first) return false;
  return true;
}

// Vertices of `s` drawn on its own.
std::size_t verticesOfAlone(const Stroke& s) {
  Document one;
  one.strokes.push_back(s);
  FrameBuilder alone;
  return alone.build(drawingOf(one, 1), nullptr, Overlay{}, View{}).document.vertices.size();
}

TEST(FrameBuilder, draw_calls_do_not_grow_with_the_number_of_strokes) {
  Overlay overlay;
  overlay.handles.push_back({{5, 5}});
  Stroke live = test::strokeOf(test::linePath({0, 0}, {50, 50}, 3, 3));
  FrameBuilder one, many;
  const RenderFrame& a = one.build(drawingOf(documentOf(1), 1), &live, overlay, View{});
  const RenderFrame& b = many.build(drawingOf(documentOf(1000), 1), &live, overlay, View{});
  EXPECT_EQ(a.commands.size(), 3u);
  EXPECT_EQ(b.commands.size(), a.commands.size());
  EXPECT_GT(b.document.indices.size(), 500 * a.document.indices.size());
  EXPECT_EQ(b.commands[0].indexCount, b.document.indices.size());
}

TEST(FrameBuilder, an_empty_frame_draws_nothing_on_paper) {
  FrameBuilder fb;
  Document d;
  d.paper = {1, 0.9f, 0.8f, 1};
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  EXPECT_TRUE(f.commands.empty());
  EXPECT_FLOAT_EQ(f.paper[1], 0.9f);
}

TEST(FrameBuilder, appending_a_stroke_dirties_only_the_tail) {
  Document d = documentOf(10);
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  std::vector<InkVertex> before = f.document.vertices;
  std::size_t indicesBefore = f.document.indices.size();
  std::uint64_t generation = f.document.generation;
  d.strokes.push_back(test::strokeOf(test::curvePath({500, 500}, 6)));
  fb.build(drawingOf(d, 2), nullptr, Overlay{}, View{});
  EXPECT_EQ(f.document.generation, generation + 1);
  EXPECT_TRUE(allFrom(f.document.dirtyVertices, before.size()));
  EXPECT_TRUE(allFrom(f.document.dirtyIndices, indicesBefore));
  EXPECT_EQ(countOf(f.document.dirtyVertices), verticesOfAlone(d.strokes.back()));
  ASSERT_GT(f.document.vertices.size(), before.size());
  EXPECT_EQ(0, std::memcmp(before.data(), f.document.vertices.data(), before.size() * sizeof(InkVertex)));
}

TEST(FrameBuilder, an_unchanged_document_keeps_its_generation) {
  Document d = documentOf(20);
  FrameBuilder fb;
  View v;
  std::uint64_t g = fb.build(drawingOf(d, 1), nullptr, Overlay{}, v).document.generation;
  EXPECT_EQ(fb.build(drawingOf(d, 1), nullptr, Overlay{}, v).document.generation, g);
  EXPECT_EQ(fb.build(drawingOf(d, 2), nullptr, Overlay{}, v).document.generation, g);  // new revision, same content
  v.panX = 300;
  v.panY = -40;
  EXPECT_EQ(fb.build(drawingOf(d, 2), nullptr, Overlay{}, v).document.generation, g);  // panning never re-tessellates
}

TEST(FrameBuilder, drawing_a_live_stroke_leaves_the_document_alone) {
  Document d = documentOf(50);
  FrameBuilder fb;
  Stroke live = test::strokeOf(test::linePath({0, 0}, {10, 0}, 3, 3));
  const RenderFrame& f = fb.build(drawingOf(d, 1), &live, Overlay{}, View{});
  std::uint64_t docGen = f.document.generation, liveGen = f.live.generation;
  live.path = test::linePath({0, 0}, {40, 0}, 3, 3);
  fb.build(drawingOf(d, 1), &live, Overlay{}, View{});
  EXPECT_EQ(f.document.generation, docGen);
  EXPECT_EQ(f.live.generation, liveGen + 1);
  EXPECT_FALSE(f.live.vertices.empty());
  fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  EXPECT_TRUE(f.live.vertices.empty());
}

// The live stroke's mesh is written over the last frame's (core/render/stroke_rewrite.hpp):
// frame after frame, longer, shorter, filled, a dot, it is the mesh of the stroke drawn alone.
TEST(FrameBuilder, a_live_stroke_redrawn_each_frame_has_the_mesh_it_has_drawn_alone) {
  Document d = documentOf(5);
  FrameBuilder fb;
  std::vector<Stroke> frames = {
      test::strokeOf(test::linePath({0, 0}, {10, 0}, 3, 3)),
      test::strokeOf(test::curvePath({0, 0}, 4)),
      test::strokeOf(test::curvePath({5, 5}, 1)),
      test::strokeOf(test::linePath({0, 0}, {300, 40}, 1, 6, 1, 0.5f)),
      test::filledSquare({10, 10}, 40, {1, 0, 0, 1}),
      test::strokeOf(test::linePath({0, 0}, {0, 0}, 5, 5)),
      test::strokeOf(test::curvePath({0, 0}, 3)),
  };
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const RenderFrame& f = fb.build(drawingOf(d, 1), &frames[k], Overlay{}, View{});
    std::vector<InkVertex> vertices;
    std::vector<std::uint32_t> indices;
    MeshWriter alone{vertices, indices};
    StrokeScratch scratch;
    appendStroke(frames[k], {}, TessellationScale{1.0, kFlattenToleranceDevicePx}, alone, scratch);
    ASSERT_FALSE(vertices.empty()) << "frame " << k;
    ASSERT_EQ(f.live.vertices.size(), vertices.size()) << "frame " << k;
    EXPECT_EQ(0, std::memcmp(f.live.vertices.data(), vertices.data(), vertices.size() * sizeof(InkVertex)))
        << "frame " << k;
    EXPECT_EQ(f.live.indices, indices) << "frame " << k;
  }
}

// A backend keeps the document layer's pixels while documentLayer holds: it must move with
// every change of what that layer draws and with nothing else.
TEST(FrameBuilder, the_document_layer_changes_only_with_what_it_draws) {
  Document d = documentOf(30);
  FrameBuilder fb;
  View v;
  Stroke live = test::strokeOf(test::linePath({0, 0}, {10, 0}, 3, 3));
  Overlay overlay;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, overlay, v);
  const std::uint64_t layer = f.documentLayer;
  fb.build(drawingOf(d, 1), &live, overlay, v);
  live.path = test::linePath({0, 0}, {60, 20}, 3, 3);
  overlay.handles.push_back({{5, 5}});
  fb.build(drawingOf(d, 1), &live, overlay, v);
  v.panX = 120;  // the view is the backend's to compare
  fb.build(drawingOf(d, 1), &live, overlay, v);
  EXPECT_EQ(f.documentLayer, layer) << "the live stroke, the overlay and panning leave the layer alone";

  fb.build(drawingOf(d, 2), &live, overlay, v);
  EXPECT_EQ(f.documentLayer, layer + 1) << "a new revision of the drawing";
  d.paper = Rgba{0.9f, 0.9f, 0.8f, 1};
  fb.build(drawingOf(d, 2), &live, overlay, v);
  EXPECT_EQ(f.documentLayer, layer + 2) << "another paper";
  fb.setQuality(RenderQuality{0.5f, true});
  fb.build(drawingOf(d, 2), &live, overlay, v);
  EXPECT_EQ(f.documentLayer, layer + 3) << "another brush quality";
  v.zoom = 4;
  fb.build(drawingOf(d, 2), &live, overlay, v);
  EXPECT_EQ(f.documentLayer, layer + 4) << "re-tessellated for a zoom";
  fb.build(drawingOf(d, 2), nullptr, Overlay{}, v);
  EXPECT_EQ(f.documentLayer, layer + 4);
}

// A pen-up lays one stroke on top: the frame says which layer it grew from and the commands of
// just that stroke, so a backend keeping that layer draws only them. Anything else: nothing.
TEST(FrameBuilder, strokes_laid_on_top_are_drawn_over_the_layer_they_grew_from) {
  Document d = documentOf(30);
  DrawingChanges changes;
  std::uint64_t revision = 1;
  changes.reset(revision);
  auto viewOf = [&] {
    DrawingView v = drawingOf(d, revision);
    v.changes = &changes;
    return v;
  };
  auto said = [&](DrawingStep step) { changes.add(++revision, std::span<const DrawingStep>(&step, 1)); };
  FrameBuilder fb;
  const RenderFrame& f = fb.build(viewOf(), nullptr, Overlay{}, View{});
  EXPECT_EQ(f.layerBase, 0u) << "the first frame grew from nothing";
  const std::uint64_t first = f.documentLayer;
  const std::size_t before = f.document.indices.size();

  Stroke s = test::strokeOf(test::curvePath({300, 200}, 4));
  s.id = d.newStrokeId();
  d.strokes.push_back(s);
  said({{}, {30}});
  fb.build(viewOf(), nullptr, Overlay{}, View{});
  EXPECT_EQ(f.documentLayer, first + 1);
  EXPECT_EQ(f.layerBase, first);
  ASSERT_FALSE(f.layerAppend.empty());
  std::size_t drawn = 0;
  for (const DrawCommand& c : f.layerAppend) {
    EXPECT_EQ(c.mesh, MeshId::Document);
    EXPECT_FALSE(c.isBrush());
    drawn += c.indexCount;
  }
  EXPECT_EQ(drawn, f.document.indices.size() - before) << "the new stroke's triangles, and only they";

  fb.build(viewOf(), nullptr, Overlay{}, View{});
  EXPECT_EQ(f.layerBase, 0u) << "an unchanged frame has nothing laid on top";
  EXPECT_TRUE(f.layerAppend.empty());

  d.strokes.erase(d.strokes.begin() + 4);
  said({{4}, {}});
  fb.build(viewOf(), nullptr, Overlay{}, View{});
  EXPECT_EQ(f.layerBase, 0u) << "a stroke taken out changes what lies under the others";
  EXPECT_TRUE(f.layerAppend.empty());

  Stroke under = test::strokeOf(test::curvePath({100, 100}, 4));
  under.id = d.newStrokeId();
  d.strokes.insert(d.strokes.begin(), under);
  said({{}, {0}});
  fb.build(viewOf(), nullptr, Overlay{}, View{});
  EXPECT_EQ(f.layerBase, 0u) << "a stroke put under the others is not on top";

  Stroke paint = test::strokeOf(test::curvePath({200, 300}, 6));
  paint.style.brush.kind = BrushKind::Paint;
  paint.id = d.newStrokeId();
  d.strokes.push_back(paint);
  said({{}, {std::uint32_t(d.strokes.size() - 1)}});
  fb.build(viewOf(), nullptr, Overlay{}, View{});
  EXPECT_EQ(f.layerBase, 0u) << "a brush stroke on top is drawn through its own targets: the layer is drawn again";

  d.strokes.push_back(s);
  d.strokes.back().id = d.newStrokeId();
  said({{}, {std::uint32_t(d.strokes.size() - 1)}});
  d.paper = Rgba{0.95f, 0.9f, 0.8f, 1};
  fb.build(viewOf(), nullptr, Overlay{}, View{});
  EXPECT_EQ(f.layerBase, 0u) << "another paper under the new stroke";

  d.strokes.push_back(s);
  d.strokes.back().id = d.newStrokeId();
  fb.build(drawingOf(d, ++revision), nullptr, Overlay{}, View{});
  EXPECT_EQ(f.layerBase, 0u) << "a drawing that does not say how it changed";
}

TEST(FrameBuilder, zoom_beyond_the_bucket_retessellates) {
  Document d = documentOf(5);
  FrameBuilder fb;
  View v;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, v);
  std::uint64_t g = f.document.generation;
  std::size_t coarse = f.document.vertices.size();
  v.zoom = 1.3;  // within the bucket
  fb.build(drawingOf(d, 1), nullptr, Overlay{}, v);
  EXPECT_EQ(f.document.generation, g);
  v.zoom = 4;
  fb.build(drawingOf(d, 1), nullptr, Overlay{}, v);
  EXPECT_EQ(f.document.generation, g + 1);
  EXPECT_EQ(f.document.dirtyVertices, (std::vector<MeshRange>{{0, f.document.vertices.size()}}));
  EXPECT_GT(f.document.vertices.size(), coarse);  // finer flattening up close
  v.zoom = 1;
  fb.build(drawingOf(d, 1), nullptr, Overlay{}, v);
  EXPECT_EQ(f.document.vertices.size(), coarse);
}

// `f`'s document draws exactly what a fresh build of `d` draws: the same triangles, vertex for
// vertex, in the same order (wherever they lie in the arrays).
void expectSameAsFreshBuild(const RenderFrame& f, const Document& d) {
  FrameBuilder fresh;
  const RenderFrame& g = fresh.build(drawingOf(d, 1), nullptr, Overlay{}, f.view);
  const std::vector<InkVertex> drawn = test::drawnTriangles(f, MeshId::Document);
  const std::vector<InkVertex> expected = test::drawnTriangles(g, MeshId::Document);
  ASSERT_EQ(drawn.size(), expected.size());
  EXPECT_EQ(0, std::memcmp(drawn.data(), expected.data(), drawn.size() * sizeof(InkVertex)));
}

TEST(FrameBuilder, deleting_a_stroke_matches_a_fresh_build) {
  Document d = documentOf(30);
  FrameBuilder incremental;
  const RenderFrame& f = incremental.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  std::size_t firstChanged = 0;
  {
    FrameBuilder prefix;
    Document head = d;
    head.strokes.resize(12);
    firstChanged = prefix.build(drawingOf(head, 1), nullptr, Overlay{}, View{}).document.indices.size();
  }
  d.strokes.erase(d.strokes.begin() + 12);
  std::swap(d.strokes[20], d.strokes[25]);
  incremental.build(drawingOf(d, 2), nullptr, Overlay{}, View{});
  // Nothing tessellated, no vertex moved: the strokes after the deleted one keep their data.
  EXPECT_EQ(incremental.lastDocumentRebuild().tessellated, 0u);
  EXPECT_TRUE(f.document.dirtyVertices.empty());
  EXPECT_TRUE(allFrom(f.document.dirtyIndices, firstChanged));
  expectSameAsFreshBuild(f, d);
}

TEST(FrameBuilder, pen_up_tessellates_only_the_new_stroke) {
  Document d = documentOf(200);
  FrameBuilder fb;
  fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 200u);
  d.strokes.push_back(test::strokeOf(test::curvePath({300, 300}, 5)));
  const RenderFrame& f = fb.build(drawingOf(d, 2), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 1u);
  EXPECT_EQ(fb.lastDocumentRebuild().copied, 0u);
  EXPECT_EQ(fb.lastDocumentRebuild().kept, 200u);
  expectSameAsFreshBuild(f, d);
}

TEST(FrameBuilder, changing_a_stroke_in_the_middle_tessellates_only_that_stroke) {
  Document d = documentOf(100);
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  std::size_t firstChanged = 0;
  {
    FrameBuilder prefix;
    Document head = d;
    head.strokes.resize(40);
    firstChanged = prefix.build(drawingOf(head, 1), nullptr, Overlay{}, View{}).document.vertices.size();
  }
  // Wider: more vertices and triangles, yet nothing else moves: only its own data is written.
  d.strokes[40].path = test::curvePath({0, 0}, 30);
  fb.build(drawingOf(d, 2), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 1u);
  EXPECT_EQ(fb.lastDocumentRebuild().kept, 99u);
  EXPECT_EQ(countOf(f.document.dirtyVertices), verticesOfAlone(d.strokes[40]));
  EXPECT_LT(countOf(f.document.dirtyIndices), f.document.indices.size() / 10);
  EXPECT_TRUE(allFrom(f.document.dirtyVertices, firstChanged));
  expectSameAsFreshBuild(f, d);
  // Recoloured in place: same sizes, nothing moves.
  d.strokes[70].style.color = {0.2f, 0.6f, 0.1f, 0.5f};
  fb.build(drawingOf(d, 3), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 1u);
  expectSameAsFreshBuild(f, d);
  // Deleted: nothing is tessellated.
  d.strokes.erase(d.strokes.begin() + 10);
  fb.build(drawingOf(d, 4), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 0u);
  EXPECT_EQ(fb.lastDocumentRebuild().kept, 99u);
  expectSameAsFreshBuild(f, d);
}

TEST(FrameBuilder, a_stroke_changed_in_place_never_renders_stale) {
  Document d = documentOf(30);
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  // One control point nudged in place (same vector, same size), then one width.
  d.strokes[12].path.points[4].y += 0.25;
  fb.build(drawingOf(d, 2), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 1u);
  expectSameAsFreshBuild(f, d);
  d.strokes[29].path.widths[6] += 0.5f;
  fb.build(drawingOf(d, 3), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 1u);
  expectSameAsFreshBuild(f, d);
}

TEST(FrameBuilder, undoing_a_pen_up_removes_only_the_tail) {
  Document d = documentOf(50);
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  std::size_t vertices = f.document.vertices.size(), indices = f.document.indices.size();
  Document grown = d;
  grown.strokes.push_back(test::strokeOf(test::curvePath({300, 300}, 5)));
  fb.build(drawingOf(grown, 2), nullptr, Overlay{}, View{});
  fb.build(drawingOf(d, 3), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 0u);
  EXPECT_EQ(f.document.vertices.size(), vertices);
  EXPECT_EQ(f.document.indices.size(), indices);
  EXPECT_TRUE(allFrom(f.document.dirtyIndices, indices));
  expectSameAsFreshBuild(f, d);
}

TEST(FrameBuilder, a_filled_stroke_has_holes_where_closed_strokes_lie_inside) {
  Rgba red{1, 0, 0, 1};
  std::uint32_t redPacked = packPremultiplied(red);
  Document d;
  d.strokes.push_back(test::filledSquare({0, 0}, 100, red));
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, redPacked), 10000.0, 1e-3);
  Stroke inner = test::strokeOf(test::polygonPath({{30, 30}, {70, 30}, {70, 70}, {30, 70}}, 2));
  inner.closed = true;  // closed but unfilled: it still cuts the hole
  d.strokes.push_back(inner);
  fb.build(drawingOf(d, 2), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 2u);  // the outer fill changed too
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, redPacked), 10000.0 - 1600.0, 1e-3);
  // An open stroke inside cuts nothing.
  d.strokes[1].closed = false;
  fb.build(drawingOf(d, 3), nullptr, Overlay{}, View{});
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, redPacked), 10000.0, 1e-3);
  // Nor does a filled shape inside, before or after it in the drawing order (it is a shape of its
  // own: a part behind the body stays hidden, a fading one shows the fill beneath, not the paper).
  Rgba faint{0, 0, 1, 0.02f};
  d.strokes[1].closed = true;
  d.strokes[1].style.fill = faint;
  fb.build(drawingOf(d, 4), nullptr, Overlay{}, View{});
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, redPacked), 10000.0, 1e-3);
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, packPremultiplied(faint)), 1600.0, 1e-3);
  std::swap(d.strokes[0], d.strokes[1]);
  fb.build(drawingOf(d, 5), nullptr, Overlay{}, View{});
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, redPacked), 10000.0, 1e-3);
  expectSameAsFreshBuild(f, d);
  // Its fill taken away, it cuts the hole again (the key of the outer fill follows it).
  d.strokes[0].style.fill.reset();
  fb.build(drawingOf(d, 6), nullptr, Overlay{}, View{});
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, redPacked), 10000.0 - 1600.0, 1e-3);
  expectSameAsFreshBuild(f, d);
}

TEST(FrameBuilder, fills_are_drawn_before_their_outline) {
  Document d;
  d.strokes.push_back(test::filledSquare({0, 0}, 50, {0, 0, 1, 1}));
  FrameBuilder fb;
  const RenderFrame& f = fb.build(drawingOf(d, 1), nullptr, Overlay{}, View{});
  std::uint32_t fill = packPremultiplied({0, 0, 1, 1});
  std::size_t lastFill = 0, firstInk = f.document.indices.size();
  for (std::size_t k = 0; k < f.document.indices.size(); k += 3) {
    std::uint32_t c = f.document.vertices[f.document.indices[k]].rgba;
    if (c == fill) lastFill = k;
    else firstInk = std::min(firstInk, k);
  }
  EXPECT_LT(lastFill, firstInk);
  // The fill has no edge of its own (its outline covers it): fully covered inside.
  EXPECT_EQ(f.document.vertices[f.document.indices[0]].halfWidth, kNoEdge);
  EXPECT_NEAR(test::inkAlphaAt(f.document.vertices, std::vector<std::uint32_t>(f.document.indices.begin(), f.document.indices.begin() + std::ptrdiff_t(firstInk)), {20.3, 30.1}, 1), 1.0, 1e-9);
}

TEST(FrameBuilder, overlay_sizes_are_constant_on_screen) {
  Overlay o;
  o.lines.push_back({{{0, 0}, {100, 0}}, false, 2.0f});
  o.handles.push_back({{50, 50}, 10.0f, HandleShape::Square});
  FrameBuilder fb;
  View v;
  v.devicePixelRatio = 2;
  const RenderFrame& f = fb.build(drawingOf(Document{}, 1), nullptr, o, v);
  ASSERT_FALSE(f.overlay.vertices.empty());
  float maxExtrude = 0;
  for (const InkVertex& x : f.overlay.vertices)
    if (x.y > 40) maxExtrude = std::max(maxExtrude, std::abs(x.extrudeX));
  EXPECT_NEAR(maxExtrude, 10.0f + 0.5f, 1e-4f);  // half of 10 CSS px at 2 device px per CSS px, plus feather
  std::uint64_t g = f.overlay.generation;
  v.panX = 20;
  fb.build(drawingOf(Document{}, 1), nullptr, o, v);
  EXPECT_EQ(f.overlay.generation, g);
  std::size_t solid = f.overlay.vertices.size();
  o.lines[0].dashed = true;
  fb.build(drawingOf(Document{}, 1), nullptr, o, v);
  EXPECT_EQ(f.overlay.generation, g + 1);
  EXPECT_GT(f.overlay.vertices.size(), solid + 4 * 8);  // ten dashes of 6 CSS px, each its own piece
}

}  // namespace
}  // namespace ink
