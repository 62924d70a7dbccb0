#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;
using namespace pointer_record;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool finite(const Stroke& s) {
  for (Vec2 p : s.path.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  for (float w : s.path.widths)
    if (!std::isfinite(w)) return false;
  for (const Sample& x : s.samples)
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.pressure) ||
        !std::isfinite(x.time))
      return false;
  return true;
}
}  // namespace

TEST(EditorRobustness, nan_and_infinity_in_records_never_reach_the_document) {
  Editor ed;
  send(ed, {{Down, Device::Pen, 0, 10, 10, 0.5, 0, 0, 0},
            {Move, Device::Pen, 0, kNaN, 10, 0.5, 0, 0, 4},
            {Move, Device::Pen, 0, 20, kInf, 0.5, 0, 0, 8},
            {Move, Device::Pen, 0, 30, 12, kNaN, kNaN, 0, kNaN},
            {Move, Device::Pen, 0, 40, 14, 7.0, 0, kInf, 16},
            {Move, Device::Pen, 0, 50, 16, -3.0, 0, 0, 20},
            {Up, Device::Pen, 0, 60, 18, 0.5, 0, 0, 24}});
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  const Stroke& s = ed.document().strokes[0];
  EXPECT_TRUE(finite(s));
  EXPECT_EQ(s.samples.size(), 5u);  // the two samples without a position are dropped
  for (const Sample& x : s.samples) {
    EXPECT_GE(x.pressure, 0.0f);
    EXPECT_LE(x.pressure, 1.0f);
  }
}

TEST(EditorRobustness, a_stroke_of_one_point_is_a_dot) {
  Editor ed;
  send(ed, {{Down, Device::Pen, 0, 10, 10, 0.5, 0, 0, 0},
            {Move, Device::Pen, 0, 10, 10, 0.5, 0, 0, 4},
            {Up, Device::Pen, 0, 10, 10, 0.5, 0, 0, 8}});
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_EQ(ed.document().strokes[0].path.points.size(), 1u);
}

TEST(EditorRobustness, an_up_without_a_down_is_ignored) {
  Editor ed;
  send(ed, {{Move, Device::Pen, 0, 10, 10, 0.5, 0, 0, 0}, {Up, Device::Pen, 0, 20, 10, 0.5, 0, 0, 4}});
  EXPECT_TRUE(ed.document().strokes.empty());
  EXPECT_FALSE(ed.canUndo());
}

TEST(EditorRobustness, a_second_down_while_drawing_ends_the_first_stroke) {
  Editor ed;
  std::vector<Record> first = strokeRecords(line({0, 0}, {100, 0}));
  first.pop_back();
  std::vector<Record> second = strokeRecords(line({0, 300}, {100, 300}));
  first.insert(first.end(), second.begin(), second.end());
  send(ed, first);
  ASSERT_EQ(ed.document().strokes.size(), 2u);
  EXPECT_NEAR(ed.document().strokes[0].path.points.front().y, 0.0, 1e-9);
  EXPECT_NEAR(ed.document().strokes[1].path.points.front().y, 300.0, 1e-9);
}

TEST(EditorRobustness, cancel_discards_the_live_stroke) {
  Editor ed;
  std::vector<Record> r = strokeRecords(line({0, 0}, {100, 0}));
  r.back().phase = Cancel;
  send(ed, r);
  EXPECT_TRUE(ed.document().strokes.empty());
  EXPECT_EQ(ed.liveStroke(), nullptr);
  EXPECT_FALSE(ed.canUndo());
}

TEST(EditorRobustness, absurd_coordinates_drop_the_stroke_without_an_edit) {
  Editor ed;
  send(ed, {{Down, Device::Pen, 0, 10, 10, 0.5, 0, 0, 0},
            {Move, Device::Pen, 0, 1e12, 10, 0.5, 0, 0, 4},
            {Move, Device::Pen, 0, 30, 10, 0.5, 0, 0, 8},
            {Up, Device::Pen, 0, 40, 10, 0.5, 0, 0, 12}});
  EXPECT_TRUE(ed.document().strokes.empty());
  EXPECT_FALSE(ed.canUndo());
  auto rev = ed.documentRevision();
  send(ed, {{Down, Device::Pen, 0, 1e12, -1e12, 0.5, 0, 0, 0}, {Up, Device::Pen, 0, 1e12, 1, 0.5, 0, 0, 4}});
  EXPECT_TRUE(ed.document().strokes.empty());
  EXPECT_EQ(ed.documentRevision(), rev);
}

TEST(EditorRobustness, garbage_phases_and_devices_are_ignored) {
  Editor ed;
  std::vector<double> rec = {kNaN, 99, kNaN, 1, 2, 0.5, 0, 0, 0, 17, -4, 3, 1, 2, 0.5, 0, 0, 0};
  ed.pointer(rec.data(), 2);
  EXPECT_TRUE(ed.document().strokes.empty());
}

}  // namespace ink
