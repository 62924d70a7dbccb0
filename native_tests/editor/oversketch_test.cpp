#include <gtest/gtest.h>

#include <cmath>

#include "core/editor/editor.hpp"
#include "core/editor/stroke_geometry.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

// A gentle wave from x = 0 to 400 around y = 200: the stroke to be corrected.
namespace {
double wave(double x) { return 200.0 + 15.0 * std::sin(x / 40.0); }

std::vector<Sample> waveSamples(double x0, double x1, double dy = 0) {
  std::vector<Sample> out;
  double step = x1 > x0 ? 2.0 : -2.0;
  int n = int(std::abs(x1 - x0) / 2.0);
  for (int i = 0; i <= n; ++i) {
    double x = x0 + step * i;
    Sample s;
    s.x = x, s.y = wave(x) + dy;
    s.pressure = 0.5f;
    s.time = 4.0 * i;
    out.push_back(s);
  }
  return out;
}

double distanceTo(const Stroke& s, Vec2 q) { return nearestOnPath(s.path, q).distance; }

// Not named Oversketch: ink::Oversketch is the editor's result type, and a fixture of that name
// would share its destructor's symbol (the linker kept the fixture's: a crash in wasm at -Os).
class Oversketching : public ::testing::Test {
 protected:
  void SetUp() override {
    draw(ed, waveSamples(0, 400));
    ASSERT_EQ(ed.document().strokes.size(), 1u);
    original = ed.document().strokes[0];
  }
  void expectMiddleReplaced() {
    ASSERT_EQ(ed.document().strokes.size(), 1u);
    const Stroke& s = ed.document().strokes[0];
    EXPECT_EQ(s.id, original.id);
    EXPECT_EQ(s.style, original.style);
    // The replaced middle follows the new line (3 px below the old one, on its ink)...
    for (double x : {170.0, 200.0, 230.0}) {
      EXPECT_LT(distanceTo(s, {x, wave(x) + 3}), 1.2) << "x = " << x;
      EXPECT_GT(distanceTo(s, {x, wave(x)}), 1.8) << "x = " << x;
    }
    // ...and the untouched ends are where they were, within the fitting tolerance.
    for (double x : {10.0, 60.0, 100.0, 300.0, 340.0, 390.0})
      EXPECT_LT(distanceTo(s, {x, wave(x)}), 1.0 + 1e-6) << "x = " << x;
    EXPECT_NEAR(s.path.points.front().x, 0.0, 1e-9);
    EXPECT_NEAR(s.path.points.back().x, 400.0, 1e-9);
  }
  Editor ed;
  Stroke original;
};

}  // namespace

TEST_F(Oversketching, a_stroke_drawn_along_the_middle_replaces_that_part) {
  draw(ed, waveSamples(140, 260, 3));
  expectMiddleReplaced();
  EXPECT_EQ(ed.undoLabel(), "Oversketch");
}

TEST_F(Oversketching, drawing_against_the_strokes_direction_replaces_it_too) {
  draw(ed, waveSamples(260, 140, 3));
  expectMiddleReplaced();
  // Samples are in the old stroke's direction throughout.
  const auto& samples = ed.document().strokes[0].samples;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_GE(samples[i].x, samples[i - 1].x - 3.0);
    EXPECT_GE(samples[i].time, samples[i - 1].time);
  }
}

TEST_F(Oversketching, the_splice_blends_without_a_step) {
  draw(ed, waveSamples(140, 260, 3));
  const auto& samples = ed.document().strokes[0].samples;
  for (std::size_t i = 1; i < samples.size(); ++i)
    EXPECT_LT(std::abs(samples[i].y - samples[i - 1].y), 2.5) << "at sample " << i;
}

TEST_F(Oversketching, is_one_undoable_edit) {
  Document before = ed.document();
  draw(ed, waveSamples(140, 260, 3));
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  ASSERT_TRUE(ed.redo());
  EXPECT_EQ(ed.document().strokes.size(), 1u);
}

TEST_F(Oversketching, starting_at_the_end_and_going_on_extends_the_stroke) {
  std::vector<Sample> more = line({400, wave(400)}, {500, wave(400) + 20});
  draw(ed, more);
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  const Stroke& s = ed.document().strokes[0];
  EXPECT_EQ(s.id, original.id);
  EXPECT_NEAR(glm::distance(s.path.points.back(), Vec2(500, wave(400) + 20)), 0.0, 1.0);
  EXPECT_LT(distanceTo(s, {100, wave(100)}), 1.0 + 1e-6);
  EXPECT_GT(s.samples.size(), original.samples.size());
}

TEST_F(Oversketching, starting_at_the_start_and_going_outwards_prepends) {
  draw(ed, line({0, wave(0)}, {-100, 230}));
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  const Stroke& s = ed.document().strokes[0];
  EXPECT_NEAR(glm::distance(s.path.points.front(), Vec2(-100, 230)), 0.0, 1.0);
  EXPECT_NEAR(s.path.points.back().x, 400.0, 1e-9);
}

TEST_F(Oversketching, a_stroke_crossing_the_line_is_a_new_stroke) {
  draw(ed, line({200, 100}, {200, 300}));
  EXPECT_EQ(ed.document().strokes.size(), 2u);
  EXPECT_EQ(ed.document().strokes[0], original);
}

TEST_F(Oversketching, a_parallel_line_far_away_is_a_new_stroke) {
  draw(ed, waveSamples(140, 260, 40));
  EXPECT_EQ(ed.document().strokes.size(), 2u);
}

TEST_F(Oversketching, a_small_loop_on_the_line_is_a_new_stroke) {
  std::vector<Sample> loop;
  for (int i = 0; i <= 40; ++i) {
    double a = 2 * 3.14159265 * i / 40;
    Sample s;
    s.x = 200 + 5 * std::sin(a), s.y = wave(200) - 5 + 5 * std::cos(a);
    s.time = 4.0 * i;
    loop.push_back(s);
  }
  draw(ed, loop);
  EXPECT_EQ(ed.document().strokes.size(), 2u);
}

}  // namespace ink
