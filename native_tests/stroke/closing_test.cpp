#include "core/stroke/closing.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/stroke/online_fitter.hpp"

namespace ink {

namespace {

std::vector<Sample> arc(double degrees, double radius = 50) {
  std::vector<Sample> out;
  for (int i = 0; i <= 200; ++i) {
    double a = degrees * 3.14159265358979 / 180.0 * i / 200.0;
    out.push_back(Sample{100 + radius * std::cos(a), 100 + radius * std::sin(a)});
  }
  return out;
}

}  // namespace

TEST(Closing, a_loop_whose_end_meets_its_start_closes) {
  EXPECT_TRUE(endsMeet(arc(355), 8.0));
  EXPECT_FALSE(endsMeet(arc(300), 8.0));
}

TEST(Closing, a_short_dash_does_not_close_even_if_its_ends_are_near) {
  std::vector<Sample> dash{{0, 0}, {3, 0}, {4, 1}, {1, 1}};
  EXPECT_FALSE(endsMeet(dash, 8.0));
  EXPECT_FALSE(endsMeet({}, 8.0));
  EXPECT_FALSE(endsMeet({Sample{1, 1}}, 8.0));
}

TEST(Closing, closing_a_path_snaps_its_end_onto_its_start) {
  std::vector<Sample> loop = arc(355);
  OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
  for (const Sample& s : loop) fitter.add(s);
  fitter.finish();
  StrokePath path = fitter.committed();
  std::size_t n = path.points.size();
  Vec2 handle = path.points[n - 2] - path.points[n - 1];
  closePath(path);
  EXPECT_EQ(path.points.back(), path.points.front());
  EXPECT_EQ(path.points.size(), n);
  EXPECT_NEAR(glm::distance(path.points[n - 2] - path.points[n - 1], handle), 0.0, 1e-9);
  StrokePath dot;
  dot.points = {Vec2{1, 2}};
  closePath(dot);
  EXPECT_EQ(dot.points.size(), 1u);
}

}  // namespace ink
