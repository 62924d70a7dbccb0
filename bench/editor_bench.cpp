// Core work for one animation frame while drawing in a 10,000-stroke document: four pen
// samples into the editor, the live stroke refitted, and the render frame built (only the live
// stroke is re-tessellated). Budget: 1 ms in wasm.
#include <cmath>
#include <string>
#include <vector>

#include "bench/big_sketch.hpp"
#include "bench/harness.hpp"
#include "bench/told_view.hpp"
#include "core/editor/editor.hpp"
#include "core/render/frame_builder.hpp"
#include "native_tests/support/corpus.hpp"

namespace {

using namespace ink;


void frameWhileDrawing(std::vector<bench::Figure>& out) {
  Editor ed;
  ed.replaceDocument(bench::bigSketch(bench::fittedShapes()));
  FrameBuilder fb;
  // Views as the studio makes them: they say which strokes an edit changed.
  bench::ToldView told;
  fb.build(told.of(ed), nullptr, ed.overlay(), ed.view());

  // A 2,000-sample stroke drawn over the middle of the sheet, 4 samples per frame.
  std::vector<Sample> stroke = test::longStroke(2000, 11);
  std::vector<double> frameEdit, frameAll;
  std::vector<double> rec;
  for (std::size_t i = 0; i < stroke.size(); i += 4) {
    rec.clear();
    for (std::size_t k = i; k < std::min(stroke.size(), i + 4); ++k) {
      const Sample& s = stroke[k];
      int phase = k == 0 ? pointer_record::Down : pointer_record::Move;
      rec.insert(rec.end(), {double(phase), 1.0, 0.0, s.x + 2500, s.y + 2500, s.pressure, 0, 0, s.time});
    }
    double t0 = bench::nowMicros();
    ed.pointer(rec.data(), rec.size() / pointer_record::kSize);
    const Stroke* live = ed.liveStroke();
    double t1 = bench::nowMicros();
    fb.build(told.of(ed), live, ed.overlay(), ed.view());
    double t2 = bench::nowMicros();
    frameEdit.push_back(t1 - t0);
    frameAll.push_back(t2 - t0);
  }
  // The pen-up frame, timed on the first lift and then again after undoing the stroke and
  // drawing it once more (untimed), so one slow lift does not make the figure.
  const Sample& last = stroke.back();
  std::vector<double> upEdits, ups;
  for (int trial = 0; trial < 7; ++trial) {
    if (trial > 0) {
      ed.undo();
      fb.build(told.of(ed), nullptr, ed.overlay(), ed.view());
      for (std::size_t i = 0; i < stroke.size(); i += 4) {
        rec.clear();
        for (std::size_t k = i; k < std::min(stroke.size(), i + 4); ++k) {
          const Sample& s = stroke[k];
          int phase = k == 0 ? pointer_record::Down : pointer_record::Move;
          rec.insert(rec.end(), {double(phase), 1.0, 0.0, s.x + 2500, s.y + 2500, s.pressure, 0, 0, s.time});
        }
        ed.pointer(rec.data(), rec.size() / pointer_record::kSize);
      }
      fb.build(told.of(ed), ed.liveStroke(), ed.overlay(), ed.view());
    }
    rec = {double(pointer_record::Up), 1.0, 0.0, last.x + 2500, last.y + 2500, 0.5, 0, 0, last.time + 4};
    double t0 = bench::nowMicros();
    ed.pointer(rec.data(), 1);
    upEdits.push_back(bench::nowMicros() - t0);
    fb.build(told.of(ed), nullptr, ed.overlay(), ed.view());
    ups.push_back(bench::nowMicros() - t0);
  }
  double upEdit = bench::median(upEdits), up = bench::median(ups);

  out.push_back({"editor.frame.mean", bench::mean(frameAll), "us",
                 "4 pen samples in, live stroke refitted, render frame built; 10,000-stroke document"});
  out.push_back({"editor.frame.max", bench::maxOf(frameAll), "us", "worst frame of the same stroke"});
  out.push_back({"editor.frame.edit_only.mean", bench::mean(frameEdit), "us",
                 "the editor's share: pointer batch + live stroke"});
  out.push_back({"editor.pen_up", up, "us",
                 "pen-up frame: finish, oversketch search over 10,000 strokes, commit, render (median of 7 lifts)"});
  out.push_back({"editor.pen_up.edit_only", upEdit, "us", "the editor's share of the pen-up frame (median)"});
  out.push_back({"editor.pen_up.edit_only.max", bench::maxOf(upEdits), "us", "the editor's share, slowest of the 7 lifts"});
}

std::vector<double> recordsAt(int phase, Vec2 p, double time) {
  return {double(phase), 0.0, 0.0, p.x, p.y, 0.5, 0, 0, time};
}

// The eraser dragged across the sheet, one pointer event per frame, and select-tool taps:
// their cost per event should follow the strokes near the pointer, not the document's size.
void hitTests(std::vector<bench::Figure>& out) {
  Editor ed;
  ed.replaceDocument(bench::bigSketch(bench::fittedShapes()));
  ed.setEraser(EraserMode::Partial, 10);
  ed.setTool(Tool::Eraser);
  std::vector<double> moves;
  std::vector<double> rec = recordsAt(pointer_record::Down, {2500, 2500}, 0);
  ed.pointer(rec.data(), 1);
  for (int k = 1; k <= 200; ++k) {
    rec = recordsAt(pointer_record::Move, {2500 + 3.0 * k, 2500 + 1.0 * k}, 8.0 * k);
    double t0 = bench::nowMicros();
    ed.pointer(rec.data(), 1);
    moves.push_back(bench::nowMicros() - t0);
  }
  rec = recordsAt(pointer_record::Up, {3100, 2700}, 1700);
  ed.pointer(rec.data(), 1);
  std::size_t afterErase = ed.document().strokes.size();

  ed.setTool(Tool::Select);
  std::vector<double> taps;
  for (int k = 0; k < 20; ++k) {
    Vec2 p{1000.0 + 211.0 * k, 4000.0 - 97.0 * k};
    double t0 = bench::nowMicros();
    rec = recordsAt(pointer_record::Down, p, 0);
    ed.pointer(rec.data(), 1);
    rec = recordsAt(pointer_record::Up, p, 50);
    ed.pointer(rec.data(), 1);
    taps.push_back(bench::nowMicros() - t0);
  }
  ed.select({ed.document().strokes[ed.document().strokes.size() / 2].id});
  std::vector<double> overlays;
  for (int k = 0; k < 20; ++k) {
    double t0 = bench::nowMicros();
    ed.overlay();
    overlays.push_back(bench::nowMicros() - t0);
  }
  out.push_back({"editor.eraser.move.mean", bench::mean(moves), "us",
                 "partial eraser, one pointer event cutting the strokes it crosses; 10,000-stroke document (" +
                     std::to_string(afterErase) + " strokes after the sweep)"});
  out.push_back({"editor.eraser.move.max", bench::maxOf(moves), "us", "worst event of the same sweep"});
  out.push_back({"editor.tap.median", bench::median(taps), "us", "select-tool tap (down + up) in the same document"});
  out.push_back({"editor.overlay.selected.median", bench::median(overlays), "us",
                 "overlay with one stroke selected (selection frame) in the same document"});
}

bench::Register r("editor", frameWhileDrawing);
bench::Register rHits("editor.hits", hitTests);

}  // namespace
