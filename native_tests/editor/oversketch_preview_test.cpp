// The highlight while drawing (oversketch_highlight.hpp) and pen-up doing what it said.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "core/editor/editor.hpp"
#include "core/editor/oversketch_highlight.hpp"
#include "native_tests/editor/oversketch_script.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

bool highlighted(const Editor& ed) {
  for (const OverlayLine& l : ed.overlay().lines)
    if (l.color == kOversketchHighlight) return true;
  return false;
}

// Draws `s` up to its last sample, notes the preview, lifts the pen; then checks that pen-up did
// what the preview said (replaced or extended that stroke, or added a new one).
OversketchPreview drawAndCheck(Editor& ed, const std::vector<Sample>& s, int flags = 0) {
  std::size_t before = ed.document().strokes.size();
  drawScene(ed, s, flags, false);
  OversketchPreview p = ed.oversketchPreview();
  EXPECT_EQ(highlighted(ed), !p.kind.empty());
  liftScene(ed, s.back());
  EXPECT_FALSE(highlighted(ed));  // gone with the pen
  if (p.kind.empty()) {
    EXPECT_EQ(ed.document().strokes.size(), before + 1);
    EXPECT_EQ(ed.undoLabel(), "Draw");
  } else {
    EXPECT_EQ(ed.document().strokes.size(), before);
    EXPECT_EQ(ed.undoLabel(), "Oversketch");
    bool found = false;
    for (const Stroke& x : ed.document().strokes) found |= x.id == p.strokeId;
    EXPECT_TRUE(found) << p.strokeId;
  }
  return p;
}

}  // namespace

TEST(OversketchPreview, the_stroke_to_be_corrected_is_highlighted_while_drawing) {
  Editor ed;
  drawScene(ed, handLine({100, 200}, {400, 200}));
  const std::string id = ed.document().strokes.at(0).id;
  std::vector<Sample> fix = handLine({180, 202}, {320, 202});
  // Too short to be a correction at first: nothing highlighted yet.
  drawScene(ed, std::vector<Sample>(fix.begin(), fix.begin() + 5), 0, false);
  EXPECT_EQ(ed.oversketchPreview().kind, "");
  EXPECT_FALSE(highlighted(ed));
  liftScene(ed, fix[4]);
  ASSERT_TRUE(ed.undo());
  OversketchPreview p = drawAndCheck(ed, fix);
  EXPECT_EQ(p.kind, "replace");
  EXPECT_EQ(p.strokeId, id);
  EXPECT_EQ(drawAndCheck(ed, handLine({400, 200}, {470, 220})).kind, "extend");
  EXPECT_EQ(drawAndCheck(ed, handLine({180, 230}, {320, 230})).kind, "");
}

TEST(OversketchPreview, alt_and_the_toggle_show_no_highlight) {
  Editor ed;
  drawScene(ed, handLine({100, 200}, {400, 200}));
  EXPECT_EQ(drawAndCheck(ed, handLine({180, 201}, {320, 201}), pointer_record::kFlagPlainStroke).kind, "");
  ed.brush().oversketch = false;
  EXPECT_EQ(drawAndCheck(ed, handLine({180, 201}, {320, 201})).kind, "");
}

TEST(OversketchPreview, pen_up_does_what_the_highlight_said_for_many_strokes) {
  Editor ed;
  drawScene(ed, arcSamples({200, 200}, 20, 0, 362));  // an eye
  drawScene(ed, handLine({100, 400}, {500, 400}, 8));
  int replaced = 0, extended = 0, drawn = 0;
  for (int i = 0; i < 40; ++i) {
    double y = 400 + (i % 7) - 3.0, x0 = 100 + 9.0 * i, len = 20 + 7.0 * (i % 9);
    std::vector<Sample> s = i % 3 == 0   ? handLine({x0, y}, {x0 + len, y + (i % 5) - 2.0}, 1)
                            : i % 3 == 1 ? arcSamples({200, 200 + (i % 4)}, 20 - (i % 6), 10.0 * i, 10.0 * i + len * 2)
                                         : handLine({500, 400 + (i % 5)}, {520 + i, 400 + 3.0 * (i % 4)});
    std::string kind = drawAndCheck(ed, s).kind;
    SCOPED_TRACE(i);
    if (::testing::Test::HasFailure()) { ADD_FAILURE() << "stroke " << i; return; }
    replaced += kind == "replace", extended += kind == "extend", drawn += kind.empty();
    ASSERT_TRUE(ed.undo());
  }
  // The mix exercises every outcome.
  EXPECT_GT(replaced, 0);
  EXPECT_GT(extended, 0);
  EXPECT_GT(drawn, 0);
}

TEST(OversketchPreview, deciding_at_every_batch_costs_a_bounded_time_on_a_full_page) {
  // 400 strokes over the page and one long line of 2,000 samples; a 1,200-sample correction
  // drawn along that line, 4 samples a batch as a 240 Hz pen at 60 frames a second sends them.
  Editor ed;
  for (int i = 0; i < 400; ++i) {
    double x = 40.0 * (i % 20), y = 40.0 * (i / 20);
    drawScene(ed, handLine({x, y}, {x + 30, y + 25}, 2));
  }
  std::vector<Sample> longLine;
  for (int i = 0; i <= 2000; ++i) {
    Sample s;
    s.x = 10 + 0.4 * i, s.y = 300 + 20 * std::sin(i / 150.0), s.pressure = 0.5f, s.time = 4.0 * i;
    longLine.push_back(s);
  }
  drawScene(ed, longLine);
  std::vector<Sample> fix(longLine.begin() + 400, longLine.end() - 400);
  for (Sample& s : fix) s.y += 2;
  std::vector<Record> r = strokeRecords(fix);
  for (Record& x : r) x.phase = x.phase == pointer_record::Up ? pointer_record::Move : x.phase;
  // The time of a batch with the decision, less the same batch drawn plain (the fitter's part).
  auto timed = [&](bool oversketch) {
    ed.brush().oversketch = oversketch;
    double total = 0;
    int batches = 0;
    for (std::size_t i = 0; i < r.size(); i += 4) {
      std::vector<Record> batch(r.begin() + i, r.begin() + std::min(r.size(), i + 4));
      auto t0 = std::chrono::steady_clock::now();
      send(ed, batch, 4);
      total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ++batches;
    }
    return total / batches;
  };
  double plain = timed(false);
  liftScene(ed, fix.back());
  ASSERT_TRUE(ed.undo());
  double deciding = timed(true);
  EXPECT_EQ(ed.oversketchPreview().kind, "replace");
  liftScene(ed, fix.back());
  EXPECT_EQ(ed.undoLabel(), "Oversketch");
  std::printf("[ figures ] oversketch decision while drawing 1,200 samples along a 2,000-sample line among 401 strokes: "
              "%.3f ms a batch of 4 samples (%.3f ms of it the fitter's)\n", deciding, plain);
  EXPECT_LT(deciding - plain, 0.5);
}

}  // namespace ink
