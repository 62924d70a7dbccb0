// The animation path (dissertation 9.3.1): a particle's path lies a fraction u across from
// boundary A to B, inflated off the drawing plane into an elliptic cross-section as deep as the
// local half width (docs/gas.md, "Inflation"): wide areas fat, narrow ones thin.
#include <gtest/gtest.h>

#include <cmath>

#include "native_tests/gas/gas_path_fixtures.hpp"

namespace ink {
namespace {

using gas_test::Plume;
using gas_test::steadySpec;
using gas_test::strokeThrough;

TEST(GasInflation, a_point_lies_u_across_and_as_deep_as_the_formula_says) {
  GasSpec spec = steadySpec();
  spec.depthScale = 0.5;
  const GasPath path = gas_test::plumePath(spec, nullptr, 100, 300);
  for (double s : {0.0, 0.3, 1.0})
    for (double u : {0.0, 0.25, 0.5, 0.9})
      for (double d : {-1.0, 0.4, 1.0}) {
        const GasPoint3 p = path.at(s, u, d).position;
        EXPECT_NEAR(p.x, 100 * u, 1e-9);
        EXPECT_NEAR(p.y, -300 * s, 1e-9);
        // z = d * depthScale * halfWidth * sqrt(1 - (2u - 1)^2), half width 50
        EXPECT_NEAR(p.z, d * 0.5 * 50 * std::sqrt(1 - (2 * u - 1) * (2 * u - 1)), 1e-9) << s << " " << u << " " << d;
      }
  EXPECT_NEAR(path.length(), 300, 1e-9);
}

TEST(GasInflation, a_wedge_is_thin_where_narrow_and_fat_where_wide) {
  // From a point-like chimney (10 px) opening to 200 px at the top.
  const Stroke a = strokeThrough({{-5, 0}, {-100, -400}});
  const Stroke b = strokeThrough({{5, 0}, {100, -400}});
  const GasPath path = GasPath::make(a, b, nullptr, steadySpec()).value();
  const double low = path.at(0, 0.5, 1).position.z, high = path.at(1, 0.5, 1).position.z;
  EXPECT_NEAR(low, 5, 1e-6);
  EXPECT_NEAR(high, 100, 1e-6);
  EXPECT_NEAR(path.at(0.5, 0.5, 1).position.z, 52.5, 1e-6) << "the half width in between, linearly";
  EXPECT_NEAR(path.at(1, 0, 1).position.z, 0, 1e-9) << "the boundaries themselves lie in the plane";
}

TEST(GasInflation, direction_of_travel_follows_the_boundaries_from_first_to_last_point) {
  const GasPath path = gas_test::plumePath(steadySpec());
  const GasPoint3 d = path.at(0.5, 0.3, 0.2).direction;
  EXPECT_NEAR(d.x, 0, 1e-9);
  EXPECT_LT(d.y, 0) << "up the chimney is -y";
  EXPECT_NEAR(d.z, 0, 1e-9) << "parallel boundaries: constant depth";
}

TEST(GasInflation, a_boundary_drawn_the_other_way_is_read_along_boundary_a) {
  const Plume p;
  const Stroke reversedB = strokeThrough({{100, -300}, {100, 0}});
  const GasPath same = GasPath::make(p.a, p.b, nullptr, steadySpec()).value();
  const GasPath flipped = GasPath::make(p.a, reversedB, nullptr, steadySpec()).value();
  for (double s : {0.0, 0.4, 1.0}) {
    EXPECT_NEAR(flipped.at(s, 0.7, 0.5).position.x, same.at(s, 0.7, 0.5).position.x, 1e-9);
    EXPECT_NEAR(flipped.at(s, 0.7, 0.5).position.y, same.at(s, 0.7, 0.5).position.y, 1e-9);
  }
}

TEST(GasInflation, curved_boundaries_are_resampled_by_arc_length) {
  // A bends: its stations are evenly spaced along its length, whatever the cubic's parameter.
  Stroke a = strokeThrough({{0, 0}, {0, -100}, {100, -100}});
  Stroke b = strokeThrough({{20, 0}, {20, -80}, {100, -80}});
  const GasPath path = GasPath::make(a, b, nullptr, steadySpec()).value();
  const GasPoint3 mid = path.at(0.5, 0, 0).position;
  // Stations 31 and 32 of 64 straddle the corner: their chord cuts it by under a px.
  EXPECT_NEAR(mid.x, 0, 1.0);
  EXPECT_NEAR(mid.y, -100, 1.0) << "half of A's 200 px is its corner";
  const GasPoint3 quarter = path.at(0.75, 1, 0).position;
  EXPECT_NEAR(quarter.x, 20 + 0.5 * 80, 1.5) << "three quarters of B's 160 px";
  EXPECT_NEAR(quarter.y, -80, 1e-6);
}

TEST(GasInflation, boundaries_without_length_or_with_nan_points_are_refused_with_why) {
  const Plume p;
  Stroke empty;
  auto r = GasPath::make(empty, p.b, nullptr, steadySpec());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("Boundary A"), std::string::npos) << r.error();
  Stroke dot;
  dot.path.points = {{4, 4}};
  r = GasPath::make(p.a, dot, nullptr, steadySpec());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("Boundary B"), std::string::npos) << r.error();
  Stroke still = strokeThrough({{3, 3}, {3, 3}});
  EXPECT_FALSE(GasPath::make(still, p.b, nullptr, steadySpec()));
  Stroke bad = p.a;
  bad.path.points[2].y = std::nan("");
  r = GasPath::make(bad, p.b, nullptr, steadySpec());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("not a number"), std::string::npos) << r.error();
  // Both boundaries one stroke: a path without width, still a path (a thin jet).
  EXPECT_TRUE(GasPath::make(p.a, p.a, nullptr, steadySpec()));
}

TEST(GasInflation, out_of_range_and_nan_queries_stay_on_the_path) {
  const GasPath path = gas_test::plumePath(steadySpec());
  const double nan = std::nan("");
  for (const GasPoint3 q : {path.at(nan, nan, nan).position, path.at(-3, 7, 9).position, path.at(4, -1, -5).position}) {
    EXPECT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
    EXPECT_GE(q.x, 0);
    EXPECT_LE(q.x, 100);
    EXPECT_GE(q.y, -300);
    EXPECT_LE(q.y, 0);
  }
  EXPECT_EQ(path.at(nan, 0.5, 0).position.y, 0) << "not a number: the start";
}

}  // namespace
}  // namespace ink
