#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/brush/dab_limits.hpp"
#include "dab_fixtures.hpp"

namespace ink {
namespace {

using test::dabsOf;
using test::straightBrushStroke;

// An airbrush stroke along y = 0 from x = 0 to 100 whose pen rests `holdMs` at x = 40.
Stroke heldAirStroke(double holdMs) {
  Stroke s = straightBrushStroke({0, 0}, {100, 0}, 8.0f, BrushKind::Air);
  s.style.pressure.enabled = false;  // width 6 everywhere: the pen may wander 1.5 px
  double t = 0;
  for (int x = 0; x <= 40; x += 2) s.samples.push_back({double(x), 0, 0.5f, 0, 0, t += 10});
  for (double held = 0; held < holdMs; held += 5)
    s.samples.push_back({40 + 0.4 * std::sin(held), 0.3 * std::cos(held), 0.5f, 0, 0, t += 5});
  for (int x = 42; x <= 100; x += 2) s.samples.push_back({double(x), 0, 0.5f, 0, 0, t += 10});
  return s;
}

TEST(DabFlow, a_held_pen_keeps_flowing_at_the_flow_rate_where_it_rests) {
  for (double hold : {500.0, 1000.0, 2000.0}) {
    Stroke s = heldAirStroke(hold);
    std::vector<float> flow = flowFromSamples(s);
    double expected = hold / 1000.0 * s.style.brush.flowRate;
    EXPECT_NEAR(double(flow.size()), expected, 1.0) << hold;
    for (float f : flow) EXPECT_NEAR(f, 0.4f, 0.02f);
  }
  Stroke faster = heldAirStroke(1000);
  faster.style.brush.flowRate = 50;
  EXPECT_NEAR(double(flowFromSamples(faster).size()), 50.0, 1.0);
}

TEST(DabFlow, a_moving_pen_and_other_brushes_add_no_flow) {
  EXPECT_TRUE(flowFromSamples(heldAirStroke(0)).empty());
  Stroke paint = heldAirStroke(1000);
  paint.style.brush.kind = BrushKind::Paint;
  EXPECT_TRUE(flowFromSamples(paint).empty());
  Stroke broken = heldAirStroke(1000);
  broken.samples[5].time = NAN;
  EXPECT_TRUE(flowFromSamples(broken).empty());
}

TEST(DabFlow, flow_dabs_are_added_at_their_places_with_their_weights) {
  Stroke s = heldAirStroke(0);
  std::size_t along = dabsOf(s).size();
  s.flow = {0.25f, 0.25f, 0.75f};
  std::vector<Dab> dabs = dabsOf(s);
  ASSERT_EQ(dabs.size(), along + 3);
  EXPECT_NEAR(dabs[along].x, 25.0f, 1e-3);
  EXPECT_NEAR(dabs[along + 2].x, 75.0f, 1e-3);
  EXPECT_FLOAT_EQ(dabs[along].opacity, 1.0f);
  s.flowWeights = {0.5f, 0.0f, 0.25f};
  dabs = dabsOf(s);
  ASSERT_EQ(dabs.size(), along + 2);  // a dab at no weight is left out
  EXPECT_FLOAT_EQ(dabs[along].opacity, 0.5f);
  EXPECT_FLOAT_EQ(dabs[along + 1].opacity, 0.25f);
  s.style.brush.kind = BrushKind::Paint;
  EXPECT_EQ(dabsOf(s).size(), along);  // only the airbrush flows
}

TEST(DabFlow, an_airbrush_held_on_one_spot_builds_up_a_dot) {
  Stroke s;
  s.style.brush.kind = BrushKind::Air;
  for (int i = 0; i <= 100; ++i) s.samples.push_back({5.5, 6.5, 0.5f, 0, 0, 10.0 * i});
  s.path.points = {Vec2{5.5, 6.5}};
  s.path.widths = {4.0f};
  s.path.alphas = {1.0f};
  s.flow = flowFromSamples(s);
  EXPECT_NEAR(double(s.flow.size()), 20.0, 1.0);
  std::vector<Dab> dabs = dabsOf(s);
  EXPECT_EQ(dabs.size(), 1 + s.flow.size());
  for (const Dab& d : dabs) EXPECT_TRUE(d.x == 5.5f && d.y == 6.5f);
}

TEST(DabGuards, broken_paths_give_no_dabs) {
  Stroke nan = straightBrushStroke({0, 0}, {100, 0}, 4.0f);
  nan.path.points[2].x = NAN;
  EXPECT_TRUE(dabsOf(nan).empty());
  Stroke sizes = straightBrushStroke({0, 0}, {100, 0}, 4.0f);
  sizes.path.widths.pop_back();
  EXPECT_TRUE(dabsOf(sizes).empty());
  Stroke spacing = straightBrushStroke({0, 0}, {100, 0}, 4.0f);
  spacing.style.brush.spacing = 0;
  EXPECT_TRUE(dabsOf(spacing).empty());
  Stroke infinite = straightBrushStroke({0, 0}, {1e308, 1e308}, 4.0f);
  EXPECT_TRUE(dabsOf(infinite).empty());
  Stroke empty;
  empty.style.brush.kind = BrushKind::Air;
  EXPECT_TRUE(dabsOf(empty).empty());
}

TEST(DabGuards, an_absurdly_long_or_thin_stroke_is_capped_and_stays_continuous) {
  Stroke thin = straightBrushStroke({0, 0}, {100, 0}, 0.0f);  // zero width: spaced as 0.1 px
  EXPECT_NEAR(double(dabsOf(thin).size()), 100 / (0.25 * 0.1) + 1, 1.0);
  Stroke huge = straightBrushStroke({0, 0}, {1e7, 0}, 1.0f);
  std::vector<Dab> dabs = dabsOf(huge);
  EXPECT_LE(dabs.size(), dab::kMaxDabsAlong + 2);
  EXPECT_GE(dabs.size(), dab::kMaxDabsAlong);
  EXPECT_FLOAT_EQ(dabs.back().x, 1e7f);  // still covering the whole stroke, evenly
  EXPECT_NEAR(dabs[2].x - dabs[1].x, 1e7 / double(dab::kMaxDabsAlong), 1.0);
  Stroke flood = straightBrushStroke({0, 0}, {10, 0}, 4.0f, BrushKind::Air);
  flood.flow.assign(dab::kMaxFlowDabs * 3, 0.5f);
  EXPECT_LE(dabsOf(flood).size(), dab::kMaxFlowDabs + 12);
}

}  // namespace
}  // namespace ink
