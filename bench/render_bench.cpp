// Render data budgets: re-tessellating a 10,000-stroke document from scratch, and the frame
// build while drawing in it (only the live stroke changes).
#include <algorithm>
#include <cmath>
#include <random>

#include "bench/harness.hpp"
#include "core/render/frame_builder.hpp"
#include "native_tests/support/drawing_of.hpp"
#include "native_tests/support/wandering_stroke.hpp"

namespace {

using namespace ink;

Stroke syntheticStroke(std::mt19937& rng, Vec2 start, int segments) {
  return test::wanderingStroke(rng, start, segments, 2, 8);
}

Document syntheticDocument(int strokes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0, 4000), y(0, 3000);
  std::uniform_int_distribution<int> segments(8, 20);
  Document d;
  for (int i = 0; i < strokes; ++i) {
    d.strokes.push_back(syntheticStroke(rng, {x(rng), y(rng)}, segments(rng)));
    d.strokes.back().id = d.newStrokeId();
  }
  return d;
}

static bench::Register retessellate("render", [](std::vector<bench::Figure>& out) {
  Document doc = syntheticDocument(10000, 42);
  View view;
  std::size_t vertices = 0, indices = 0;
  auto runs = bench::timeRuns([&] {
    FrameBuilder fb;
    const RenderFrame& f = fb.build(drawingOf(doc, 1), nullptr, Overlay{}, view);
    vertices = f.document.vertices.size();
    indices = f.document.indices.size();
  }, 500, 3);
  out.push_back({"render.retessellate_10k_cold", bench::median(runs) / 1000.0, "ms", "10,000 strokes of 8-20 cubics, widths 2-8 px, from scratch in a new FrameBuilder (fresh memory; median)"});
  // The app keeps one FrameBuilder: crossing a zoom bucket re-tessellates everything into
  // memory it already has.
  FrameBuilder warm;
  View away = view;
  away.zoom = 0.6;
  std::vector<double> warmRuns;
  for (int k = 0; k < 5; ++k) {
    warm.build(drawingOf(doc, 1), nullptr, Overlay{}, away);
    double t0 = bench::nowMicros();
    warm.build(drawingOf(doc, 1), nullptr, Overlay{}, view);
    warmRuns.push_back(bench::nowMicros() - t0);
  }
  out.push_back({"render.retessellate_10k", bench::median(warmRuns) / 1000.0, "ms", "the same, every stroke re-tessellated by a FrameBuilder in use (zoom bucket change; median)"});
  out.push_back({"render.document_vertices", double(vertices), "count", "vertices of that document at zoom 1"});
  out.push_back({"render.document_indices", double(indices), "count", "indices of that document at zoom 1"});

  // Drawing: the live stroke grows by one segment a frame while the document stays as it is.
  FrameBuilder fb;
  fb.build(drawingOf(doc, 1), nullptr, Overlay{}, view);
  std::mt19937 rng(7);
  Stroke full = syntheticStroke(rng, {500, 500}, 60);
  Stroke live;
  std::size_t segment = 0, drawCalls = 0;
  Overlay overlay;
  auto frames = bench::timeRuns([&] {
    segment = segment % full.path.segmentCount() + 1;
    std::size_t n = 3 * segment + 1;
    live.path.points.assign(full.path.points.begin(), full.path.points.begin() + std::ptrdiff_t(n));
    live.path.widths.assign(full.path.widths.begin(), full.path.widths.begin() + std::ptrdiff_t(n));
    live.path.alphas.assign(full.path.alphas.begin(), full.path.alphas.begin() + std::ptrdiff_t(n));
    drawCalls = fb.build(drawingOf(doc, 1), &live, overlay, view).commands.size();
  }, 300, 200);
  out.push_back({"render.live_frame_10k", bench::mean(frames), "us", "frame build while drawing (live stroke of 1-60 cubics) in a 10,000-stroke document, mean"});
  out.push_back({"render.live_frame_10k_max", bench::maxOf(frames), "us", "worst frame of the same"});
  std::vector<double> sorted = frames;
  std::sort(sorted.begin(), sorted.end());
  out.push_back({"render.live_frame_10k_p99", sorted[sorted.size() * 99 / 100], "us", "99th percentile frame of the same (the worst is usually a one-off: the first frames, a page fault or the OS)"});
  out.push_back({"render.draw_calls", double(drawCalls), "count", "draw calls per frame (document + live)"});

  // Committing a stroke: the whole document is re-keyed, only the new stroke tessellated.
  std::uint64_t revision = 2;
  Document grown = doc;
  grown.strokes.push_back(full);
  auto timeBuild = [&](const Document& d) {
    double t0 = bench::nowMicros();
    fb.build(drawingOf(d, revision++), nullptr, overlay, view);
    return bench::nowMicros() - t0;
  };
  std::vector<double> rekey, append, remove, change, erase;
  for (int k = 0; k < 30; ++k) {
    rekey.push_back(timeBuild(doc));
    append.push_back(timeBuild(grown));
    remove.push_back(timeBuild(doc));
  }
  out.push_back({"render.rekey_10k", bench::median(rekey) / 1000.0, "ms", "document rebuild after a revision change that changed no stroke (median)"});
  out.push_back({"render.commit_stroke_10k", bench::median(append) / 1000.0, "ms", "document rebuild after appending one stroke to 10,000 (pen-up; median)"});
  out.push_back({"render.remove_last_10k", bench::median(remove) / 1000.0, "ms", "document rebuild after removing the last stroke (undo of a pen-up; median)"});
  // An edit in the middle of the drawing order: one stroke recoloured, or deleted.
  Document recoloured = doc, erased = doc, moved = doc;
  recoloured.strokes[5000].style.color = {0.8f, 0.1f, 0.1f, 1};
  erased.strokes.erase(erased.strokes.begin() + 5000);
  for (Vec2& p : moved.strokes[5000].path.points) p += Vec2{3, 2};
  std::vector<double> move;
  for (int k = 0; k < 10; ++k) {
    change.push_back(timeBuild(recoloured));
    timeBuild(doc);
    erase.push_back(timeBuild(erased));
    timeBuild(doc);
    move.push_back(timeBuild(moved));
    timeBuild(doc);
  }
  out.push_back({"render.change_middle_10k", bench::median(change) / 1000.0, "ms", "document rebuild after recolouring stroke 5,000 of 10,000 (median)"});
  out.push_back({"render.move_middle_10k", bench::median(move) / 1000.0, "ms", "document rebuild after moving stroke 5,000 of 10,000 by (3, 2) px (median)"});
  out.push_back({"render.delete_middle_10k", bench::median(erase) / 1000.0, "ms", "document rebuild after deleting stroke 5,000 of 10,000 (median)"});

  // The same edits told how the strokes changed, as the studio's views tell it (DrawingChanges
  // from the history's journal): only the strokes named are read.
  DrawingChanges changes;
  std::uint64_t told = 1;
  changes.reset(told);
  FrameBuilder tb;
  auto toldView = [&](const Document& d) {
    DrawingView v = drawingOf(d, told);
    v.changes = &changes;
    return v;
  };
  tb.build(toldView(doc), nullptr, overlay, view);
  auto timeTold = [&](const Document& d, DrawingStep step) {
    changes.add(++told, std::span<const DrawingStep>(&step, 1));
    double t0 = bench::nowMicros();
    tb.build(toldView(d), nullptr, overlay, view);
    return bench::nowMicros() - t0;
  };
  std::vector<double> tAppend, tRemove, tChange, tErase, tUndoErase, tMove;
  for (int k = 0; k < 15; ++k) {
    tAppend.push_back(timeTold(grown, {{}, {10000}}));
    tRemove.push_back(timeTold(doc, {{10000}, {}}));
    tChange.push_back(timeTold(recoloured, replacedAt(5000, 1)));
    timeTold(doc, replacedAt(5000, 1));
    tErase.push_back(timeTold(erased, {{5000}, {}}));
    tUndoErase.push_back(timeTold(doc, {{}, {5000}}));
    tMove.push_back(timeTold(moved, replacedAt(5000, 1)));
    timeTold(doc, replacedAt(5000, 1));
  }
  const std::size_t toldCalls = tb.frame().commands.size();
  out.push_back({"render.told.commit_stroke_10k", bench::median(tAppend) / 1000.0, "ms", "document rebuild after appending one stroke to 10,000, told so (median)"});
  out.push_back({"render.told.remove_last_10k", bench::median(tRemove) / 1000.0, "ms", "removing the last stroke (undo of a pen-up), told so (median)"});
  out.push_back({"render.told.change_middle_10k", bench::median(tChange) / 1000.0, "ms", "recolouring stroke 5,000 of 10,000, told so (median)"});
  out.push_back({"render.told.move_middle_10k", bench::median(tMove) / 1000.0, "ms", "moving stroke 5,000 of 10,000 by (3, 2) px, told so (median)"});
  out.push_back({"render.told.delete_middle_10k", bench::median(tErase) / 1000.0, "ms", "deleting stroke 5,000 of 10,000, told so (median)"});
  out.push_back({"render.told.undo_delete_middle_10k", bench::median(tUndoErase) / 1000.0, "ms", "putting it back (undo of the delete), told so (median)"});
  out.push_back({"render.told.draw_calls", double(toldCalls), "count", "draw calls of the document after those 120 edits"});

  // Zooming in past the bucket re-tessellates everything once.
  View zoomed = view;
  zoomed.zoom = 4;
  FrameBuilder zb;
  zb.build(drawingOf(doc, 1), nullptr, overlay, view);
  double t0 = bench::nowMicros();
  const RenderFrame& z = zb.build(drawingOf(doc, 1), nullptr, overlay, zoomed);
  out.push_back({"render.rezoom_10k", (bench::nowMicros() - t0) / 1000.0, "ms", "re-tessellation of 10,000 strokes after zooming in 4x"});
  out.push_back({"render.document_vertices_zoom4", double(z.document.vertices.size()), "count", "vertices of the document at zoom 4"});
});

}  // namespace
