// The studio as the page drives it, in a 10,000-stroke document: a frame while drawing on the
// sketch layer (pointer batch, frame built, the panels' revision asked), the pen-up frame, and
// the panels' snapshot with a model selected (issue 11: snapshot and panel refresh < 0.2 ms per
// frame in wasm; the page's side is measured in the browser). Compare with editor.* (the same
// work without the studio).
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "bench/big_sketch.hpp"
#include "bench/harness.hpp"
#include "core/io/project_json.hpp"
#include "core/model/model.hpp"
#include "core/studio/studio.hpp"
#include "native_tests/support/corpus.hpp"

namespace {

using namespace ink;

// 10,000 strokes of 200 samples each on the sketch layer (a few fitted shapes copied across a
// large sheet), and a model of 200 curves in 4 extremes.
std::string bigProject() {
  const std::vector<Stroke> shapes = bench::fittedShapes();
  Document doc = bench::bigSketch(shapes);
  Model m = makeModel(doc.newId('m'), "figure");
  std::vector<Stroke> curves;
  for (int i = 0; i < 200; ++i) {
    Stroke c = shapes[i % shapes.size()];
    for (Vec2& p : c.path.points) p += Vec2{double(i % 20) * 30.0, double(i / 20) * 30.0};
    c.id = doc.newStrokeId();
    curves.push_back(std::move(c));
  }
  for (int k = 0; k < 4; ++k) {
    Extreme e;
    e.id = doc.newId('e');
    e.coords = {90.0 * k, 0.0};
    e.curves = curves;
    for (Stroke& c : e.curves)
      for (Vec2& p : c.path.points) p.x += 10.0 * k;
    m.extremes.push_back(std::move(e));
  }
  doc.models.push_back(std::move(m));
  return saveProject(doc);
}

std::vector<double> penRecords(const std::vector<Sample>& stroke, std::size_t from, std::size_t n, Vec2 at) {
  std::vector<double> rec;
  for (std::size_t k = from; k < std::min(stroke.size(), from + n); ++k) {
    const Sample& s = stroke[k];
    const int phase = k == 0 ? pointer_record::Down : pointer_record::Move;
    rec.insert(rec.end(), {double(phase), 1.0, 0.0, s.x + at.x, s.y + at.y, s.pressure, 0, 0, s.time});
  }
  return rec;
}

/// One page frame: the pointer batch, the frame's render data, the panels' revision.
void pageFrame(Studio& s, const std::vector<double>& rec) {
  if (!rec.empty()) (void)s.pointer(rec.data(), rec.size() / pointer_record::kSize);
  s.frame();
  s.snapshotRevision();
}

void studioDrawing(std::vector<bench::Figure>& out) {
  Studio s;
  (void)s.resize(1600, 1000, 1);
  if (!s.openProject(bigProject()).ok()) return;
  // Warm: the first frame and snapshot (in wasm the heap grows once here, copying it all).
  pageFrame(s, {});
  const std::vector<Sample> stroke = test::longStroke(2000, 11);
  std::vector<double> frames, pointers, builds;
  for (std::size_t i = 0; i < stroke.size(); i += 4) {
    const std::vector<double> rec = penRecords(stroke, i, 4, {300, 300});
    const double t0 = bench::nowMicros();
    (void)s.pointer(rec.data(), rec.size() / pointer_record::kSize);
    const double t1 = bench::nowMicros();
    s.frame();
    const double t2 = bench::nowMicros();
    s.snapshotRevision();
    frames.push_back(bench::nowMicros() - t0);
    pointers.push_back(t1 - t0);
    builds.push_back(t2 - t1);
  }
  out.push_back({"studio.frame.pointer", bench::mean(pointers), "us", "of which the pointer batch"});
  out.push_back({"studio.frame.build", bench::mean(builds), "us", "of which the frame"});
  const Sample& last = stroke.back();
  std::vector<double> ups;
  for (int trial = 0; trial < 7; ++trial) {
    if (trial > 0) {
      (void)s.undo();
      pageFrame(s, {});
      for (std::size_t i = 0; i < stroke.size(); i += 4) pageFrame(s, penRecords(stroke, i, 4, {300, 300}));
    }
    const std::vector<double> rec = {double(pointer_record::Up), 1.0, 0.0, last.x + 300, last.y + 300, 0.5, 0, 0,
                                     last.time + 4};
    const double t0 = bench::nowMicros();
    pageFrame(s, rec);
    ups.push_back(bench::nowMicros() - t0);
  }
  out.push_back({"studio.frame.mean", bench::mean(frames), "us",
                 "page frame while drawing: 4 pen samples, frame built, panels' revision; 10,000-stroke sketch"});
  out.push_back({"studio.frame.median", bench::median(frames), "us", "median frame of the same stroke"});
  out.push_back({"studio.frame.max", bench::maxOf(frames), "us", "worst frame of the same stroke"});
  out.push_back({"studio.pen_up", bench::median(ups), "us",
                 "pen-up page frame: commit, render, the panels' snapshot brought up to date (median of 7)"});
}

void studioSnapshot(std::vector<bench::Figure>& out) {
  Studio s;
  (void)s.resize(1600, 1000, 1);
  if (!s.openProject(bigProject()).ok()) return;
  if (!s.selectModel(s.document().models.at(0).id).ok()) return;
  s.frame();
  s.snapshot();
  // Nothing changed since the last frame: the page asks for the revision only.
  std::vector<double> idle = bench::timeRuns([&] { s.snapshotRevision(); }, 100, 1000);
  // Drawing in the extreme edited: every pointer batch touches the tools' part.
  const std::vector<Sample> stroke = test::longStroke(400, 5);
  std::vector<double> drawing;
  for (std::size_t i = 0; i + 4 < stroke.size(); i += 4) {
    const std::vector<double> rec = penRecords(stroke, i, 4, {200, 200});
    (void)s.pointer(rec.data(), rec.size() / pointer_record::kSize);
    s.frame();
    const double t0 = bench::nowMicros();
    s.snapshot();
    drawing.push_back(bench::nowMicros() - t0);
  }
  // A slider moved: the selection and tools parts change, the document's does not.
  std::vector<double> slider;
  for (int k = 1; k <= 50; ++k) {
    (void)s.setChannel("yaw", 1.0 * k);
    s.frame();
    const double t0 = bench::nowMicros();
    s.snapshot();
    slider.push_back(bench::nowMicros() - t0);
  }
  // An edit: the document part is built again (models with their extremes, scene, timeline).
  std::vector<double> edits;
  for (int k = 0; k < 20; ++k) {
    (void)s.setKey("camera", "zoom", k, 1.0 + 0.01 * k, "linear", 0, 0, 0);
    const double t0 = bench::nowMicros();
    s.snapshot();
    edits.push_back(bench::nowMicros() - t0);
  }
  // Playback: an instance of the model turning, a frame stepped in the camera view each time
  // (the playhead and frame parts change: the frame part reads every property at the frame).
  std::vector<double> playback;
  if (Result<std::string> inst = s.addInstance(s.document().models.at(0).id)) {
    (void)s.setKey(inst.value(), "yaw", 0, 0, "linear", 0, 0, 0);
    (void)s.setKey(inst.value(), "yaw", 47, 90, "linear", 0, 0, 0);
    s.setCameraView(true);
    for (int k = 0; k < 96; ++k) {
      s.goToFrame(k % 48);
      s.frame();
      const double t0 = bench::nowMicros();
      s.snapshot();
      playback.push_back(bench::nowMicros() - t0);
    }
  }
  out.push_back({"studio.snapshot.idle", bench::median(idle), "us",
                 "the panels' revision when nothing changed; model of 200 curves selected, 10,000-stroke sketch"});
  out.push_back({"studio.snapshot.drawing", bench::median(drawing), "us",
                 "the snapshot after a pointer batch drawing in the extreme (tools part rebuilt, equal: kept)"});
  out.push_back({"studio.snapshot.slider", bench::median(slider), "us",
                 "the snapshot after a slider move (selection and tools parts)"});
  out.push_back({"studio.snapshot.edit", bench::median(edits), "us",
                 "the snapshot after an edit (the document part built again: 1 model, 4 extremes, 200 curves)"});
  if (!playback.empty())
    out.push_back({"studio.snapshot.playback", bench::median(playback), "us",
                   "the snapshot after a frame stepped in the camera view (playhead and frame parts)"});
}

// One stroke in the middle of the 10,000-stroke sketch edited as the animator does it: tapped
// with the select tool, then deleted (and the delete undone), recoloured, moved by the numeric
// transform, or dragged. Each figure is the studio's whole work for it: the command (or pointer
// batch), the frame's render data and the panels' revision (issue 19: <= 1 ms in wasm).
void studioEdits(std::vector<bench::Figure>& out) {
  Studio s;
  (void)s.resize(1600, 1000, 1);
  if (!s.openProject(bigProject()).ok()) return;
  (void)s.setView(0, 0, 1, 0);
  (void)s.setTool("select");
  pageFrame(s, {});
  // The middle stroke's first point, where the view shows it (zoom 1, no pan: CSS px = scene px).
  const Vec2 at = s.document().strokes[5000].path.points.front();
  auto tapAt = [&](Vec2 p) {
    pageFrame(s, {double(pointer_record::Down), 0, 0, p.x, p.y, 0.5, 0, 0, 0});
    pageFrame(s, {double(pointer_record::Up), 0, 0, p.x, p.y, 0.5, 0, 0, 40});
  };
  tapAt(at);
  if (s.selectionCount() != 1) return;
  const std::string id = s.selectedIds().front();
  const std::size_t index = s.document().indexOf(id).value_or(0);
  auto timed = [&](const std::function<void()>& edit) {
    const double t0 = bench::nowMicros();
    edit();
    s.frame();
    s.snapshotRevision();
    return bench::nowMicros() - t0;
  };
  std::vector<double> deletes, undoes, recolours, moves;
  for (int k = 0; k < 15; ++k) {
    deletes.push_back(timed([&] { (void)s.deleteSelection(); }));
    undoes.push_back(timed([&] { (void)s.undo(); }));
    tapAt(at);
    recolours.push_back(timed([&] { (void)s.setSelectionColour(0.1 * (k % 9), 0.2, 0.6, 1); }));
    moves.push_back(timed([&] { (void)s.transformSelection(k % 2 ? -3 : 3, 2, 0, 1, 1); }));
  }
  // A drag of the selected stroke: one pointer event per frame, then the pen-up recording it.
  std::vector<double> drags, drops;
  Vec2 p = s.document().strokes[*s.document().indexOf(id)].path.points.front();
  for (int trial = 0; trial < 5; ++trial) {
    pageFrame(s, {double(pointer_record::Down), 0, 0, p.x, p.y, 0.5, 0, 0, 0});
    for (int k = 1; k <= 30; ++k) {
      const std::vector<double> rec = {double(pointer_record::Move), 0, 0, p.x + k, p.y + 0.5 * k, 0.5, 0, 0, 8.0 * k};
      drags.push_back(timed([&] { (void)s.pointer(rec.data(), 1); }));
    }
    p += Vec2{30, 15};
    const std::vector<double> up = {double(pointer_record::Up), 0, 0, p.x, p.y, 0.5, 0, 0, 250};
    drops.push_back(timed([&] { (void)s.pointer(up.data(), 1); }));
  }
  const std::string where = " (stroke " + std::to_string(index) + " of 10,000; command, frame, panels' revision; median)";
  out.push_back({"studio.edit.delete", bench::median(deletes), "us", "delete the selected stroke" + where});
  out.push_back({"studio.edit.undo_delete", bench::median(undoes), "us", "undo of that delete" + where});
  out.push_back({"studio.edit.recolour", bench::median(recolours), "us", "recolour the selected stroke" + where});
  out.push_back({"studio.edit.move", bench::median(moves), "us", "move it by the numeric transform" + where});
  out.push_back({"studio.edit.drag_frame", bench::median(drags), "us", "a frame of dragging it with the select tool" + where});
  out.push_back({"studio.edit.drag_up", bench::median(drops), "us", "the pen-up ending that drag (recorded as one edit)" + where});
}

bench::Register r("studio", studioDrawing);
bench::Register rEdits("studio.edits", studioEdits);
bench::Register rSnapshot("studio.snapshot", studioSnapshot);

}  // namespace
