#include <gtest/gtest.h>

#include <cmath>

#include "core/brush/dab.hpp"
#include "dab_fixtures.hpp"

namespace ink {
namespace {

using test::dabsOf;
using test::straightBrushStroke;

TEST(DabPlacement, a_straight_line_gets_length_over_a_quarter_diameter_plus_one_dabs) {
  for (double length : {10.0, 37.3, 100.0, 512.9}) {
    for (float d : {2.0f, 6.0f, 17.5f}) {
      Stroke s = straightBrushStroke({0, 0}, {length, 0}, d);
      double expected = length / (0.25 * d) + 1;
      EXPECT_NEAR(double(dabsOf(s).size()), expected, 1.0) << "length " << length << " d " << d;
    }
  }
}

TEST(DabPlacement, dabs_are_a_spacing_times_the_diameter_apart) {
  for (float spacing : {0.1f, 0.25f, 0.6f}) {
    Stroke s = straightBrushStroke({0, 0}, {300, 0}, 8.0f);
    s.style.brush.spacing = spacing;
    std::vector<Dab> dabs = dabsOf(s);
    ASSERT_GT(dabs.size(), 3u);
    EXPECT_EQ(dabs.front().x, 0.0f);
    for (std::size_t i = 1; i + 1 < dabs.size(); ++i)  // the last rides the tip
      EXPECT_NEAR(dabs[i].x - dabs[i - 1].x, spacing * 8.0f, 1e-3) << "spacing " << spacing << " dab " << i;
    EXPECT_FLOAT_EQ(dabs.back().x, 300.0f);
  }
}

TEST(DabPlacement, spacing_follows_the_local_diameter_along_a_tapering_stroke) {
  Stroke s;
  s.style.brush.kind = BrushKind::Paint;
  const float w[4] = {4, 8, 12, 16}, a[4] = {1, 1, 1, 1};
  s.path.append(Cubic{{Vec2{0, 0}, Vec2{100, 0}, Vec2{200, 0}, Vec2{300, 0}}}, w, a);
  std::vector<Dab> dabs = dabsOf(s);
  ASSERT_GT(dabs.size(), 10u);
  for (std::size_t i = 1; i + 1 < dabs.size(); ++i) {
    float gap = dabs[i].x - dabs[i - 1].x;
    float diameterBetween = dabs[i].radius + dabs[i - 1].radius;  // mean of the two diameters
    EXPECT_NEAR(gap, 0.25f * diameterBetween, 0.02f * gap) << i;
  }
  EXPECT_GT(dabs[dabs.size() - 2].x - dabs[dabs.size() - 3].x, 3 * (dabs[1].x - dabs[0].x));
}

TEST(DabPlacement, positions_are_exact_sub_pixel_places_not_rounded) {
  Stroke s = straightBrushStroke({10.3, 20.7}, {110.3, 20.7}, 5.0f);
  std::vector<Dab> dabs = dabsOf(s);
  int fractional = 0;
  for (const Dab& d : dabs) {
    EXPECT_FLOAT_EQ(d.y, 20.7f);
    if (d.x != std::round(d.x) && d.x * 2 != std::round(d.x * 2)) ++fractional;
  }
  EXPECT_GT(fractional, int(dabs.size()) / 2);
  // Moved by a quarter pixel, every dab moves by a quarter pixel.
  Stroke moved = straightBrushStroke({10.55, 20.7}, {110.55, 20.7}, 5.0f);
  std::vector<Dab> after = dabsOf(moved);
  ASSERT_EQ(after.size(), dabs.size());
  for (std::size_t i = 0; i < dabs.size(); ++i) EXPECT_NEAR(after[i].x - dabs[i].x, 0.25f, 1e-4) << i;
}

TEST(DabPlacement, dabs_follow_a_curve_at_equal_arc_length_steps) {
  Stroke s;
  s.style.brush.kind = BrushKind::Air;
  const float w[4] = {6, 6, 6, 6}, a[4] = {1, 1, 1, 1};
  // Very uneven parameter speed: most of the length in the middle of t.
  s.path.append(Cubic{{Vec2{0, 0}, Vec2{0, 0}, Vec2{200, 150}, Vec2{200, 150}}}, w, a);
  std::vector<Dab> dabs = dabsOf(s);
  EXPECT_NEAR(double(dabs.size()), 250.0 / 1.5 + 1, 1.0);
  for (std::size_t i = 1; i + 1 < dabs.size(); ++i)
    EXPECT_NEAR(std::hypot(dabs[i].x - dabs[i - 1].x, dabs[i].y - dabs[i - 1].y), 1.5, 0.02) << i;
}

TEST(DabPlacement, a_dot_is_one_dab_at_its_point) {
  Stroke s;
  s.style.brush.kind = BrushKind::Paint;
  s.style.color.a = 0.5f;
  s.path.points = {Vec2{3.25, 4.75}};
  s.path.widths = {9.0f};
  s.path.alphas = {0.8f};
  std::vector<Dab> dabs = dabsOf(s);
  ASSERT_EQ(dabs.size(), 1u);
  EXPECT_EQ(dabs[0].x, 3.25f);
  EXPECT_EQ(dabs[0].y, 4.75f);
  EXPECT_FLOAT_EQ(dabs[0].radius, 4.5f);
  EXPECT_FLOAT_EQ(dabs[0].opacity, 0.4f);
}

TEST(DabPlacement, a_solid_line_has_no_dabs_and_dabs_are_appended) {
  Stroke s = straightBrushStroke({0, 0}, {50, 0}, 4.0f, BrushKind::Solid);
  EXPECT_TRUE(dabsOf(s).empty());
  std::vector<Dab> out(3);
  s.style.brush.kind = BrushKind::Paint;
  appendDabs(s, out);
  EXPECT_EQ(out.size(), 3 + dabsOf(s).size());
  EXPECT_EQ(out[3], dabsOf(s)[0]);
}

TEST(DabPlacement, a_growing_stamped_stroke_fades_its_newest_dab_in_instead_of_popping) {
  double lastTotal = -1;
  std::size_t lastCount = 11;  // at length 10: dabs at 0, 1, ... 10
  for (double length = 10; length < 20; length += 0.01) {
    std::vector<Dab> dabs = dabsOf(straightBrushStroke({0, 0}, {length, 0}, 4.0f, BrushKind::Air));
    double total = 0;
    for (const Dab& d : dabs) total += d.opacity;
    // Total paint is 1 + length / spacing: it grows smoothly, never by a whole dab.
    EXPECT_NEAR(total, 1 + length / 1.0, 1e-3) << length;
    if (lastTotal >= 0) EXPECT_LT(std::abs(total - lastTotal), 0.02) << length;
    EXPECT_LE(dabs.size(), lastCount + 1);
    EXPECT_EQ(dabs.back().x, float(length));  // the newest dab rides the tip
    lastTotal = total, lastCount = dabs.size();
  }
}

// A swept paint stroke reaches its tip already: the riding dab is whole, and a new dab appears
// exactly where the riding one was, so the sweep never changes by more than the growth.
TEST(DabPlacement, a_growing_swept_stroke_keeps_its_riding_dab_whole_and_adds_dabs_where_it_was) {
  std::vector<Dab> last = dabsOf(straightBrushStroke({0, 0}, {10, 0}, 4.0f));
  ASSERT_TRUE(sweptDabs(straightBrushStroke({0, 0}, {10, 0}, 4.0f).style.brush));
  for (double length = 10.01; length < 20; length += 0.01) {
    std::vector<Dab> dabs = dabsOf(straightBrushStroke({0, 0}, {length, 0}, 4.0f));
    EXPECT_EQ(dabs.back().x, float(length));
    for (const Dab& d : dabs) EXPECT_FLOAT_EQ(d.opacity, 1.0f) << length;
    ASSERT_LE(dabs.size(), last.size() + 1);
    // Every dab but the riding one stays put; a dab that appears lies on the last one's place.
    for (std::size_t k = 0; k + 1 < last.size(); ++k) EXPECT_EQ(dabs[k].x, last[k].x) << length;
    if (dabs.size() > last.size()) EXPECT_NEAR(dabs[dabs.size() - 2].x, last.back().x, 0.011) << length;
    last = std::move(dabs);
  }
}

}  // namespace
}  // namespace ink
