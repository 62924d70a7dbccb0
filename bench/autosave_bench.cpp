// The core's side of the autosave per committed edit, in a 10,000-stroke document: the records
// an edit changed and their texts (Studio::autosaveChanges), after a pen-up, an undo and a
// recolour; and every record at once, as after an Open. Issue 12's budget is the page's whole
// main-thread cost per commit < 2 ms (bench/autosave_browser_bench.mjs measures that).
#include <string>
#include <vector>

#include "bench/big_sketch.hpp"
#include "bench/harness.hpp"
#include "core/editor/editor.hpp"
#include "core/io/project_json.hpp"
#include "core/studio/studio.hpp"

namespace {

using namespace ink;

// A short pen stroke through the studio, in one batch, committed at its pen-up.
void penStroke(Studio& s, Vec2 from) {
  std::vector<double> rec;
  for (int k = 0; k <= 40; ++k) {
    const int phase = k == 0 ? pointer_record::Down : k == 40 ? pointer_record::Up : pointer_record::Move;
    rec.insert(rec.end(), {double(phase), 1.0, 0.0, from.x + 3.0 * k, from.y + 0.5 * k, 0.6, 0, 0, 4.0 * k});
  }
  (void)s.pointer(rec.data(), rec.size() / pointer_record::kSize);
}

void autosavePerCommit(std::vector<bench::Figure>& out) {
  Studio s;
  (void)s.resize(1600, 1000, 1);
  if (!s.openProject(saveProject(bench::bigSketch(bench::fittedShapes()))).ok()) return;
  std::vector<double> all = bench::timeRuns([&] { (void)s.autosaveChanges(0); }, 200, 3);
  std::uint64_t stamp = s.autosaveStamp();
  auto changes = [&](std::vector<double>& into) {
    const double t0 = bench::nowMicros();
    AutosaveChanges c = s.autosaveChanges(stamp);
    into.push_back(bench::nowMicros() - t0);
    stamp = c.stamp;
  };
  std::vector<double> ups, undos, recolours;
  for (int i = 0; i < 20; ++i) {
    penStroke(s, {100.0 + 10 * i, 300});
    changes(ups);
  }
  for (int i = 0; i < 10; ++i) {
    (void)s.undo();
    changes(undos);
  }
  // A tap on the last stroke drawn selects it alone.
  (void)s.setTool("select");
  const double tap[] = {double(pointer_record::Down), 0, 0, 250, 310, 0.5, 0, 0, 0,
                        double(pointer_record::Up), 0, 0, 250, 310, 0.5, 0, 0, 10};
  (void)s.pointer(tap, 2);
  for (int i = 0; i < 10; ++i) {
    (void)s.setSelectionColour(0.1 * i, 0, 0, 1);
    changes(recolours);
  }
  out.push_back({"autosave.changes.pen_up", bench::median(ups), "us",
                 "records a pen-up changed and their texts (the stroke, the last chunk of the drawing order, the head); median of 20"});
  out.push_back({"autosave.changes.undo", bench::median(undos), "us", "after an undo of a pen stroke; median of 10"});
  if (s.selectionCount() == 1)
    out.push_back({"autosave.changes.recolour", bench::median(recolours), "us",
                   "after one stroke recoloured: its record and the head; median of 10"});
  out.push_back({"autosave.changes.all", bench::median(all), "us", "every record of the 10,000-stroke sheet (after New or Open)"});
}

bench::Register r("autosave", autosavePerCommit);

}  // namespace
