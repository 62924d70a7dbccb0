#include "core/stroke/stabiliser.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/stroke/online_fitter.hpp"

namespace ink {

namespace {

// A shaky hand drawing the line y = 100 from left to right.
std::vector<Vec2> shakyLine() {
  std::mt19937 rng(7);
  std::normal_distribution<double> jitter(0.0, 1.0);
  std::vector<Vec2> out;
  for (int i = 0; i < 400; ++i) out.push_back(Vec2{1.5 * i, 100.0 + jitter(rng)});
  return out;
}

double rmsOffLine(const std::vector<Vec2>& points) {
  double sum = 0;
  for (Vec2 p : points) sum += (p.y - 100.0) * (p.y - 100.0);
  return std::sqrt(sum / double(points.size()));
}

}  // namespace

TEST(Stabiliser, strength_zero_is_the_identity) {
  Stabiliser off(0.0);
  EXPECT_FALSE(off.active());
  for (Vec2 p : shakyLine()) EXPECT_EQ(off.next(p), p);
}

TEST(Stabiliser, reduces_jitter_on_a_shaky_straight_line) {
  std::vector<Vec2> raw = shakyLine();
  for (double strength : {0.3, 1.0}) {
    Stabiliser stabiliser(strength);
    std::vector<Vec2> smoothed;
    for (Vec2 p : raw) smoothed.push_back(stabiliser.next(p));
    // Skip the start, where the string is still being pulled taut.
    std::vector<Vec2> settled(smoothed.begin() + 20, smoothed.end());
    EXPECT_LT(rmsOffLine(settled), 0.5 * rmsOffLine(raw)) << strength;
  }
}

TEST(Stabiliser, stronger_smoothing_lags_further_but_never_beyond_its_radius) {
  std::vector<Vec2> raw = shakyLine();
  Stabiliser stabiliser(0.5);
  for (Vec2 p : raw) EXPECT_LE(glm::distance(stabiliser.next(p), p), stabiliser.radius() + 1e-9);
  EXPECT_GT(Stabiliser(1.0).radius(), Stabiliser(0.5).radius());
}

TEST(Stabiliser, the_fitter_fits_the_smoothed_positions_and_ends_where_the_pen_lifted) {
  FitSettings settings;
  settings.stabiliser = 0.5;
  OnlineFitter fitter(settings, PressureCurve{}, Device::Pen);
  std::vector<Vec2> raw = shakyLine();
  for (Vec2 p : raw) fitter.add(Sample{p.x, p.y});
  fitter.finish();
  std::vector<Vec2> fitted;
  for (const Sample& s : fitter.samples()) fitted.push_back(Vec2{s.x, s.y});
  EXPECT_LT(rmsOffLine(fitted), rmsOffLine(raw));
  EXPECT_EQ(fitter.committed().points.back(), raw.back());
  OnlineFitter plain = [&] {
    OnlineFitter f(FitSettings{}, PressureCurve{}, Device::Pen);
    for (Vec2 p : raw) f.add(Sample{p.x, p.y});
    f.finish();
    return f;
  }();
  EXPECT_LT(fitter.committedSegments(), plain.committedSegments());
}

}  // namespace ink
