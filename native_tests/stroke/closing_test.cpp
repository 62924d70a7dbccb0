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

std::vector<Sample> polyline(std::initializer_list<Vec2> corners, double step = 2.0) {
  std::vector<Sample> out;
  Vec2 prev = *corners.begin();
  out.push_back(Sample{prev.x, prev.y});
  for (Vec2 c : corners) {
    int n = int(glm::distance(prev, c) / step);
    for (int i = 1; i <= n; ++i) {
      Vec2 p = glm::mix(prev, c, double(i) / n);
      out.push_back(Sample{p.x, p.y});
    }
    prev = c;
  }
  return out;
}

}  // namespace

TEST(Closing, a_loop_whose_end_meets_its_start_closes) {
  EXPECT_TRUE(endsMeet(arc(355), 8.0));
  EXPECT_FALSE(endsMeet(arc(300), 8.0));
}

TEST(Closing, the_turning_tells_a_loop_from_a_stroke_that_doubles_back) {
  EXPECT_NEAR(turningDegrees(arc(355), 3.0), 355.0, 6.0);
  EXPECT_NEAR(turningDegrees(arc(-200), 3.0), -200.0, 6.0);
  // A hairpin whose ends lie 4 px apart turned 180 degrees: not a loop.
  std::vector<Sample> hairpin = polyline({{0, 0}, {100, 0}, {102, 2}, {100, 4}, {0, 4}});
  EXPECT_NEAR(std::abs(turningDegrees(hairpin, 3.0)), 180.0, 10.0);
  EXPECT_FALSE(endsMeet(hairpin, 6.0));
  // A square drawn round: 270 degrees at its corners plus the last turn into the start.
  EXPECT_TRUE(endsMeet(polyline({{0, 0}, {100, 0}, {100, 100}, {0, 100}, {0, 3}}), 6.0));
  // A figure eight turns as much one way as the other.
  std::vector<Sample> eight;
  for (int i = 0; i <= 400; ++i) {
    double t = 2 * 3.14159265358979 * i / 400;
    eight.push_back(Sample{100 + 60 * std::sin(t), 100 + 30 * std::sin(2 * t)});
  }
  EXPECT_LT(std::abs(turningDegrees(eight, 3.0)), 30.0);
  EXPECT_FALSE(endsMeet(eight, 6.0));
}

TEST(Closing, a_gap_left_on_purpose_stays_open) {
  // A C of radius 50 whose ends are 8 px apart: it turned 350 degrees, but the gap is wider
  // than the 6 px the pen tool allows.
  double gapDegrees = 2 * std::asin(4.0 / 50) * 180 / 3.14159265358979;
  EXPECT_FALSE(endsMeet(arc(360 - gapDegrees), 6.0));
  EXPECT_TRUE(endsMeet(arc(360 - gapDegrees), 9.0));
}

TEST(Closing, a_spiral_whose_end_passes_its_start_stays_open) {
  // Once and a half round, winding in: the end is 10 px inside, 180 degrees on.
  std::vector<Sample> spiral;
  for (int i = 0; i <= 300; ++i) {
    double t = 3 * 3.14159265358979 * i / 300, r = 50 - 10 * t / (3 * 3.14159265358979);
    spiral.push_back(Sample{100 + r * std::cos(t), 100 + r * std::sin(t)});
  }
  EXPECT_FALSE(endsMeet(spiral, 6.0));
  // And one that comes round to within 5 px of its start after one turn, having turned 360:
  // that is a loop.
  std::vector<Sample> loop;
  for (int i = 0; i <= 200; ++i) {
    double t = 2 * 3.14159265358979 * i / 200, r = 50 - 5 * t / (2 * 3.14159265358979);
    loop.push_back(Sample{100 + r * std::cos(t), 100 + r * std::sin(t)});
  }
  EXPECT_TRUE(endsMeet(loop, 6.0));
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
