// The dab set of an in-betweened stroke changes continuously from frame to frame: the real
// in-betweening of a two-extreme model, sampled at nearby channel values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/model/inbetween_cache.hpp"
#include "dab_fixtures.hpp"

namespace ink {
namespace {

using test::dabsOf;

// A brush stroke through joints, one cubic per pair, widths tapering w0 -> w1.
Stroke brushCurve(const std::vector<Vec2>& joints, float w0, float w1, BrushKind kind) {
  Stroke s;
  s.id = "petal";
  s.style.brush.kind = kind;
  s.style.brush.seed = 99;
  s.style.brush.jitter = 0.3f;
  const std::size_t n = joints.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 a = joints[i], d = joints[i + 1], along = (d - a) / 3.0, side{-along.y, along.x};
    float f0 = w0 + (w1 - w0) * float(i) / float(n), f1 = w0 + (w1 - w0) * float(i + 1) / float(n);
    const float w[4] = {f0, (2 * f0 + f1) / 3, (f0 + 2 * f1) / 3, f1}, al[4] = {1, 0.8f, 0.9f, 1};
    s.path.append(Cubic{{a, a + along + 0.2 * side, d - along, d}}, w, al);
  }
  return s;
}

// Two extremes of one petal at yaw 0 and 30: the second longer, bent and fatter.
Model petalModel(BrushKind kind) {
  Model m = makeModel("flower", "Flower");
  Stroke a = brushCurve({{0, 0}, {60, -20}, {120, 0}}, 4, 10, kind);
  Stroke b = brushCurve({{0, 10}, {80, -45}, {170, 20}, {200, 60}}, 6, 14, kind);
  a.flow = {0.5f, 0.5f, 0.5f};
  b.flow = {0.25f, 1.0f};
  m.extremes.push_back({"e0", {0, 0}, {a}});
  m.extremes.push_back({"e1", {30, 0}, {b}});
  return m;
}

std::vector<Dab> dabsAt(const InbetweenCache& cache, double yaw) {
  std::vector<Stroke> drawing;
  cache.evaluate({yaw, 0}, drawing);
  std::vector<Dab> out;
  for (const Stroke& s : drawing) appendDabs(s, out);
  return out;
}

double totalOpacity(const std::vector<Dab>& dabs) {
  double t = 0;
  for (const Dab& d : dabs) t += d.opacity;
  return t;
}

struct Change {
  double maxMove = 0;     // largest displacement of a dab kept between the frames
  double maxRadius = 0;   // largest change of a kept dab's radius
  double unmatched = 0;   // opacity of dabs present in only one frame
};

// Dabs along the curve are matched by their place in the list (dab k, then dab k + 1 ...);
// flow dabs (after them, merged from the extremes) each with the nearest one of the other frame.
// A swept stroke's riding dab is whole: a dab only one frame has counts as unmatched unless it
// lies on that frame's previous dab (where the sweep already reached).
Change changeBetween(const std::vector<Dab>& a, const std::vector<Dab>& b, std::size_t alongA, std::size_t alongB,
                     bool swept = false) {
  Change c;
  std::size_t n = std::min(alongA, alongB);
  for (std::size_t i = 0; i < n; ++i) {
    c.maxMove = std::max(c.maxMove, double(std::hypot(a[i].x - b[i].x, a[i].y - b[i].y)));
    c.maxRadius = std::max(c.maxRadius, double(std::abs(a[i].radius - b[i].radius)));
  }
  auto extra = [&](const std::vector<Dab>& p, std::size_t i) {
    const bool reached = swept && i > 0 && std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y) < 0.5;
    return reached ? 0.0 : double(p[i].opacity);
  };
  for (std::size_t i = n; i < alongA; ++i) c.unmatched += extra(a, i);
  for (std::size_t i = n; i < alongB; ++i) c.unmatched += extra(b, i);
  // A flow dab with no dab of the other frame within half a pixel counts as unmatched.
  auto flowOnlyIn = [&](const std::vector<Dab>& p, std::size_t fromP, const std::vector<Dab>& q, std::size_t fromQ) {
    for (std::size_t i = fromP; i < p.size(); ++i) {
      bool near = false;
      for (std::size_t j = fromQ; j < q.size() && !near; ++j)
        near = std::hypot(p[i].x - q[j].x, p[i].y - q[j].y) < 0.5;
      if (!near) c.unmatched += p[i].opacity;
    }
  };
  flowOnlyIn(a, alongA, b, alongB);
  flowOnlyIn(b, alongB, a, alongA);
  return c;
}

std::size_t alongCount(const InbetweenCache& cache, double yaw) {
  std::vector<Stroke> drawing;
  cache.evaluate({yaw, 0}, drawing);
  std::vector<Dab> out;
  Stroke s = drawing.at(0);
  s.flow.clear();
  appendDabs(s, out);
  return out.size();
}

TEST(DabContinuity, nearby_in_between_frames_have_nearby_dab_sets) {
  for (BrushKind kind : {BrushKind::Paint, BrushKind::Air}) {
    InbetweenCache cache;
    cache.build(petalModel(kind));
    std::vector<Dab> first = dabsAt(cache, 0), last = dabsAt(cache, 30);
    // The extremes differ a lot: tens of dabs, tens of px.
    ASSERT_GT(std::abs(double(last.size()) - double(first.size())), 10.0);
    const double step = 0.05;  // a 600-frame sweep from one extreme to the other
    std::vector<Dab> before = first;
    std::size_t alongBefore = alongCount(cache, 0);
    double largestMove = 0;
    for (double yaw = step; yaw <= 30 + 1e-9; yaw += step) {
      std::vector<Dab> now = dabsAt(cache, yaw);
      std::size_t alongNow = alongCount(cache, yaw);
      const bool swept = kind == BrushKind::Paint;
      Change c = changeBetween(before, now, alongBefore, alongNow, swept);
      EXPECT_LT(c.maxMove, 0.5) << "yaw " << yaw;  // the control points move ~0.2 px a step
      EXPECT_LT(c.maxRadius, 0.05) << "yaw " << yaw;
      EXPECT_LT(c.unmatched, 0.1) << "yaw " << yaw;  // a new dab comes in faded, or where the sweep was
      // Stamped dabs: the total paint changes by a fraction of a dab (a swept stroke's paint
      // is its sweep, which the dabs' moves bound).
      if (!swept) EXPECT_LT(std::abs(totalOpacity(now) - totalOpacity(before)), 0.15) << "yaw " << yaw;
      largestMove = std::max(largestMove, c.maxMove);
      before = std::move(now);
      alongBefore = alongNow;
    }
    EXPECT_GT(largestMove, 0.01);  // the dabs do move
  }
}

TEST(DabContinuity, in_between_keeps_the_brush_and_blends_its_spacing) {
  Model m = petalModel(BrushKind::Paint);
  m.extremes[1].curves[0].style.brush.spacing = 0.5f;
  InbetweenCache cache;
  cache.build(m);
  std::vector<Stroke> drawing;
  cache.evaluate({15, 0}, drawing);
  ASSERT_EQ(drawing.size(), 1u);
  EXPECT_EQ(drawing[0].style.brush.kind, BrushKind::Paint);
  EXPECT_EQ(drawing[0].style.brush.seed, 99u);
  EXPECT_NEAR(drawing[0].style.brush.spacing, 0.375f, 1e-6);
}

TEST(DabContinuity, airbrush_flow_of_each_extreme_fades_with_its_weight) {
  InbetweenCache cache;
  cache.build(petalModel(BrushKind::Air));
  std::vector<Stroke> drawing;
  cache.evaluate({0, 0}, drawing);
  EXPECT_EQ(drawing[0].flow, (std::vector<float>{0.5f, 0.5f, 0.5f}));
  EXPECT_TRUE(drawing[0].flowRuns.empty());
  cache.evaluate({10, 0}, drawing);  // weights 2/3 and 1/3
  // Each extreme's ticks as a run of their own: paint lies only between ticks of one run.
  EXPECT_EQ(drawing[0].flow, (std::vector<float>{0.5f, 0.5f, 0.5f, 0.25f, 1.0f}));
  EXPECT_EQ(drawing[0].flowRuns, (std::vector<std::uint32_t>{0, 3}));
  ASSERT_EQ(drawing[0].flowWeights.size(), 5u);
  EXPECT_NEAR(drawing[0].flowWeights[0], 2.0 / 3, 1e-6);
  EXPECT_NEAR(drawing[0].flowWeights[3], 1.0 / 3, 1e-6);
}

// The same airbrush path drawn slowly in one extreme and fast in the other: across the
// in-betweens the paint goes from the slow one's to the fast one's a little each frame.
TEST(DabContinuity, an_in_between_of_a_slow_and_a_fast_airbrush_stroke_changes_its_paint_smoothly) {
  Model m = makeModel("flower", "Flower");
  Stroke slow = brushCurve({{0, 0}, {60, -20}, {120, 0}}, 6, 6, BrushKind::Air);
  slow.style.color.a = 0.1f;
  slow.style.brush.jitter = 0;
  Stroke fast = brushCurve({{0, 10}, {70, -30}, {130, 10}}, 6, 6, BrushKind::Air);  // a little longer
  fast.style = slow.style;
  // Ticks 1/20 s apart: the slow pen took 3 s (60 ticks), the fast one 0.4 s (8 ticks).
  for (int k = 0; k <= 60; ++k) slow.flow.push_back(float(k) / 60);
  for (int k = 0; k <= 8; ++k) fast.flow.push_back(float(k) / 8);
  m.extremes.push_back({"e0", {0, 0}, {slow}});
  m.extremes.push_back({"e1", {30, 0}, {fast}});
  InbetweenCache cache;
  cache.build(m);
  auto paint = [&](double yaw) {
    double n = 0;
    for (const Dab& d : dabsAt(cache, yaw)) n += std::log(1 - double(d.opacity)) / std::log(0.9);
    return n;
  };
  const double first = paint(0), last = paint(30);
  EXPECT_GT(first - last, 30.0);  // the slow extreme holds 52 dabs more flow (the fast a longer path)
  double before = first, largest = 0;
  for (double yaw = 0.05; yaw <= 30 + 1e-9; yaw += 0.05) {
    const double now = paint(yaw);
    largest = std::max(largest, std::abs(now - before));
    before = now;
  }
  // 600 frames over a change of about 50 dabs: no frame jumps by more than a small part of one.
  EXPECT_LT(largest, 0.6);
  EXPECT_GT(largest, 0.0);
}

TEST(DabContinuity, deforming_a_stroke_slowly_moves_its_dabs_slowly) {
  Stroke s = brushCurve({{0, 0}, {60, -20}, {120, 0}}, 4, 10, BrushKind::Paint);
  std::vector<Dab> before = dabsOf(s);
  for (int step = 1; step <= 200; ++step) {
    Stroke bent = s;
    for (std::size_t i = 0; i < bent.path.points.size(); ++i)
      bent.path.points[i].y += 0.01 * step * std::sin(0.05 * bent.path.points[i].x);
    std::vector<Dab> now = dabsOf(bent);
    Change c = changeBetween(before, now, before.size(), now.size());
    EXPECT_LT(c.maxRadius, 0.01) << step;
    EXPECT_LT(c.maxMove, 0.1) << step;
    EXPECT_LT(c.unmatched, 0.05) << step;
    before = std::move(now);
  }
}

}  // namespace
}  // namespace ink
