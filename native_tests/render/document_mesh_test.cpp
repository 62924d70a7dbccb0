// The document mesh kept stroke by stroke: after any sequence of edits, told how the strokes
// changed or not, it draws exactly what a fresh build draws, in the same order, and a GPU copy
// that received only the dirty ranges draws the same.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/render/frame_builder.hpp"
#include "core/render/ink_colour.hpp"
#include "core/render/mesh_layout.hpp"
#include "native_tests/render/render_fixtures.hpp"
#include "native_tests/support/drawing_of.hpp"

namespace ink {
namespace {

// What the frame draws, in order: each triangle's three vertices, and a marker vertex where a
// brush stroke is laid between the document's runs.
std::vector<InkVertex> drawnSequence(const RenderFrame& f, const std::vector<InkVertex>& vertices,
                                     const std::vector<std::uint32_t>& indices) {
  std::vector<InkVertex> out;
  for (const DrawCommand& c : f.commands) {
    if (c.isBrush()) {
      out.push_back({-1, float(c.brush), 0, 0, 0, 0, 0xB2B2B2B2u});
      continue;
    }
    if (c.mesh != MeshId::Document) continue;
    for (std::size_t k = c.firstIndex; k + 2 < std::size_t(c.firstIndex) + c.indexCount; k += 3) {
      const std::uint32_t a = indices[k], b = indices[k + 1], d = indices[k + 2];
      if (a == b && b == d) continue;
      out.insert(out.end(), {vertices[a], vertices[b], vertices[d]});
    }
  }
  return out;
}

bool sameVertices(const std::vector<InkVertex>& a, const std::vector<InkVertex>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(InkVertex)) == 0);
}

// A GPU buffer pair kept as the GL backend keeps it: whole uploads when a generation was
// skipped or the mesh outgrew it, else only the dirty ranges; what was never sent is garbage.
struct GpuCopy {
  std::vector<InkVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::uint64_t generation = 0;
  bool uploaded = false;
  void upload(const Mesh& m) {
    if (uploaded && generation == m.generation) return;
    const bool partial = uploaded && m.generation == generation + 1;
    vertices.resize(m.vertices.size(), InkVertex{7777, 7777, 0, 0, 0, 0, 0xDEADBEEFu});
    indices.resize(m.indices.size(), 0xFFFFFFFFu);
    if (!partial) {
      vertices = m.vertices;
      indices = m.indices;
    } else {
      for (const MeshRange& r : m.dirtyVertices)
        std::copy_n(m.vertices.begin() + std::ptrdiff_t(r.first), r.count, vertices.begin() + std::ptrdiff_t(r.first));
      for (const MeshRange& r : m.dirtyIndices)
        std::copy_n(m.indices.begin() + std::ptrdiff_t(r.first), r.count, indices.begin() + std::ptrdiff_t(r.first));
    }
    generation = m.generation;
    uploaded = true;
  }
};

Stroke curveAt(std::mt19937& rng) {
  std::uniform_real_distribution<double> x(0, 600), w(1, 9);
  Stroke s = test::strokeOf(test::curvePath({x(rng), x(rng)}, float(w(rng))), {0.1f, 0.3f, 0.7f, 0.8f});
  return s;
}

// A sketch being edited as the editor edits it, each edit also said as a drawing step.
struct Sketch {
  Document doc;
  DrawingChanges changes;
  std::uint64_t revision = 1;
  std::mt19937 rng{12345};

  Sketch() { changes.reset(revision); }
  void said(DrawingStep step) { changes.add(++revision, std::span<const DrawingStep>(&step, 1)); }
  DrawingView view(bool withChanges) const {
    DrawingView v = drawingOf(doc, revision);
    if (withChanges) v.changes = &changes;
    return v;
  }
  std::uint32_t pick() { return std::uniform_int_distribution<std::uint32_t>(0, std::uint32_t(doc.strokes.size() - 1))(rng); }

  // One random edit of the kinds the studio makes.
  void edit() {
    const int kind = std::uniform_int_distribution<int>(0, 11)(rng);
    const std::uint32_t n = std::uint32_t(doc.strokes.size());
    if (n < 3 || kind == 0) {  // pen-up
      doc.strokes.push_back(curveAt(rng));
      return said({{}, {n}});
    }
    const std::uint32_t i = pick();
    Stroke& s = doc.strokes[i];
    switch (kind) {
      case 1:  // recolour
        s.style.color.r = std::uniform_real_distribution<float>(0, 1)(rng);
        return said(replacedAt(i, 1));
      case 2:  // move
        for (Vec2& p : s.path.points) p += Vec2{7, -3};
        return said(replacedAt(i, 1));
      case 3:  // wider: more triangles than it had room for
        for (float& w : s.path.widths) w *= 3;
        return said(replacedAt(i, 1));
      case 4:  // delete
        doc.strokes.erase(doc.strokes.begin() + i);
        return said({{i}, {}});
      case 5:  // undo of a delete: put in a new one there
        doc.strokes.insert(doc.strokes.begin() + i, curveAt(rng));
        return said({{}, {i}});
      case 6: {  // the eraser cuts it in two
        Stroke a = s, b = s;
        a.path = test::linePath(s.path.points.front(), s.path.points[3], 3, 3);
        b.path = test::linePath(s.path.points[3], s.path.points.back(), 5, 2);
        doc.strokes[i] = a;
        doc.strokes.insert(doc.strokes.begin() + i + 1, b);
        return said({{i}, {i, i + 1}});
      }
      case 7: {  // to another place in the drawing order
        Stroke moved = s;
        doc.strokes.erase(doc.strokes.begin() + i);
        const std::uint32_t j = std::uniform_int_distribution<std::uint32_t>(0, n - 1)(rng);
        doc.strokes.insert(doc.strokes.begin() + j, moved);
        return said({{i}, {j}});
      }
      case 8: {  // a filled square, or an unfilled closed one that cuts holes in fills around it
        std::uniform_real_distribution<double> x(0, 500), side(20, 200);
        Stroke sq = test::filledSquare({x(rng), x(rng)}, side(rng), {0.9f, 0.2f, 0.1f, 0.6f});
        if (rng() % 2) sq.style.fill.reset();
        doc.strokes[i] = sq;
        return said(replacedAt(i, 1));
      }
      case 9:  // hidden: drawn not at all
        s.visible = !s.visible;
        return said(replacedAt(i, 1));
      case 10:  // painted with a brush: split the document's runs
        s.style.brush.kind = s.style.brush.kind == BrushKind::Solid ? BrushKind::Paint : BrushKind::Solid;
        return said(replacedAt(i, 1));
      default:  // undo of a pen-up
        doc.strokes.pop_back();
        return said({{n - 1}, {}});
    }
  }
};

void expectDrawsAsFresh(const RenderFrame& f, const GpuCopy& gpu, const Document& d, const char* what, int step) {
  FrameBuilder fresh;
  const RenderFrame& g = fresh.build(drawingOf(d, 1), nullptr, Overlay{}, f.view);
  const std::vector<InkVertex> expected = drawnSequence(g, g.document.vertices, g.document.indices);
  EXPECT_TRUE(sameVertices(drawnSequence(f, f.document.vertices, f.document.indices), expected)) << what << " step " << step;
  EXPECT_TRUE(sameVertices(drawnSequence(f, gpu.vertices, gpu.indices), expected)) << what << " (GPU copy) step " << step;
  // Every index is a live triangle or degenerate: nothing stale is left in the arrays.
  std::size_t live = 0;
  for (std::size_t k = 0; k + 2 < f.document.indices.size(); k += 3) {
    const std::uint32_t a = f.document.indices[k], b = f.document.indices[k + 1], c = f.document.indices[k + 2];
    ASSERT_LT(std::max({a, b, c}), std::max<std::size_t>(f.document.vertices.size(), 1)) << what << " step " << step;
    live += !(a == b && b == c);
  }
  EXPECT_EQ(3 * live, expected.size() - std::size_t(std::count_if(expected.begin(), expected.end(), [](const InkVertex& v) {
                                           return v.rgba == 0xB2B2B2B2u;
                                         })))
      << what << " step " << step;
}

TEST(DocumentMesh, any_sequence_of_edits_draws_as_a_fresh_build_told_or_not) {
  Sketch sketch;
  for (int k = 0; k < 120; ++k) sketch.doc.strokes.push_back(curveAt(sketch.rng));
  FrameBuilder told, untold;
  GpuCopy toldGpu, untoldGpu;
  toldGpu.upload(told.build(sketch.view(true), nullptr, Overlay{}, View{}).document);
  untoldGpu.upload(untold.build(sketch.view(false), nullptr, Overlay{}, View{}).document);
  std::size_t mostRuns = 0;
  for (int step = 0; step < 250; ++step) {
    sketch.edit();
    const RenderFrame& a = told.build(sketch.view(true), nullptr, Overlay{}, View{});
    toldGpu.upload(a.document);
    expectDrawsAsFresh(a, toldGpu, sketch.doc, "told", step);
    const RenderFrame& b = untold.build(sketch.view(false), nullptr, Overlay{}, View{});
    untoldGpu.upload(b.document);
    expectDrawsAsFresh(b, untoldGpu, sketch.doc, "untold", step);
    if (HasFailure()) return;
    // Draw calls stay bounded: the runs of the document, plus one more after each brush stroke.
    std::size_t brushes = 0;
    for (const DrawCommand& c : a.commands) brushes += c.isBrush();
    EXPECT_LE(a.commands.size(), MeshLayout::kMaxRuns + 2 * brushes + 1) << step;
    mostRuns = std::max(mostRuns, a.commands.size() - 2 * brushes);
  }
  EXPECT_GT(mostRuns, 2u);  // strokes did outgrow their places and leave the order of the array
}

TEST(DocumentMesh, an_edit_it_is_told_of_reads_only_the_strokes_it_names) {
  Sketch sketch;
  for (int k = 0; k < 300; ++k) sketch.doc.strokes.push_back(curveAt(sketch.rng));
  FrameBuilder fb;
  fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().keyed, 300u);
  sketch.doc.strokes[150].style.color = {1, 0, 0, 1};
  sketch.said(replacedAt(150, 1));
  fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().keyed, 1u);
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 1u);
  EXPECT_EQ(fb.lastDocumentRebuild().kept, 299u);
  sketch.doc.strokes.erase(sketch.doc.strokes.begin() + 40);
  sketch.said({{40}, {}});
  const RenderFrame& f = fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().keyed, 0u);
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 0u);
  EXPECT_TRUE(f.document.dirtyVertices.empty());  // the strokes after it keep their vertices
  // Told nothing (another maker's view): every stroke is keyed again.
  sketch.doc.strokes[10].style.color = {0, 1, 0, 1};
  ++sketch.revision;
  fb.build(sketch.view(false), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().keyed, 299u);
  EXPECT_EQ(fb.lastDocumentRebuild().tessellated, 1u);
}

TEST(DocumentMesh, a_closed_stroke_told_of_still_cuts_the_hole_in_the_fill_around_it) {
  Sketch sketch;
  Rgba red{1, 0, 0, 1};
  sketch.doc.strokes.push_back(test::filledSquare({0, 0}, 100, red));
  for (int k = 0; k < 20; ++k) sketch.doc.strokes.push_back(curveAt(sketch.rng));
  FrameBuilder fb;
  const RenderFrame& f = fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  const std::uint32_t redPacked = packPremultiplied(red);
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, redPacked), 10000.0, 1e-3);
  Stroke inner = test::strokeOf(test::polygonPath({{30, 30}, {70, 30}, {70, 70}, {30, 70}}, 2));
  inner.closed = true;
  sketch.doc.strokes.push_back(inner);
  sketch.said({{}, {21}});
  fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, redPacked), 10000.0 - 1600.0, 1e-3);
  sketch.doc.strokes.erase(sketch.doc.strokes.begin() + 21);
  sketch.said({{21}, {}});
  fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  EXPECT_NEAR(test::areaOfColour(f.document.vertices, f.document.indices, redPacked), 10000.0, 1e-3);
}

TEST(DocumentMesh, steps_that_do_not_fit_the_strokes_are_not_followed) {
  Sketch sketch;
  for (int k = 0; k < 30; ++k) sketch.doc.strokes.push_back(curveAt(sketch.rng));
  FrameBuilder fb;
  fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  // Two strokes deleted, one said: the counts disagree, so every stroke is looked at.
  sketch.doc.strokes.erase(sketch.doc.strokes.begin() + 3, sketch.doc.strokes.begin() + 5);
  sketch.said({{3}, {}});
  const RenderFrame& f = fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().keyed, 28u);
  GpuCopy gpu;
  gpu.upload(f.document);
  expectDrawsAsFresh(f, gpu, sketch.doc, "misfit", 0);
  // A place past the end: likewise.
  sketch.said({{500}, {}});
  fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().keyed, 28u);
}

TEST(DocumentMesh, growing_strokes_in_the_middle_never_take_more_than_the_bounded_runs) {
  Sketch sketch;
  for (int k = 0; k < 200; ++k) sketch.doc.strokes.push_back(curveAt(sketch.rng));
  FrameBuilder fb;
  GpuCopy gpu;
  gpu.upload(fb.build(sketch.view(true), nullptr, Overlay{}, View{}).document);
  // Each one outgrows its place and goes to the end of the index array: a run of its own, until
  // the array is laid out afresh.
  for (std::uint32_t i = 10; i < 190; i += 9) {
    for (float& w : sketch.doc.strokes[i].path.widths) w *= 4;
    sketch.said(replacedAt(i, 1));
    const RenderFrame& f = fb.build(sketch.view(true), nullptr, Overlay{}, View{});
    gpu.upload(f.document);
    EXPECT_LE(f.commands.size(), MeshLayout::kMaxRuns);
    expectDrawsAsFresh(f, gpu, sketch.doc, "grown", int(i));
  }
}

TEST(DocumentMesh, the_changes_of_another_makers_views_are_not_followed) {
  // Two makers of views, each counting its own revisions: the second's "since revision 1" is not
  // about the first's revision 1.
  Sketch a, b;
  b.rng.seed(99);
  for (int k = 0; k < 30; ++k) a.doc.strokes.push_back(curveAt(a.rng));
  for (int k = 0; k < 30; ++k) b.doc.strokes.push_back(curveAt(b.rng));
  b.doc.strokes[3].style.color = {1, 0, 0, 1};
  b.said(replacedAt(3, 1));
  FrameBuilder fb;
  fb.build(a.view(true), nullptr, Overlay{}, View{});
  const RenderFrame& f = fb.build(b.view(true), nullptr, Overlay{}, View{});
  EXPECT_EQ(fb.lastDocumentRebuild().keyed, 30u);
  GpuCopy gpu;
  gpu.upload(f.document);
  expectDrawsAsFresh(f, gpu, b.doc, "other maker", 0);
}

TEST(DocumentMesh, an_empty_drawing_and_back) {
  Sketch sketch;
  for (int k = 0; k < 5; ++k) sketch.doc.strokes.push_back(curveAt(sketch.rng));
  FrameBuilder fb;
  fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  sketch.doc.strokes.clear();
  sketch.said({{0, 1, 2, 3, 4}, {}});
  const RenderFrame& f = fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  EXPECT_TRUE(f.commands.empty());
  EXPECT_TRUE(f.document.indices.empty());
  EXPECT_TRUE(f.document.vertices.empty());
  sketch.doc.strokes.push_back(curveAt(sketch.rng));
  sketch.said({{}, {0}});
  fb.build(sketch.view(true), nullptr, Overlay{}, View{});
  GpuCopy gpu;
  gpu.upload(f.document);
  expectDrawsAsFresh(f, gpu, sketch.doc, "again", 0);
}

}  // namespace
}  // namespace ink
