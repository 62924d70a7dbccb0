#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/brush/dab_limits.hpp"
#include "dab_fixtures.hpp"

namespace ink {
namespace {

using test::dabsOf;
using test::straightBrushStroke;

// An airbrush stroke along y = 0 from x = 0 to 100, sampled every 5 ms at `speed` px/ms,
// whose pen rests `holdMs` at x = 40 (with a hand's tremor of a few tenths of a pixel).
Stroke airStroke(double speed, double holdMs = 0, float alpha = 1.0f) {
  Stroke s = straightBrushStroke({0, 0}, {100, 0}, 8.0f, BrushKind::Air);
  s.style.color.a = alpha;
  s.style.pressure.enabled = false;  // width 6 everywhere
  double t = 0, x = 0;
  s.samples.push_back({0, 0, 0.5f, 0, 0, 0});
  auto moveTo = [&](double to) {
    while (x < to - 1e-9) {
      x = std::min(to, x + 5 * speed);
      s.samples.push_back({x, 0, 0.5f, 0, 0, t += 5});
    }
  };
  moveTo(40);
  for (double held = 0; held < holdMs; held += 5)
    s.samples.push_back({40 + 0.4 * std::sin(held), 0.3 * std::cos(held), 0.5f, 0, 0, t += 5});
  moveTo(100);
  return s;
}

// Paint of a set of dabs in units of dabs of opacity `a` laid over one another:
// n such dabs cover 1 - (1 - a)^n, so each dab adds log(1 - opacity) / log(1 - a).
double paintOf(const std::vector<Dab>& dabs, double a) {
  double n = 0;
  for (const Dab& d : dabs) n += std::log(1 - std::min(double(d.opacity), 0.999999)) / std::log(1 - a);
  return n;
}

TEST(DabFlow, a_held_pen_keeps_flowing_at_the_flow_rate_where_it_rests) {
  for (double hold : {500.0, 1000.0, 2000.0}) {
    Stroke s = airStroke(0.2, hold);
    std::vector<float> flow = flowFromSamples(s);
    // Intervals that lie at the resting place (the tremor moves the pen no way along).
    int resting = 0;
    for (std::size_t i = 0; i + 1 < flow.size(); ++i)
      resting += std::abs(flow[i + 1] - flow[i]) < 0.002f && std::abs(flow[i] - 0.4f) < 0.02f;
    EXPECT_NEAR(double(resting), hold / 1000.0 * s.style.brush.flowRate, 1.5) << hold;
  }
}

TEST(DabFlow, paint_flows_with_time_while_the_pen_moves_too) {
  Stroke s = airStroke(0.1);  // 100 px in 1 s
  std::vector<float> flow = flowFromSamples(s);
  const double seconds = s.samples.back().time / 1000.0;
  EXPECT_NEAR(double(flow.size() - 1), seconds * s.style.brush.flowRate, 1.0);  // one dab a tick
  ASSERT_TRUE(std::is_sorted(flow.begin(), flow.end()));
  EXPECT_FLOAT_EQ(flow.front(), 0.0f);
  // A steady pen: the ticks are evenly spread along the stroke.
  for (std::size_t i = 0; i < flow.size(); ++i)
    EXPECT_NEAR(flow[i], double(i) / (seconds * s.style.brush.flowRate), 0.015) << i;  // lags by a spacing at most
  Stroke faster = airStroke(0.1);
  faster.style.brush.flowRate = 50;
  EXPECT_NEAR(double(flowFromSamples(faster).size() - 1), seconds * 50, 1.0);
}

TEST(DabFlow, a_slow_stroke_comes_out_denser_than_a_fast_one) {
  const double a = 0.1;
  Stroke slow = airStroke(0.05, 0, float(a)), fast = airStroke(0.5, 0, float(a));
  slow.flow = flowFromSamples(slow);
  fast.flow = flowFromSamples(fast);
  std::vector<Dab> s = dabsOf(slow), f = dabsOf(fast);
  ASSERT_EQ(s.size(), f.size());  // the same path: the same dabs along it
  Stroke bare = slow;
  bare.flow.clear();
  const double along = paintOf(dabsOf(bare), a);
  // 2 s against 0.2 s of flow at 20 dabs/s: 40 and 4 dabs of paint on top of the path's own.
  EXPECT_NEAR(paintOf(s, a) - along, 40.0, 1.0);
  EXPECT_NEAR(paintOf(f, a) - along, 4.0, 1.0);
  // Denser everywhere along the middle, and evenly so (no beads where ticks fall).
  for (std::size_t k = 5; k + 5 < s.size(); ++k) {
    EXPECT_GT(s[k].opacity, f[k].opacity + 0.01f) << k;
    EXPECT_NEAR(s[k].opacity, s[k + 1].opacity, 0.01f) << k;
  }
}

TEST(DabFlow, other_brushes_and_broken_samples_add_no_flow) {
  Stroke paint = airStroke(0.1, 1000);
  paint.style.brush.kind = BrushKind::Paint;
  EXPECT_TRUE(flowFromSamples(paint).empty());
  Stroke broken = airStroke(0.1, 1000);
  broken.samples[5].time = NAN;
  EXPECT_TRUE(flowFromSamples(broken).empty());
  Stroke none = airStroke(0.1);
  none.style.brush.flowRate = 0;
  EXPECT_TRUE(flowFromSamples(none).empty());
  Stroke quick = airStroke(0.1);
  quick.samples.resize(3);  // 10 ms: not a whole tick
  EXPECT_TRUE(flowFromSamples(quick).empty());
}

TEST(DabFlow, each_tick_interval_lays_one_dab_of_paint_on_the_dabs_it_spans) {
  const double a = 0.2;
  Stroke s = airStroke(0.1, 0, float(a));
  const std::vector<Dab> bare = dabsOf(s);
  s.flow = {0.25f, 0.25f, 0.25f};  // two dabs' worth at x = 25
  std::vector<Dab> dabs = dabsOf(s);
  ASSERT_EQ(dabs.size(), bare.size());  // laid onto the dabs, not added as dabs
  EXPECT_NEAR(paintOf(dabs, a) - paintOf(bare, a), 2.0, 1e-3);
  for (std::size_t k = 0; k < dabs.size(); ++k)
    if (std::abs(dabs[k].x - 25.0f) > 1.6f) EXPECT_FLOAT_EQ(dabs[k].opacity, bare[k].opacity) << k;
  s.flowWeights = {0.5f, 0.25f, 1.0f};
  EXPECT_NEAR(paintOf(dabsOf(s), a) - paintOf(bare, a), 0.75, 1e-3);
  s.flow = {0.0f, 1.0f};  // one dab spread over the whole stroke
  s.flowWeights.clear();
  dabs = dabsOf(s);
  EXPECT_NEAR(paintOf(dabs, a) - paintOf(bare, a), 1.0, 1e-3);
  s.flow = {0.2f, 0.4f, 0.6f, 0.8f};
  s.flowRuns = {0, 2};  // two runs: 0.2-0.4 and 0.6-0.8, nothing between 0.4 and 0.6
  dabs = dabsOf(s);
  EXPECT_NEAR(paintOf(dabs, a) - paintOf(bare, a), 2.0, 1e-3);
  for (std::size_t k = 0; k < dabs.size(); ++k)
    if (dabs[k].x > 42 && dabs[k].x < 58) EXPECT_FLOAT_EQ(dabs[k].opacity, bare[k].opacity) << k;
  s.style.brush.kind = BrushKind::Paint;
  dabs = dabsOf(s);
  for (std::size_t k = 0; k < dabs.size(); ++k) EXPECT_FLOAT_EQ(dabs[k].opacity, float(a)) << k;  // only air flows
}

TEST(DabFlow, an_airbrush_held_on_one_spot_builds_up_a_dot) {
  Stroke s;
  s.style.brush.kind = BrushKind::Air;
  s.style.color.a = 0.1f;
  for (int i = 0; i <= 100; ++i) s.samples.push_back({5.5, 6.5, 0.5f, 0, 0, 10.0 * i});
  s.path.points = {Vec2{5.5, 6.5}};
  s.path.widths = {4.0f};
  s.path.alphas = {1.0f};
  s.flow = flowFromSamples(s);
  EXPECT_NEAR(double(s.flow.size() - 1), 20.0, 1.0);
  std::vector<Dab> dabs = dabsOf(s);
  ASSERT_EQ(dabs.size(), 1u);
  EXPECT_TRUE(dabs[0].x == 5.5f && dabs[0].y == 6.5f);
  EXPECT_NEAR(paintOf(dabs, 0.1), 1.0 + double(s.flow.size() - 1), 1e-3);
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
  flood.style.color.a = 1e-4f;
  flood.flow.assign(dab::kMaxFlowDabs * 3, 0.5f);
  std::vector<Dab> flooded = dabsOf(flood);
  EXPECT_EQ(flooded.size(), dabsOf(straightBrushStroke({0, 0}, {10, 0}, 4.0f, BrushKind::Air)).size());
  EXPECT_NEAR(paintOf(flooded, 1e-4), double(dab::kMaxFlowDabs) + 11, 50.0);  // only the first ticks count
}

}  // namespace
}  // namespace ink
